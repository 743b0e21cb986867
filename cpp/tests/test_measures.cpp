// The neighbour count that tells a body of water from spray (measures/measures.hpp): the run-up
// counts particles with at least 3 other fluid particles within 2 dp, and the driver excludes an
// isolated particle whose density leaves the bounds instead of ending the run.
#include <doctest/doctest.h>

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
