// Tait equation of state (Batchelor 1967; Monaghan 1994, J. Comput. Phys. 110, 399-406):
//   p = B [ (rho/rho0)^gamma - 1 ],   B = c0^2 rho0 / gamma,
// and its inverse, used to set densities consistent with a hydrostatic pressure.
#pragma once

#include <cmath>

namespace overtop {

struct TaitEOS {
  double rho0;                                         // kg/m3
  double c0;                                           // m/s
  double gamma;                                        // -
  double B() const { return c0 * c0 * rho0 / gamma; }  // Pa
  float pressure(float rho) const {
    return static_cast<float>(B()) *
           (std::pow(rho / static_cast<float>(rho0), static_cast<float>(gamma)) - 1.0f);
  }
  /// Density that gives pressure p (Pa).
  double density(double p) const { return rho0 * std::pow(1.0 + p / B(), 1.0 / gamma); }
  /// Speed of sound at density rho: c = c0 (rho/rho0)^((gamma-1)/2).
  float sound_speed(float rho) const {
    return static_cast<float>(c0) *
           std::pow(rho / static_cast<float>(rho0), static_cast<float>(0.5 * (gamma - 1.0)));
  }
};

}  // namespace overtop
