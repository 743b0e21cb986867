// Smoothing kernels (kernels/kernels.hpp): one templated property test over all six shapes.
//
// Partition of unity and zero gradient sum on a square lattice, the continuous normalisation
// (which checks alpha_d), positivity, compact support, gradient antisymmetry and the
// consistency of the gradient factor f(q) = w'(q)/q with w(q).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "overtop/kernels/kernels.hpp"

using namespace overtop::kernels;
using overtop::kPi;

namespace {

/// Lattice tolerances per shape: |sum_j W dp^2 - 1| <= sum_tol and |sum_j gradW dp^2| h <=
/// grad_tol on a square lattice with h/dp = 1.2 sqrt(2) or 1.7. The default is 1e-3 for both.
/// The four compact polynomial kernels below cannot reach 1e-3 at h/dp ~ 1.7: their exact
/// lattice errors (computed independently in double precision from the closed forms, maxima
/// over the two h/dp ratios and the two points tested) are quoted beside each override, and the
/// tolerance is that value plus ~30 %. A wrong alpha_d or a wrong f(q) is off by far more.
template <class Shape>
struct LatticeTolerance {
  static constexpr double sum_tol = 1e-3;
  static constexpr double grad_tol = 1e-3;
};
template <>
struct LatticeTolerance<WendlandC2> {
  static constexpr double sum_tol = 4e-3;     // exact 3.08e-3 (on the lattice)
  static constexpr double grad_tol = 2.3e-2;  // exact 1.73e-2 (offset point)
};
template <>
struct LatticeTolerance<CubicSpline> {
  static constexpr double sum_tol = 2.3e-3;   // exact 1.74e-3
  static constexpr double grad_tol = 1.4e-2;  // exact 1.07e-2
};
template <>
struct LatticeTolerance<Quadratic> {
  static constexpr double sum_tol = 2.8e-2;   // exact 2.12e-2 (w has a cone at q = 0)
  static constexpr double grad_tol = 6.5e-2;  // exact 5.03e-2
};
template <>
struct LatticeTolerance<Lucy> {
  static constexpr double sum_tol = 1e-3;   // exact 4.42e-4: the default holds
  static constexpr double grad_tol = 4e-3;  // exact 2.95e-3
};

struct LatticeSums {
  double w = 0.0;             // sum_j W dp^2 (-)
  double gx = 0.0, gy = 0.0;  // sum_j grad_i W dp^2 (1/m)
};

/// Sums over a square lattice x_j = (a dp, b dp) around the point (px, py), with the pair loop's
/// own cut-off (r^2 < support2) and float separations, as in physics/interactions.cpp.
template <class Shape>
LatticeSums lattice_sums(const Kernel<Shape>& K, double dp, double px, double py) {
  LatticeSums s;
  const int n = static_cast<int>(std::ceil(K.support_radius / dp)) + 2;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b) {
      const float dx = static_cast<float>(px - a * dp), dy = static_cast<float>(py - b * dp);
      const float r2 = dx * dx + dy * dy;
      if (r2 >= K.support2) continue;
      const float r = std::sqrt(r2);
      s.w += K.W(r) * dp * dp;
      if (r2 > 0.0f) {  // the self pair has no gradient
        s.gx += dx * K.F(r) * dp * dp;
        s.gy += dy * K.F(r) * dp * dp;
      }
    }
  return s;
}

/// 2 pi int_0^support w(q) q dq * alpha_d (h = 1), composite Simpson on a fine grid.
template <class Shape>
double radial_integral() {
  const int n = 20000;  // even
  const double hq = Shape::support / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double q = i * hq;
    const double wt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s += wt * Shape::w(static_cast<float>(q)) * q;
  }
  return 2.0 * kPi * Shape::alpha * s * hq / 3.0;
}

}  // namespace

