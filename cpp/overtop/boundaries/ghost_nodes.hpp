// Wall-particle densities from ghost nodes in the fluid: the modified dynamic boundary condition.
#pragma once

#include <cstdint>
#include <vector>

#include "case/case.hpp"

namespace overtop {

class CellList;
struct Particles;

namespace boundaries {

class NodeList;

/// Modified dynamic boundary condition (mDBC), English et al. (2021), Comp. Part. Mech. 9, 1-15.
/// Each wall particle b has a ghost node g mirrored across the wall's surface into the fluid,
/// x_g = x_b + 2 d_b n_b (d_b its depth behind the surface, n_b the normal into the fluid). At g
/// the density and its gradient come from the fluid around it by the first-order consistent
/// interpolation of Liu & Liu (2006): with V_j = m / rho_j, W_j = W(x_g - x_j), dx_j = x_j - x_g,
///   [ sum W V     sum dx^T W V    ] [ rho_g      ]   [ sum m W    ]
///   [ sum gradW V sum gradW dx^T V] [ grad rho_g ] = [ sum m gradW],
/// and the wall particle takes rho_b = rho_g + (x_b - x_g) . grad rho_g. Where that 3 x 3 system
/// is nearly singular (|det| < kDeterminantLimit: a ghost node with fluid on one side only, as
/// under a thin film) the Shepard value sum m W / sum W V is used instead; with no fluid around
/// the node, rho0. As for dynamic boundary particles the wall density never falls below rho0 (a
/// wall does not pull on the fluid).
class GhostNodes {
 public:
  static constexpr double kDeterminantLimit = 1e-3;

  /// offset_x/y[k]: x_g - x_b of the wall particle with id first_id + k (m); the offsets move
  /// with the particle (a translating paddle keeps them).
  GhostNodes(KernelType kernel, double h, double mass, double rho0, std::int32_t first_id,
             std::vector<float> offset_x, std::vector<float> offset_y);

  /// Sets rho of every wall particle from its ghost node, summing over the node's candidates
  /// in `nodes` (built with these offsets, and covering: NodeList::update) or, if null, over
  /// the `reach` cells around it (1 while the particles have drifted less than the cells' skin
  /// since the binning); `cells` must describe P's current order. Both give the same result.
  void apply(Particles& P, const CellList& cells, int reach = 1,
             const NodeList* nodes = nullptr) const;

  /// Where the ghost node of wall particle i sits (m), for tests and output.
  double ghost_x(const Particles& P, std::size_t i) const;
  double ghost_y(const Particles& P, std::size_t i) const;

 private:
  template <class Shape>
  static void apply_with(const GhostNodes& g, Particles& P, const CellList& cells, int reach,
                         const NodeList* nodes);

  using Fn = void (*)(const GhostNodes&, Particles&, const CellList&, int, const NodeList*);
  Fn fn_;
  double h_, mass_, rho0_;
  std::int32_t first_id_;
  std::vector<float> offset_x_, offset_y_;
};

}  // namespace boundaries
}  // namespace overtop
