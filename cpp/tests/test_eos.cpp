// Tait equation of state (physics/eos_tait.hpp): the inverse law and the hydrostatic table of
// shared/reference/waves.md section 2.1.
#include <doctest/doctest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "overtop/physics/eos_tait.hpp"

using namespace overtop;

namespace {

constexpr double kG = 9.81, kRho0 = 1000.0;

TaitEOS tait(double c0) { return TaitEOS{kRho0, c0, 7.0}; }

/// How far pressure(float(density(p))) may be from p: 1e-5 relative, plus what float arithmetic
/// cannot resolve. The density is a float (as in the particle arrays) and pressure() works in
/// float: rounding rho (gamma/2 ulp of B r^gamma, as dp/drho = gamma B r^gamma / rho), the
/// ratio rho/rho0 (gamma/2 ulp) and pow (~1 ulp) give (gamma + 1) B eps r^gamma, about 0.14 Pa
/// for c0 = 31.3 m/s, i.e. 1e-5 relative only from ~1.4e4 Pa up.
double roundtrip_tolerance(const TaitEOS& eos, double p) {
  const double r_gamma = 1.0 + p / eos.B();
  return 1e-5 * p + (eos.gamma + 1.0) * eos.B() * FLT_EPSILON * r_gamma;
}

}  // namespace

TEST_CASE("Tait EOS: pressure(density(p)) = p") {
  const TaitEOS eos = tait(10.0 * std::sqrt(kG * 1.0));
  for (int i = 0; i <= 100; ++i) {
    const double p = 100.0 * i;  // 0 .. 1e4 Pa
    CAPTURE(p);
    const double back = eos.pressure(static_cast<float>(eos.density(p)));
    CHECK(std::fabs(back - p) <= roundtrip_tolerance(eos, p));
  }
  // The inverse law itself, in double, is exact to rounding.
  for (const double p : {0.0, 1.0, 123.4, 5e3, 1e4}) {
    CAPTURE(p);
    const double rho = eos.density(p);
    CHECK(std::fabs(eos.B() * (std::pow(rho / kRho0, 7.0) - 1.0) - p) <= 1e-12 * (p + eos.B()));
  }
  CHECK(eos.density(0.0) == kRho0);
  CHECK(eos.pressure(static_cast<float>(kRho0)) == 0.0f);
}

TEST_CASE("Tait EOS: the hydrostatic-tank table (waves.md 2.1)") {
  struct Row {
    double c0_over_sqrt_gH, H, c0, B, p_bottom, rho_bottom, period;
  };
  const Row rows[] = {
      {10.0, 1.00, 31.32, 140143.0, 9810.0, 1009.712, 0.1277},
      {10.0, 0.30, 17.16, 42043.0, 2943.0, 1009.712, 0.0699},
      {20.0, 0.60, 48.52, 336343.0, 5886.0, 1002.481, 0.0495},
  };
  for (const Row& r : rows) {
    CAPTURE(r.H);
    const TaitEOS eos = tait(r.c0_over_sqrt_gH * std::sqrt(kG * r.H));
    const double p_bottom = kRho0 * kG * r.H;
    CHECK(std::fabs(eos.c0 - r.c0) <= 5e-3);
    CHECK(std::fabs(eos.B() - r.B) <= 1.0);
    CHECK(eos.B() == doctest::Approx(eos.c0 * eos.c0 * kRho0 / 7.0).epsilon(1e-15));
    CHECK(std::fabs(p_bottom - r.p_bottom) <= 0.05);
    CHECK(std::fabs(eos.density(p_bottom) - r.rho_bottom) <= 5e-4);
    CHECK(std::fabs(eos.pressure(static_cast<float>(eos.density(p_bottom))) - p_bottom) <=
          roundtrip_tolerance(eos, p_bottom));
    CHECK(std::fabs(4.0 * r.H / eos.c0 - r.period) <= 5e-5);
    // The speed of sound at the reference density is c0, and grows as (rho/rho0)^3.
    CHECK(eos.sound_speed(static_cast<float>(kRho0)) == doctest::Approx(eos.c0).epsilon(1e-6));
    const float rho = static_cast<float>(eos.density(p_bottom));
    CHECK(eos.sound_speed(rho) ==
          doctest::Approx(eos.c0 * std::pow(rho / kRho0, 3.0)).epsilon(1e-6));
  }
}
