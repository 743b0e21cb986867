// How fluid particles feel the wall particles, chosen once per run.
#pragma once

#include <cmath>

#include "physics/terms.hpp"

namespace overtop::boundaries {

/// Dynamic boundary particles, Crespo, Gomez-Gesteira & Dalrymple (2007), CMC 5(3), 173-184:
/// wall particles take part in continuity, pressure and viscosity like fluid particles, their
/// density evolves from the fluid around them (never below rho0), but they do not move freely.
struct DynamicBoundary {
  static constexpr const char* name = "dbc (Crespo et al. 2007)";
  static constexpr bool wall_as_fluid = true;
  static constexpr bool density_from_ghost = false;
  static void wall_force(const terms::Pair&, float, float, const terms::Constants&, float&,
                         float&) {}
};

/// Modified dynamic boundary particles, English et al. (2021), Comp. Part. Mech. 9, 1-15: as
/// dynamic boundary particles in the sums, but their density is not integrated; it is set
/// before every evaluation from a ghost node in the fluid (boundaries/ghost_nodes.hpp).
struct ModifiedDynamicBoundary : DynamicBoundary {
  static constexpr const char* name = "mdbc (English et al. 2021)";
  static constexpr bool density_from_ghost = true;
};

/// Repulsive wall particles, Monaghan & Kos (1999), J. Waterway Port Coastal Ocean Eng. 125(3):
/// f = n R(psi) P(chi), psi the distance normal to the wall, chi along it,
/// R = A (1 - q) / sqrt(q) with q = psi / 2h, A = 0.01 c0^2 / h, P = (1 + cos(2 pi chi / db)) / 2.
/// The wall particles take no part in the SPH sums.
struct MonaghanKos {
  static constexpr const char* name = "monaghan-kos (Monaghan & Kos 1999)";
  static constexpr bool wall_as_fluid = false;
  static constexpr bool density_from_ghost = false;
  static void wall_force(const terms::Pair& q, float nxj, float nyj, const terms::Constants& k,
                         float& ax, float& ay) {
    const float psi = q.dx * nxj + q.dy * nyj;  // normal distance of i from wall particle j
    if (psi <= 0.0f || psi >= k.mk_2h) return;
    const float tx = q.dx - psi * nxj, ty = q.dy - psi * nyj;
    const float chi = std::sqrt(tx * tx + ty * ty);
    if (chi >= k.mk_db) return;
    const float s = psi / k.mk_2h;
    const float R = k.mk_A * (1.0f - s) / std::sqrt(s);
    const float P = 0.5f * (1.0f + std::cos(6.28318531f * chi / k.mk_db));
    ax += R * P * nxj;
    ay += R * P * nyj;
  }
};

}  // namespace overtop::boundaries
