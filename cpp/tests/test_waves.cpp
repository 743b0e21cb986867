// Solitary waves (waves/solitary.hpp): Boussinesq and Rayleigh shapes and the Goring (1978)
// piston trajectory, against the formulas and the derived table of shared/reference/waves.md
// sections 1.1-1.4.
#include <doctest/doctest.h>

#include <cmath>

#include "calculus.hpp"
#include "overtop/waves/solitary.hpp"

using namespace overtop;
using overtop::waves::SolitaryWave;
using Theory = WaveSpec::Theory;
using overtop::testing::central;
using overtop::testing::simpson;

namespace {

constexpr double kG = 9.81;

struct WaveCase {
  double H, d;
  Theory theory;
};

// Small, moderate and large waves, both theories, depths of laboratory flumes.
const WaveCase kCases[] = {
    {0.03, 0.3, Theory::Boussinesq}, {0.12, 0.4, Theory::Boussinesq},
    {0.3, 0.5, Theory::Boussinesq},  {0.03, 0.3, Theory::Rayleigh},
    {0.12, 0.4, Theory::Rayleigh},   {0.3, 0.5, Theory::Rayleigh},
};

}  // namespace

TEST_CASE("solitary wave: k and c of both theories (waves.md 1.1, 1.2)") {
  for (const WaveCase& wc : kCases) {
    CAPTURE(wc.H / wc.d);
    const SolitaryWave w(wc.H, wc.d, kG, wc.theory);
    const double k_expected = wc.theory == Theory::Boussinesq
                                  ? std::sqrt(3.0 * wc.H / (4.0 * wc.d * wc.d * wc.d))
                                  : std::sqrt(3.0 * wc.H / (4.0 * wc.d * wc.d * (wc.d + wc.H)));
    CHECK(w.k() == doctest::Approx(k_expected).epsilon(1e-14));
    CHECK(w.c() == doctest::Approx(std::sqrt(kG * (wc.d + wc.H))).epsilon(1e-14));
    CHECK(w.height() == wc.H);
    CHECK(w.depth() == wc.d);
  }
}

TEST_CASE("solitary wave: the waves.md parameter table to 4 digits") {
  struct Row {
    double eps, kd_boussinesq, kd_rayleigh, c_over_sqrt_gd, volume_over_d2, stroke_over_d;
  };
  const Row rows[] = {
      {0.10, 0.2739, 0.2611, 1.0488, 0.7303, 0.7303},
      {0.30, 0.4743, 0.4160, 1.1402, 1.2649, 1.2649},
      {0.60, 0.6708, 0.5303, 1.2649, 1.7889, 1.7889},
  };
  const double d = 0.7;  // the table is dimensionless: any depth
  auto digits4 = [](double value, double table) { return std::fabs(value - table) <= 5e-5; };
  for (const Row& r : rows) {
    CAPTURE(r.eps);
    const SolitaryWave b(r.eps * d, d, kG, Theory::Boussinesq);
    const SolitaryWave ra(r.eps * d, d, kG, Theory::Rayleigh);
    CHECK(digits4(b.k() * d, r.kd_boussinesq));
    CHECK(digits4(ra.k() * d, r.kd_rayleigh));
    CHECK(digits4(b.c() / std::sqrt(kG * d), r.c_over_sqrt_gd));
    CHECK(digits4(ra.c() / std::sqrt(kG * d), r.c_over_sqrt_gd));
    CHECK(digits4(2.0 * b.height() / b.k() / (d * d), r.volume_over_d2));
    CHECK(digits4(b.stroke() / d, r.stroke_over_d));
  }
}

