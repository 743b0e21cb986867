// The exact solitary wave (waves/solitary_exact.hpp, Clamond & Dutykh 2013): checked against the
// conditions every steady irrotational wave on a flat bed satisfies exactly (surface pressure
// zero, no flow through the bed, divergence and vorticity free, the mass flux c eta of a wave of
// permanent form), and against Grimshaw's (1971) third-order celerity where eps^4 is small
// (shared/reference/waves.md 1.3).
#include <doctest/doctest.h>

#include <cmath>

#include "calculus.hpp"
#include "overtop/waves/solitary_exact.hpp"

using overtop::testing::simpson;
using overtop::waves::ExactSolitaryWave;

namespace {

constexpr double kG = 9.81;

}  // namespace

TEST_CASE("exact solitary wave: celerity near Grimshaw's third order at small H/d") {
  for (const double eps : {0.05, 0.1, 0.2}) {
    const ExactSolitaryWave w(eps * 0.3, 0.3, kG);
    const double grimshaw = std::sqrt(1.0 + eps - eps * eps / 20.0 - 3.0 / 70.0 * eps * eps * eps);
    CHECK(w.froude() == doctest::Approx(grimshaw).epsilon(2.0 * std::pow(eps, 4)));
    CHECK(w.eta(0.0) == doctest::Approx(eps * 0.3).epsilon(1e-12));
  }
}

TEST_CASE("exact solitary wave: surface, bed, mass flux, divergence and vorticity") {
  for (const double eps : {0.1, 0.4, 0.6, 0.75}) {
    const double d = 0.26, H = eps * d;
    const ExactSolitaryWave w(H, d, kG);
    CAPTURE(eps);
    const double c = w.c(), g_d = kG * d, U = std::sqrt(g_d);
    // Volume: the integral of eta, and the half-length where eta = H/20.
    const double L = w.half_length(1e-9);
    CHECK(simpson([&](double x) { return w.eta(x); }, -L, L, 4000) ==
          doctest::Approx(w.volume()).epsilon(1e-7));
    CHECK(w.eta(w.half_length(0.05)) == doctest::Approx(0.05 * H).epsilon(1e-9));
    for (const double x : {0.0, 0.3 * d, 1.0 * d, 3.0 * d}) {
      CAPTURE(x);
      const double top = d + w.eta(x);
      // p = 0 at the surface: the excess vanishes with the depth delta below it.
      const auto s = w.kinematics(x, top - 1e-9 * d);
      CHECK(std::fabs(s.p_excess) < 2e-9 * g_d);  // within 2 g delta, delta = 1e-9 d
      // No flow through the bed.
      CHECK(std::fabs(w.kinematics(x, 0.0).w) < 1e-10 * U);
      // Mass flux of a permanent form: the integral of u over the depth is c eta.
      const double q = simpson([&](double z) { return w.kinematics(x, z).u; }, 0.0, top, 400);
      CHECK(q == doctest::Approx(c * w.eta(x)).epsilon(1e-8));
      // Kinematic surface condition in the wave's frame: (u - c) eta_x = w.
      const double hx = 1e-4 * d;
      const double eta_x = (w.eta(x + hx) - w.eta(x - hx)) / (2.0 * hx);
      CHECK(std::fabs((s.u - c) * eta_x - s.w) < 1e-6 * U);
      // Divergence and vorticity free, at mid-depth.
      const double z = 0.5 * d, h = 1e-4 * d;
      const auto e = w.kinematics(x + h, z), wst = w.kinematics(x - h, z);
      const auto n = w.kinematics(x, z + h), so = w.kinematics(x, z - h);
      CHECK(std::fabs((e.u - wst.u) + (n.w - so.w)) / (2.0 * h) < 1e-6 * U / d);
      CHECK(std::fabs((n.u - so.u) - (e.w - wst.w)) / (2.0 * h) < 1e-6 * U / d);
    }
    // Far from the crest: water at rest, hydrostatic.
    const auto far = w.kinematics(4.0 * L, 0.5 * d);
    CHECK(far.u == 0.0);
    CHECK(far.p_excess == 0.0);
  }
}

TEST_CASE("exact solitary wave: the pressure under the crest is below hydrostatic") {
  // The crest's fluid accelerates downwards, so p < rho g (d + H - z) under it; the long-wave
  // shapes' hydrostatic pressure is high by about this much at H/d = 0.6.
  const ExactSolitaryWave w(0.6 * 0.26, 0.26, kG);
  const auto bed = w.kinematics(0.0, 0.0);
  CHECK(bed.p_excess < -0.05 * kG * 0.26);
  CHECK(bed.w == doctest::Approx(0.0).epsilon(1e-12));
}

TEST_CASE("exact solitary wave: bad heights are refused") {
  CHECK_THROWS_AS(ExactSolitaryWave(0.0, 0.3, kG), std::invalid_argument);
  CHECK_THROWS_AS(ExactSolitaryWave(0.25, 0.3, kG), std::invalid_argument);
}
