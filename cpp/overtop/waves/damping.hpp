// Passive wave absorption by a damping zone (Altomare et al. 2017, Coastal Eng. 127, 37-54, the
// DualSPHysics damping zone): after every time step the fluid velocity in the zone is reduced,
//
//   v <- v f(x, dt),   f = 1 - dt beta s^2,   s = (x - x0) / (x1 - x0) clamped to [0, 1],
//
// so the reduction grows smoothly (quadratically) from none at x0 to dt beta at x1, and stays
// full beyond x1; beta (1/s) is `strength`. f is kept >= 0 (dt beta < 1 in any sensible run).
#pragma once

#include <string>

#include "case/case.hpp"
#include "particles/particles.hpp"

namespace overtop::waves {

class DampingZone {
 public:
  explicit DampingZone(const DampingSpec& spec) : spec_(spec) {}
  /// The factor f at x for a step dt (s).
  double factor(double x, double dt) const;
  /// Multiplies the velocity of every fluid particle by f(x, dt).
  void apply(Particles& P, double dt) const;
  std::string description() const;

 private:
  DampingSpec spec_;
};

}  // namespace overtop::waves
