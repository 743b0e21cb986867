// The neighbour count that tells a body of water from spray (measures/measures.hpp): the run-up
// counts particles with at least 3 other fluid particles within 2 dp, and the driver excludes an
// isolated particle whose density leaves the bounds instead of ending the run.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "overtop/measures/measures.hpp"
#include "overtop/neighbours/cell_list.hpp"
#include "overtop/particles/particles.hpp"

using namespace overtop;

TEST_CASE("measures: fluid neighbours within a radius, walls and the particle itself left out") {
  constexpr double dp = 0.01;
  Particles P;
  std::int32_t id = 0;
  // a film one particle thick along x on a wall row, and a droplet 10 dp above it
  for (int k = 0; k < 5; ++k) P.push_back(k * dp, 0.0, 0.0f, 0.0f, 1000.0f, Kind::Fluid, id++);
  for (int k = 0; k < 5; ++k) P.push_back(k * dp, -dp, 0.0f, 0.0f, 1000.0f, Kind::Boundary, id++);
  P.push_back(2 * dp, 10 * dp, 0.0f, 0.0f, 1000.0f, Kind::Fluid, id++);
  // (not 2 dp: a lattice neighbour at exactly 2 dp is a rounding away from the edge)
  const double r = 2.5 * dp;
  CellList cells(-0.1, 0.2, -0.1, 0.2, r);  // cells of the radius, as the driver's are at least
  const auto order = cells.bin(P.x, P.y);
  P.permute(std::vector<std::size_t>(order.begin(), order.end()));
  auto at = [&](std::int32_t particle_id) {  // the sorted index of a particle
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.id[i] == particle_id) return i;
    return P.size();
  };
  const std::size_t mid = at(2), end = at(0), drop = at(10);
  CHECK(measures::fluid_neighbours(P, cells, mid, r, 100) == 4);   // mid-film: two on each side
  CHECK(measures::fluid_neighbours(P, cells, end, r, 100) == 2);   // the film's end
  CHECK(measures::fluid_neighbours(P, cells, drop, r, 100) == 0);  // the droplet: no walls
  CHECK(measures::fluid_neighbours(P, cells, mid, r, 3) == 3);     // the count stops at `enough`
  CHECK(measures::fluid_neighbours(P, cells, mid, 1.5 * dp, 100) == 2);
}

namespace {
// Fluid particles placed by their distance s along a slope from A and n normal to it (m), and
// the run-up measure of them: the slope rises 1 in 10 from A = (0, 0), still water 0.05 m deep
// at A, so the shoreline is at s0 = 0.05 / sin(beta).
struct Tongue {
  static constexpr double dp = 0.01, swl = 0.05, tan_beta = 0.1;
  const double cos_b = 1.0 / std::sqrt(1.0 + tan_beta * tan_beta), sin_b = tan_beta * cos_b;
  const double s0 = swl / sin_b;
  Particles P;
  std::int32_t id = 0;

  void at(double s, double n) {
    P.push_back(s * cos_b - n * sin_b, s * sin_b + n * cos_b, 0.0f, 0.0f, 1000.0f, Kind::Fluid,
                id++);
  }
  void row(double s_from, double s_to, double spacing, double n) {
    for (double s = s_from; s <= s_to + 1e-9; s += spacing) at(s, n);
  }
  double elevation(double s) const { return s * sin_b - swl; }
  measures::RunupResult measure(double link) {
    CellList cells(-0.1, 2.1, -0.1, 0.4, 2.5 * dp);
    const auto order = cells.bin(P.x, P.y);
    P.permute(std::vector<std::size_t>(order.begin(), order.end()));
    RunupSpec slope;
    slope.enabled = true;
    slope.slope_start = Vec2(0.0, 0.0);
    slope.slope_end = Vec2(2.0 * cos_b, 2.0 * sin_b);
    return measures::runup(P, cells, slope, swl, dp, dp, 3, link);
  }
};
constexpr double kLink = 3.4 * Tongue::dp;  // the template's kernel support, 2 h = 3.39 dp
}  // namespace

