// Smoothing kernels W(r, h) in 2D, normalised so that the integral of W over the plane is 1.
//
// Each shape gives w(q) and f(q) as functions of q = r/h, without the normalisation alpha_d:
//   W(r)      = alpha_d * w(q)
//   grad_i W  = (x_i - x_j) * alpha_d / h^2 * f(q),   f(q) = (dw/dq) / q,
// so the pair loop multiplies the separation vector by one scalar (no division by r).
// The 2D constants alpha_d were derived from the integral and are checked by the unit tests.
#pragma once

#include <algorithm>
#include <cmath>

#include "case/case.hpp"
#include "common/numbers.hpp"

namespace overtop::kernels {

/// Wendland (1995) C2 "quintic": w = (1 - q/2)^4 (2q + 1), support 2h, alpha_d = 7 / (4 pi h^2).
struct WendlandC2 {
  static constexpr const char* name = "wendland-c2";
  static constexpr const char* reference = "Wendland (1995), Adv. Comput. Math. 4, 389-396";
  static constexpr double support = 2.0;
  static constexpr double alpha = 7.0 / (4.0 * kPi);
  static float w(float q) {
    const float s = std::max(0.0f, 1.0f - 0.5f * q);
    return s * s * s * s * (2.0f * q + 1.0f);
  }
  static float f(float q) {  // dw/dq = -5 q (1 - q/2)^3
    const float s = std::max(0.0f, 1.0f - 0.5f * q);
    return -5.0f * s * s * s;
  }
};

/// Cubic B-spline (Monaghan & Lattanzio 1985), support 2h, alpha_d = 10 / (7 pi h^2).
struct CubicSpline {
  static constexpr const char* name = "cubic-spline";
  static constexpr const char* reference = "Monaghan & Lattanzio (1985), Astron. Astrophys. 149";
  static constexpr double support = 2.0;
  static constexpr double alpha = 10.0 / (7.0 * kPi);
  static float w(float q) {
    if (q < 1.0f) return 1.0f - 1.5f * q * q + 0.75f * q * q * q;
    const float s = std::max(0.0f, 2.0f - q);
    return 0.25f * s * s * s;
  }
  static float f(float q) {
    if (q < 1.0f) return -3.0f + 2.25f * q;
    const float s = std::max(0.0f, 2.0f - q);
    return -0.75f * s * s / q;
  }
};

/// Quintic spline (Morris 1997), support 3h, alpha_d = 7 / (478 pi h^2).
struct QuinticSpline {
  static constexpr const char* name = "quintic-spline";
  static constexpr const char* reference =
      "Morris, Fox & Zhu (1997), J. Comput. Phys. 136, 214-226";
  static constexpr double support = 3.0;
  static constexpr double alpha = 7.0 / (478.0 * kPi);
  static float p5(float s) { return s > 0.0f ? s * s * s * s * s : 0.0f; }
  static float p4(float s) { return s > 0.0f ? s * s * s * s : 0.0f; }
  static float w(float q) { return p5(3.0f - q) - 6.0f * p5(2.0f - q) + 15.0f * p5(1.0f - q); }
  static float f(float q) {
    // dw/dq -> 0 as q -> 0; the self pair (q = 0) is never evaluated.
    return (-5.0f * p4(3.0f - q) + 30.0f * p4(2.0f - q) - 75.0f * p4(1.0f - q)) / q;
  }
};

/// Gaussian exp(-q^2) truncated at 3h and renormalised: alpha_d = 1 / (pi h^2 (1 - e^-9)).
struct Gaussian {
  static constexpr const char* name = "gaussian";
  static constexpr const char* reference = "Monaghan (1992), Annu. Rev. Astron. Astrophys. 30";
  static constexpr double support = 3.0;
  static constexpr double alpha = 1.0 / (kPi * (1.0 - 1.2340980408667956e-4));
  static float w(float q) { return q < 3.0f ? std::exp(-q * q) : 0.0f; }
  static float f(float q) { return q < 3.0f ? -2.0f * std::exp(-q * q) : 0.0f; }
};

/// Quadratic kernel (Johnson, Stryk & Beissel 1996), w = 3/16 q^2 - 3/4 q + 3/4, support 2h,
/// alpha_d = 2 / (pi h^2). Its gradient does not vanish at q -> 0 (against pairing instability).
struct Quadratic {
  static constexpr const char* name = "quadratic";
  static constexpr const char* reference = "Johnson, Stryk & Beissel (1996), CMAME 139, 347-373";
  static constexpr double support = 2.0;
  static constexpr double alpha = 2.0 / kPi;
  static float w(float q) { return q < 2.0f ? 0.1875f * q * q - 0.75f * q + 0.75f : 0.0f; }
  static float f(float q) { return q < 2.0f ? 0.375f - 0.75f / q : 0.0f; }
};

/// Lucy (1977): w = (1 + 3R)(1 - R)^3 with R = q/2, support 2h, alpha_d = 5 / (4 pi h^2).
struct Lucy {
  static constexpr const char* name = "lucy";
  static constexpr const char* reference = "Lucy (1977), Astron. J. 82, 1013-1024";
  static constexpr double support = 2.0;
  static constexpr double alpha = 5.0 / (4.0 * kPi);
  static float w(float q) {
    const float R = 0.5f * q, s = std::max(0.0f, 1.0f - R);
    return (1.0f + 3.0f * R) * s * s * s;
  }
  static float f(float q) {  // dw/dq = -3 q (1 - q/2)^2
    const float s = std::max(0.0f, 1.0f - 0.5f * q);
    return -3.0f * s * s;
  }
};

/// A kernel shape bound to a smoothing length h: the object the pair loop uses.
template <class Shape>
struct Kernel {
  using shape = Shape;
  explicit Kernel(double h_)
      : h(h_),
        inv_h(static_cast<float>(1.0 / h_)),
        support_radius(Shape::support * h_),
        support2(static_cast<float>(Shape::support * Shape::support * h_ * h_)),
        aw(static_cast<float>(Shape::alpha / (h_ * h_))),
        af(static_cast<float>(Shape::alpha / (h_ * h_ * h_ * h_))) {}
  double h;
  float inv_h;
  double support_radius;  // m
  float support2;         // m^2
  float aw;               // alpha_d (1/m^2)
  float af;               // alpha_d / h^2 (1/m^4)
  float W(float r) const { return aw * Shape::w(r * inv_h); }
  /// grad_i W = (x_i - x_j) * F(r)
  float F(float r) const { return af * Shape::f(r * inv_h); }
};

/// Calls fn(Kernel<Shape>{h}) for the kernel chosen in the case: the one place a run's kernel
/// type is turned into a compile-time type.
template <class Fn>
decltype(auto) with_kernel(KernelType type, double h, Fn&& fn) {
  switch (type) {
    case KernelType::CubicSpline:
      return fn(Kernel<CubicSpline>(h));
    case KernelType::QuinticSpline:
      return fn(Kernel<QuinticSpline>(h));
    case KernelType::Gaussian:
      return fn(Kernel<Gaussian>(h));
    case KernelType::Quadratic:
      return fn(Kernel<Quadratic>(h));
    case KernelType::Lucy:
      return fn(Kernel<Lucy>(h));
    case KernelType::WendlandC2:
      break;
  }
  return fn(Kernel<WendlandC2>(h));
}

/// Support radius in units of h for a kernel type.
double support_factor(KernelType type);
const char* kernel_name(KernelType type);
const char* kernel_reference(KernelType type);

}  // namespace overtop::kernels
