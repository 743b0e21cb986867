// Neighbour lists built from the cell list (Verlet 1967 lists, with a skin as in molecular
// dynamics): each pair of particles closer than a radius (the kernel support plus a skin) is
// stored once, with the lower index, so that a pair-symmetric loop computes each pair once and
// every evaluation of a step runs over true neighbours instead of testing the ~6x more
// candidates of the 3x3 cells (DESIGN.md section 8).
//
// The list is stored in segments of consecutive particles (one buffer each, filled by one thread,
// reused from step to step: no allocation once warm). The segments depend on the particle count
// only, so that loops over them give the same sums on any number of threads. A skin (radius =
// support + skin) keeps the list valid while no particle has moved more than skin / 2 since it
// was built; the caller checks that (from x_ref, y_ref) and rebuilds otherwise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "neighbours/cell_list.hpp"

namespace overtop {

class NeighbourList {
 public:
  /// An entry is a particle index, with kNotFluid set when that particle is not fluid (so the
  /// pair loop needs no load of its kind): j = entry & kIndex.
  static constexpr std::uint32_t kNotFluid = 1u << 31;
  static constexpr std::uint32_t kIndex = kNotFluid - 1;
  /// Every row may be read kPad entries past its end (into the next row's, or past the last
  /// row into valid particle indices), so that a vectorised loop can run a row in whole vectors
  /// and mask the lanes beyond it instead of finishing it one pair at a time.
  static constexpr std::size_t kPad = 16;

  /// Which pairs are stored: all, or those with at least one fluid particle (kind[] == 0;
  /// wall-wall pairs do nothing in any interaction).
  enum class Pairs { All, WithFluid };

  /// For every point i, the j > i with |x_i - x_j| < radius, in index order. The points must be
  /// in the order of the cells' last binning; `reach` is the number of cells searched on each
  /// side around the cell a point was binned into (1 when radius <= the cell side and the points
  /// have not moved since). Remembers the positions (x_ref, y_ref).
  void build(const CellList& cells, const std::vector<double>& x, const std::vector<double>& y,
             const std::vector<std::int8_t>& kind, double radius, Pairs which, int reach = 1);

  struct Segment {
    std::size_t first = 0, last = 0;   // particles [first, last)
    std::size_t span_end = 0;          // 1 + the largest index listed (>= last)
    std::vector<std::uint32_t> start;  // last - first + 1 offsets into index
    std::vector<std::uint32_t> index;  // neighbour entries
  };
  const std::vector<Segment>& segments() const { return seg_; }
  /// The segments' indices by decreasing number of entries: the order in which a loop over
  /// them hands them out to the threads (its per-segment results are still combined in segment
  /// order, so the order changes no sum).
  const std::vector<std::uint32_t>& schedule() const { return schedule_; }
  /// The positions at the build (m).
  const double* x_ref() const { return x_ref_.data(); }
  const double* y_ref() const { return y_ref_.data(); }
  std::size_t size() const { return n_; }
  double radius() const { return radius_; }
  /// Stored pairs (each once).
  std::size_t pairs() const;
  /// Bytes held (capacity of the buffers), for the memory budget.
  std::size_t bytes() const;

 private:
  std::vector<Segment> seg_;
  std::vector<std::uint32_t> schedule_;
  std::vector<double> x_ref_, y_ref_;
  std::size_t n_ = 0;
  double radius_ = 0.0;
};

}  // namespace overtop
