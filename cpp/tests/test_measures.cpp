// The neighbour count that tells a body of water from spray (measures/measures.hpp): the run-up
// counts particles with at least 3 other fluid particles within 2 dp, and the driver excludes an
// isolated particle whose density leaves the bounds instead of ending the run.
#include <doctest/doctest.h>

#include "overtop/measures/measures.hpp"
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
  CHECK(measures::fluid_neighbours(P, 2, r, 100) == 4);   // mid-film: two on each side
  CHECK(measures::fluid_neighbours(P, 0, r, 100) == 2);   // the film's end
  CHECK(measures::fluid_neighbours(P, 10, r, 100) == 0);  // the droplet: walls do not count
  CHECK(measures::fluid_neighbours(P, 2, r, 3) == 3);     // the count stops at `enough`
  CHECK(measures::fluid_neighbours(P, 2, 1.5 * dp, 100) == 2);
}
