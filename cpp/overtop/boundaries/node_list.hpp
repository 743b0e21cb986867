// The fluid near each wall particle's node: a Verlet list for the wall models' sums.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "case/case.hpp"
#include "neighbours/cell_list.hpp"

namespace overtop {

struct Particles;

namespace boundaries {

/// For every wall particle b, the fluid particles within the cells' side of its node (the point
/// x_b + offset_b in the fluid at which the mDBC ghost nodes and the wall function interpolate,
/// moving with the particle). Built at each binning from the 3 x 3 cells around the node, where
/// the cells' side is the kernel support plus the skin CellList leaves beyond it, and valid for
/// the evaluations that follow while no particle has moved half that skin since (a pair now
/// within the support was within the side then): a Verlet list, as the pair loop's (Verlet
/// 1967), of the fluid near the node instead of every particle of its cells, wall included.
/// A node's candidates are in ascending index, the order in which a scan of its cells visits
/// them, so a sum over those within the support is the scan's to the bit.
class NodeList {
 public:
  /// offset_x/y[k]: x_g - x_b of the wall particle with id first_id + k (m). Nodes further than
  /// max_offset from their particle are not listed (the wall function alone needs the first
  /// layer's).
  NodeList(KernelType kernel, double h, std::int32_t first_id, std::vector<float> offset_x,
           std::vector<float> offset_y, double max_offset);

  /// Rebuilds the list if `cells` has binned P since (the driver bins just before it
  /// evaluates, where the build is exact), and says whether it covers every fluid particle
  /// within the support of every node now; when it does not, the wall models scan the cells.
  bool update(const Particles& P, const CellList& cells);

  /// The candidates of wall particle b (sorted index): [begin(b), end(b)).
  const std::uint32_t* begin(std::size_t b) const { return index_.data() + start_[b]; }
  const std::uint32_t* end(std::size_t b) const { return index_.data() + start_[b + 1]; }

 private:
  void build(const Particles& P, const CellList& cells);

  double support_;  // the kernel's support, m
  std::int32_t first_id_;
  std::vector<float> offset_x_, offset_y_;
  double max_offset2_;  // m^2
  std::vector<std::uint32_t> start_, index_;
  // Every particle's position at the build, rounded to float (m): 8 bytes a particle, and the
  // rounding (below 1e-6 m in a 20 m flume) is allowed for in the test of the displacement.
  std::vector<float> x_ref_, y_ref_;
  double rounding_ = 0.0;
  std::uint64_t stamp_ = 0;  // the binning it was built on
  double skin_ = 0.0;        // the cells' side less the support, m
  bool built_ = false;
};

/// Calls f(j) for the candidates near the node of wall particle b (at xg, yg): those `nodes`
/// lists when given (and covering: NodeList::update), else every particle of the `reach` cells
/// around the node. Both visit the fluid within the support in the same order.
template <class F>
void for_each_candidate(const NodeList* nodes, const CellList& cells, std::size_t b, double xg,
                        double yg, int reach, F&& f) {
  if (nodes) {
    for (const std::uint32_t* j = nodes->begin(b); j != nodes->end(b); ++j) f(std::size_t{*j});
    return;
  }
  cells.for_each_range(xg, yg, reach, [&f](std::size_t first, std::size_t last) {
    for (std::size_t j = first; j < last; ++j) f(j);
  });
}

}  // namespace boundaries
}  // namespace overtop
