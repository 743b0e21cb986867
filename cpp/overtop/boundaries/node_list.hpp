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

/// The fluid within the kernel support of one node: for each such particle j (in ascending
/// index, the order of a scan of the cells) its index and x_j - x_g, y_j - y_g (m) and r^2
/// (m^2). The wall models sum over it; one per thread, reused from node to node.
///
/// `gather` takes the candidates that `nodes` lists for the node (when given and covering:
/// NodeList::update), else every fluid particle of the `reach` cells around it. It computes the
/// separations of all of them in one vectorised pass and keeps those inside the support by a
/// compaction without branches: the same particles, in the same order, with the same values as
/// a test per candidate, so the wall models' sums are the same to the bit, without a branch
/// mispredicted on about every third candidate (a node's candidates reach the cells' side,
/// beyond the support).
struct NodeSupport {
  std::vector<std::uint32_t> j;
  std::vector<double> dx, dy, r2;
  std::size_t size = 0;

  void gather(const Particles& P, const NodeList* nodes, const CellList& cells, std::size_t b,
              double xg, double yg, int reach, double support2);
};
}  // namespace boundaries
}  // namespace overtop
