#include "waves/damping.hpp"

#include <algorithm>
#include <sstream>

namespace overtop::waves {

double DampingZone::factor(double x, double dt) const {
  const double s = std::clamp((x - spec_.x0) / (spec_.x1 - spec_.x0), 0.0, 1.0);
  return std::max(0.0, 1.0 - dt * spec_.strength * s * s);
}

void DampingZone::apply(Particles& P, double dt) const {
  const std::size_t n = P.size();
  const double lo = std::min(spec_.x0, spec_.x1), hi = std::max(spec_.x0, spec_.x1);
  const bool right = spec_.x1 > spec_.x0;  // full damping beyond x1: to the right or the left
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!P.is_fluid(i)) continue;
    if (right ? P.x[i] <= lo : P.x[i] >= hi) continue;
    const auto f = static_cast<float>(factor(P.x[i], dt));
    P.u[i] *= f;
    P.v[i] *= f;
  }
}

std::string DampingZone::description() const {
  std::ostringstream s;
  s.precision(6);
  s << "damping zone x " << spec_.x0 << " -> " << spec_.x1 << " m, beta " << spec_.strength
    << " 1/s (Altomare et al. 2017)";
  return s.str();
}

}  // namespace overtop::waves