TEST_CASE_TEMPLATE("kernel properties", Shape, WendlandC2, CubicSpline, QuinticSpline, Gaussian,
                   Quadratic, Lucy) {
  const std::string name = Shape::name;
  CAPTURE(name);
  const double dp = 0.01;

  SUBCASE("partition of unity and zero gradient sum on a square lattice") {
    for (const double ratio : {1.2 * std::sqrt(2.0), 1.7}) {
      const Kernel<Shape> K(ratio * dp);
      // An interior lattice point, where the gradient sum vanishes by symmetry, and a point
      // offset from the lattice, where it does not.
      struct Probe {
        double x, y, grad_tol;
      };
      for (const Probe p :
           {Probe{0.0, 0.0, 1e-3}, Probe{0.3 * dp, 0.17 * dp, LatticeTolerance<Shape>::grad_tol}}) {
        CAPTURE(ratio);
        CAPTURE(p.x / dp);
        const LatticeSums s = lattice_sums(K, dp, p.x, p.y);
        CHECK(std::fabs(s.w - 1.0) <= LatticeTolerance<Shape>::sum_tol);
        CHECK(std::hypot(s.gx, s.gy) * K.h <= p.grad_tol);
      }
    }
  }

  SUBCASE("continuous normalisation: int W dA = 1 (checks alpha_d)") {
    CHECK(radial_integral<Shape>() == doctest::Approx(1.0).epsilon(1e-4));
  }

  SUBCASE("W >= 0 inside the support and W = 0 at and beyond it") {
    const Kernel<Shape> K(1.3 * dp);
    const float w0 = K.W(0.0f);
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const float r = static_cast<float>(K.support_radius * i / n);
      CAPTURE(r / K.h);
      REQUIRE(K.W(r) >= 0.0f);
    }
    const float at_support = K.W(static_cast<float>(K.support_radius));
    CAPTURE(at_support / w0);
    CHECK(std::fabs(at_support) <= 1e-6f * w0);  // rounding of q = r/h in float only
    if (std::is_same_v<Shape, Gaussian>) {
      // truncated at 3h: just inside, W is e^-9 of its peak (the jump the truncation makes)
      const float inside = K.W(static_cast<float>(0.999 * K.support_radius));
      CHECK(inside > 0.0f);
      CHECK(inside < 2e-4f * w0);
    }
    // Beyond the support the kernel is zero, whoever calls it (the pair loops also cut at
    // support2, but an interpolator or a probe need not).
    float worst_w = 0.0f, worst_f = 0.0f;
    double worst_q = 0.0;
    for (int i = 1; i <= 100; ++i) {
      const float r = static_cast<float>(K.support_radius * (1.0 + 0.01 * i));
      if (std::fabs(K.W(r)) > worst_w || std::fabs(K.F(r)) > worst_f) worst_q = r / K.h;
      worst_w = std::max(worst_w, std::fabs(K.W(r)));
      worst_f = std::max(worst_f, std::fabs(K.F(r)));
    }
    CAPTURE(worst_q);
    CHECK(worst_w / w0 == 0.0f);
    CHECK(worst_f == 0.0f);
  }

  SUBCASE("gradient antisymmetry: grad_i W_ij = -grad_j W_ji") {
    const Kernel<Shape> K(1.7 * dp);
    const double xi = 0.123, yi = -0.045;
    for (int k = 0; k < 64; ++k) {
      const double ang = 0.37 * k, rad = K.support_radius * (0.02 + 0.015 * k);
      const double xj = xi + rad * std::cos(ang), yj = yi + rad * std::sin(ang);
      auto grad = [&](double ax, double ay, double bx, double by) {  // grad_a W_ab
        const float dx = static_cast<float>(ax - bx), dy = static_cast<float>(ay - by);
        const float F = K.F(std::sqrt(dx * dx + dy * dy));
        return std::pair<float, float>(dx * F, dy * F);
      };
      const auto gij = grad(xi, yi, xj, yj), gji = grad(xj, yj, xi, yi);
      CHECK(gij.first == -gji.first);
      CHECK(gij.second == -gji.second);
    }
  }

  SUBCASE("f(q) = w'(q)/q matches a central difference of w") {
    // Richardson-extrapolated central difference over the float arguments the shape sees: a
    // step large against the float rounding of w (the quintic spline cancels terms of 243).
    const double dq = 0.02;
    auto central = [](double q, double step) {
      const float qp = static_cast<float>(q + step), qm = static_cast<float>(q - step);
      return (double{Shape::w(qp)} - Shape::w(qm)) / (double{qp} - qm);
    };
    double fmax = 0.0;
    for (double q = 0.05; q < Shape::support - dq; q += 0.01)
      fmax = std::max(fmax, std::fabs(double{Shape::f(static_cast<float>(q))}));
    for (double q = 0.05; q < Shape::support - 2.0 * dq; q += 0.01) {
      const double fd = (4.0 * central(q, 0.5 * dq) - central(q, dq)) / 3.0 / q;
      const double f = Shape::f(static_cast<float>(q));
      CAPTURE(q);
      CAPTURE(fd);
      CHECK(std::fabs(fd - f) <= 1e-3 * (std::fabs(f) + 1e-2 * fmax));
    }
  }
}
