// Quadrature and differences the wave tests check their fields with.
#pragma once

#include <functional>

namespace overtop::testing {

/// Composite Simpson rule of fn over [a, b] with n (even) intervals.
inline double simpson(const std::function<double(double)>& fn, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = fn(a) + fn(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * fn(a + i * h);
  return s * h / 3.0;
}

/// Central difference of fn at x with step h.
inline double central(const std::function<double(double)>& fn, double x, double h) {
  return (fn(x + h) - fn(x - h)) / (2.0 * h);
}

}  // namespace overtop::testing
