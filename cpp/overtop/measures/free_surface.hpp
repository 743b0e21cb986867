// Which fluid particles are on the free surface, for the snapshots (and so for ParaView and the
// Python side): Marrone, Colagrossi, Le Touze & Graziani (2010), "Fast free-surface detection
// and level-set function definition in SPH solvers", J. Comput. Phys. 229, 3652-3663, §2.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "case/case.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/particles.hpp"

namespace overtop::measures {

/// The thresholds on lambda, the smallest eigenvalue of the matrix
///   L_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij,
/// which is the identity inside the water and degenerates where the kernel support is cut off
/// by air (Marrone et al. 2010, §2.1: values for 2D).
struct FreeSurfaceThresholds {
  static constexpr double surface = 0.2;    // lambda <= 0.2: on the surface
  static constexpr double interior = 0.75;  // lambda > 0.75: inside; between: scanned (§2.2)
};

/// The renormalisation matrix L_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij (symmetric: xx, xy,
/// yy) and the colour gradient g_i = sum_j V_j grad_i W_ij (1/m, pointing into the water) of
/// particle i, over its fluid and wall neighbours within the kernel support (V_j = mass / rho_j;
/// grad_i W_ij = (x_i - x_j) F(r)). visit(j) is called for each of those neighbours too (j != i),
/// so that a caller can do its own work in the same pass.
struct Renormalisation {
  double xx = 0.0, xy = 0.0, yy = 0.0, gx = 0.0, gy = 0.0;
};
template <class Kernel, class Visit>
Renormalisation renormalisation(const Particles& P, const CellList& cells, int reach,
                                const Kernel& K, double mass, std::size_t i, Visit&& visit) {
  const double support2 = K.support_radius * K.support_radius;
  Renormalisation L;
  cells.for_each_range(P.x[i], P.y[i], reach, [&](std::size_t b, std::size_t e) {
    for (std::size_t j = b; j < e; ++j) {
      const double dx = P.x[i] - P.x[j], dy = P.y[i] - P.y[j];
      const double r2 = dx * dx + dy * dy;
      if (j == i || r2 >= support2) continue;
      const double VF = mass / P.rho[j] * K.F(static_cast<float>(std::sqrt(r2)));
      L.xx -= VF * dx * dx, L.xy -= VF * dx * dy, L.yy -= VF * dy * dy;
      L.gx += VF * dx, L.gy += VF * dy;
      visit(j);
    }
  });
  return L;
}

/// flag[i] = 1 for fluid particles on the free surface, 0 for the others (and for every wall
/// particle). Wall particles count as matter: a wall is not a free surface.
///  - lambda <= 0.2: on the surface (thin jets, drops, the outer row);
///  - 0.2 < lambda <= 0.75: on the surface unless a particle sits in the "umbrella" above it,
///    the region of half-width h around the point x_i + h n (n: the outward normal, the unit
///    vector along -sum_j V_j grad_i W_ij), made of a disc of radius h around that point for
///    particles further than sqrt(2) h from i and the cone of half-angle 45 degrees with its apex
///    at i for those nearer (§2.2);
///  - lambda > 0.75: inside.
/// `reach` is the neighbour-cell reach that finds every particle within the kernel support
/// (Interaction::cell_reach). V_j = mass / rho_j; h, mass in m, kg/m.
void free_surface(const Particles& P, const CellList& cells, int reach, KernelType kernel, double h,
                  double mass, std::vector<std::int8_t>& flag);

}  // namespace overtop::measures
