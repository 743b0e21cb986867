#include "waves/linear.hpp"

#include <cmath>

#include "common/numbers.hpp"

namespace overtop::waves {

namespace {}

double wave_number(double omega, double depth, double gravity) {
  // Dimensionless: x = omega^2 h / g = y tanh y with y = kh.
  const double x = omega * omega * depth / gravity;
  double y = x / std::pow(std::tanh(std::pow(x, 0.75)), 2.0 / 3.0);  // Fenton & McKee (1990)
  for (int it = 0; it < 50; ++it) {
    const double t = std::tanh(y);
    const double dy = (y * t - x) / (t + y * (1.0 - t * t));
    y -= dy;
    if (std::fabs(dy) <= 1e-15 * y) break;
  }
  return y / depth;
}

double piston_height_to_stroke(double kh) {
  return 2.0 * std::tanh(kh) / (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
}

double madsen_second_order_amplitude(double height, double k, double depth) {
  const double kh = k * depth, s = std::sinh(kh);
  // cosh/sinh^3 written as 1/(tanh sinh^2): no inf/inf in deep water.
  return height * height / (32.0 * depth) *
         (3.0 / (std::tanh(kh) * s * s) - 2.0 / piston_height_to_stroke(kh));
}

double miche_limit_height(double k, double depth) {
  return 0.142 * (2.0 * kPi / k) * std::tanh(k * depth);
}

}  // namespace overtop::waves