TEST_CASE("measures: the linked front follows a tongue spread thin along the bed") {
  // the tongue that shifting along the bed leaves (docs/validation.md §4.18): a body of water
  // at the shoreline, then a single row 2.5 dp apart. No particle of the row has 3 neighbours
  // within 2 dp, and pairs of empty dp-bins break the film; every gap is inside the support.
  Tongue T;
  const double body_end = T.s0 + 0.1, tip = body_end + 40 * 2.5 * Tongue::dp;
  for (double n : {0.5, 1.5, 2.5}) T.row(T.s0, body_end, Tongue::dp, n * Tongue::dp);
  T.row(body_end + 2.5 * Tongue::dp, tip, 2.5 * Tongue::dp, 0.5 * Tongue::dp);
  const auto r = T.measure(kLink);
  CHECK(r.linked == doctest::Approx(T.elevation(tip)).epsilon(1e-9));
  CHECK(r.highest_particle == doctest::Approx(T.elevation(tip)).epsilon(1e-9));
  CHECK(r.connected < T.elevation(body_end + 1e-9));
  CHECK(r.film_tip < T.elevation(body_end + 3 * Tongue::dp));
  // a link shorter than the row's gaps stops at the body's end
  CHECK(T.measure(2.0 * Tongue::dp).linked == doctest::Approx(T.elevation(body_end)).epsilon(1e-9));
}

TEST_CASE("measures: the linked front leaves out spray and water cut off from the shoreline") {
  // the no-shift tongue: compact clumps of four hopping up the slope 3 dp apart, then a clump
  // 5 dp beyond the last (spray: further than the support from all the water)
  Tongue T;
  const double body_end = T.s0 + 0.1;
  for (double n : {0.5, 1.5, 2.5}) T.row(T.s0, body_end, Tongue::dp, n * Tongue::dp);
  double s = body_end;
  for (int k = 0; k < 6; ++k) {
    s += 3.0 * Tongue::dp;  // from the last clump's front particles to the next clump's back
    for (double n : {0.5, 1.5}) T.row(s, s + Tongue::dp, Tongue::dp, n * Tongue::dp);
    s += Tongue::dp;
  }
  const double last_clump = s;
  T.row(s + 5.0 * Tongue::dp, s + 6.0 * Tongue::dp, Tongue::dp, 0.5 * Tongue::dp);
  const auto r = T.measure(kLink);
  CHECK(r.linked == doctest::Approx(T.elevation(last_clump)).epsilon(1e-9));
  CHECK(r.highest_particle == doctest::Approx(T.elevation(s + 6.0 * Tongue::dp)).epsilon(1e-9));
  // the clumps have 3 neighbours within 2 dp: the default criterion counts them too
  CHECK(r.connected == doctest::Approx(T.elevation(last_clump)).epsilon(1e-9));

  // water stranded up the slope, with none within a link of the shoreline: no linked front
  Tongue dry;
  dry.row(dry.s0 + 0.3, dry.s0 + 0.4, Tongue::dp, 0.5 * Tongue::dp);
  const auto d = dry.measure(kLink);
  CHECK(d.linked == 0.0);
  CHECK(d.highest_particle > 0.0);
}

TEST_CASE("measures: the linked front follows a chain that doubles back along the slope") {
  // C is linked to the body's end, B only to C (behind C, higher above the bed), D only to B:
  // a sweep up the slope would meet B before C and stop at C; the chain reaches D.
  Tongue T;
  const double dp = Tongue::dp, b = T.s0 + 0.1;
  T.row(T.s0, b, dp, 0.5 * dp);
  T.at(b + 3.0 * dp, 0.5 * dp);  // C: 3 dp from the body's end
  T.at(b + 2.0 * dp, 3.4 * dp);  // B: 3.07 dp from C, 3.52 dp from the body's end
  T.at(b + 5.3 * dp, 3.4 * dp);  // D: 3.3 dp from B, 3.70 dp from C
  CHECK(T.measure(kLink).linked == doctest::Approx(T.elevation(b + 5.3 * dp)).epsilon(1e-9));
}