TEST_CASE("solitary wave: surface, volume, velocity and half-length") {
  for (const WaveCase& wc : kCases) {
    CAPTURE(wc.H / wc.d);
    CAPTURE(static_cast<int>(wc.theory));
    const SolitaryWave w(wc.H, wc.d, kG, wc.theory);
    const double k = w.k(), c = w.c();
    CHECK(w.eta(0.0) == doctest::Approx(wc.H).epsilon(1e-15));

    // V = int eta dx = 2H/k, and it is the volume the piston displaces (stroke x depth).
    const double volume = simpson([&](double xi) { return w.eta(xi); }, -20.0 / k, 20.0 / k, 4000);
    CHECK(volume == doctest::Approx(2.0 * wc.H / k).epsilon(1e-10));
    CHECK(w.stroke() * wc.d == doctest::Approx(volume).epsilon(1e-3));

    for (const double kxi : {-3.0, -1.2, -0.4, 0.0, 0.3, 0.9, 2.5}) {
      const double xi = kxi / k;
      CAPTURE(kxi);
      const double eta = w.eta(xi);
      CHECK(eta == doctest::Approx(wc.H / std::pow(std::cosh(kxi), 2)).epsilon(1e-13));
      CHECK(w.u(xi) == doctest::Approx(c * eta / (wc.d + eta)).epsilon(1e-13));
      const double fd = central([&](double x) { return w.u(x); }, xi, 1e-4 / k);
      CHECK(w.dudx(xi) == doctest::Approx(fd).epsilon(1e-6).scale(c * k * wc.H / wc.d));
    }

    // eta = 5 % of H at arccosh(sqrt(20))/k = 2.178/k (the NTHMP crest distance from the toe).
    CHECK(std::fabs(w.half_length(0.05) * k - 2.178) <= 5e-4);
    CHECK(w.half_length(0.05) * k == doctest::Approx(std::acosh(std::sqrt(20.0))).epsilon(1e-13));
    CHECK(w.eta(w.half_length(0.05)) == doctest::Approx(0.05 * wc.H).epsilon(1e-12));
  }
}

TEST_CASE("Goring piston: stroke, start, end, velocity (waves.md 1.4)") {
  for (const WaveCase& wc : kCases) {
    CAPTURE(wc.H / wc.d);
    CAPTURE(static_cast<int>(wc.theory));
    const SolitaryWave w(wc.H, wc.d, kG, wc.theory);
    const double S = w.stroke(), T = w.duration();
    CHECK(S == doctest::Approx(2.0 * wc.H / (w.k() * wc.d)).epsilon(1e-14));
    if (wc.theory == Theory::Boussinesq)
      CHECK(S == doctest::Approx(std::sqrt(16.0 * wc.H * wc.d / 3.0)).epsilon(1e-12));
    CHECK(T == doctest::Approx(2.0 / (w.k() * w.c()) * (3.8 + wc.H / wc.d)).epsilon(1e-14));

    // From rest at 0, over theta = -3.8 .. +3.8: tanh(3.8) = 0.999 of the stroke.
    CHECK(w.piston_x(0.0) == 0.0);
    const double travel = w.piston_x(T) - w.piston_x(0.0);
    CHECK(travel == doctest::Approx(S).epsilon(2e-3));
    CHECK(travel < S);
    CHECK(w.piston_x(-1.0) == 0.0);        // at rest before the start
    CHECK(w.piston_x(T + 1.0) == travel);  // and after the end
    CHECK(w.piston_u(-1.0) == 0.0);
    CHECK(w.piston_u(T + 1.0) == 0.0);
    // The fastest point is mid-stroke, at the crest: U = c H / (d + H).
    CHECK(w.piston_u(0.5 * T) == doctest::Approx(w.c() * wc.H / (wc.d + wc.H)).epsilon(1e-12));
    CHECK(w.piston_x(0.5 * T) == doctest::Approx(0.5 * travel).epsilon(1e-12));

    const double a = wc.H / (w.k() * wc.d);
    for (const double frac : {0.05, 0.2, 0.35, 0.5, 0.62, 0.8, 0.97}) {
      CAPTURE(frac);
      const double t = frac * T;
      // The velocity is the derivative of the displacement.
      const double fd = central([&](double s) { return w.piston_x(s); }, t, 1e-5 * T);
      CHECK(w.piston_u(t) == doctest::Approx(fd).epsilon(1e-4));
      // Goring's implicit form about mid-stroke: X = (H/kd) tanh[k (c t - X)].
      const double X = w.piston_x(t) - 0.5 * travel, tc = t - 0.5 * T;
      CHECK(std::fabs(X - a * std::tanh(w.k() * (w.c() * tc - X))) <= 1e-12 * S);
      // The paddle moves with the depth-averaged velocity of the wave at its own position.
      CHECK(w.piston_u(t) == doctest::Approx(w.u(X - w.c() * tc)).epsilon(1e-10));
    }
  }
}
