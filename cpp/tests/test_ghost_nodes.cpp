// Modified DBC ghost nodes (boundaries/ghost_nodes.hpp): the first-order consistent
// interpolation of English et al. (2021) reproduces a linear density field exactly (Liu & Liu
// 2006), falls back to Shepard where the fluid is on one side only, and to rho0 with no fluid.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "overtop/boundaries/ghost_nodes.hpp"
#include "overtop/boundaries/node_list.hpp"
#include "overtop/neighbours/cell_list.hpp"
#include "overtop/particles/particles.hpp"

using namespace overtop;

namespace {

constexpr double kDp = 0.01, kRho0 = 1000.0;
const double kH = 1.2 * std::sqrt(2.0) * kDp;  // coefh 1.2, the default

/// A flat bed y = 0 with `layers` rows of wall particles below it and fluid rows above it
/// (fluid_rows of them, density rho(y)); returns the particles sorted by a cell list.
struct Bed {
  Particles P;
  std::unique_ptr<boundaries::GhostNodes> ghosts;
  std::unique_ptr<CellList> cells;
  std::int32_t first_wall = 0;
  std::vector<float> gx, gy;  // the ghost nodes' offsets
};

template <class Rho>
Bed make_bed(int fluid_rows, int layers, Rho rho) {
  Bed b;
  const int columns = 40;
  std::int32_t id = 0;
  for (int r = 0; r < fluid_rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const double x = (c + 0.5) * kDp, y = (r + 0.5) * kDp;
      b.P.push_back(x, y, 0.0f, 0.0f, static_cast<float>(rho(y)), Kind::Fluid, id++);
    }
  const std::int32_t first_wall = id;
  std::vector<float> gx, gy;
  for (int l = 0; l < layers; ++l)
    for (int c = 0; c < columns; ++c) {
      const double depth = (l + 0.5) * kDp;
      b.P.push_back((c + 0.5) * kDp, -depth, 0.0f, 0.0f, static_cast<float>(kRho0), Kind::Boundary,
                    id++, 0.0f, 1.0f);
      gx.push_back(0.0f);
      gy.push_back(static_cast<float>(2.0 * depth));
    }
  b.ghosts = std::make_unique<boundaries::GhostNodes>(KernelType::WendlandC2, kH, kRho0 * kDp * kDp,
                                                      kRho0, first_wall, gx, gy);
  b.first_wall = first_wall, b.gx = gx, b.gy = gy;
  b.cells = std::make_unique<CellList>(-0.1, 0.5, -0.1, 0.3, 2.0 * kH);
  const auto order = b.cells->bin(b.P.x, b.P.y);
  b.P.permute(std::vector<std::size_t>(order.begin(), order.end()));
  return b;
}

/// Moves every fluid particle by up to 0.3 dp in x and y (seeded) and sorts them again.
void jitter(Bed& b, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> offset(-0.3 * kDp, 0.3 * kDp);
  for (std::size_t i = 0; i < b.P.size(); ++i)
    if (b.P.is_fluid(i)) b.P.x[i] += offset(gen), b.P.y[i] += offset(gen);
  const auto order = b.cells->bin(b.P.x, b.P.y);
  b.P.permute(std::vector<std::size_t>(order.begin(), order.end()));
}

}  // namespace

TEST_CASE("mDBC ghost nodes extrapolate a linear density field exactly") {
  // rho rises linearly with depth (a hydrostatic column of 20 rows); the wall particles must
  // take the field's value at their own position, below the bed.
  const double top = 20 * kDp, slope = 50.0;  // kg/m3 per m
  auto rho = [&](double y) { return kRho0 + slope * (top - y); };
  Bed b = make_bed(20, 3, rho);
  b.ghosts->apply(b.P, *b.cells);
  int checked = 0;
  for (std::size_t i = 0; i < b.P.size(); ++i) {
    if (b.P.is_fluid(i) || b.P.x[i] < 0.1 || b.P.x[i] > 0.3) continue;  // away from the ends
    CHECK(b.P.rho[i] == doctest::Approx(rho(b.P.y[i])).epsilon(2e-6));
    CHECK(b.ghosts->ghost_y(b.P, i) == doctest::Approx(-b.P.y[i]).epsilon(1e-6));
    ++checked;
  }
  CHECK(checked == 3 * 20);
}

TEST_CASE("mDBC ghost nodes: the node list gives the cells' scan to the bit, and says when stale") {
  // A curved density field and a jittered fluid, so that every neighbour set gives other sums.
  auto rho = [](double y) { return kRho0 + 40.0 * y + 900.0 * y * y; };
  Bed b = make_bed(12, 3, rho);
  jitter(b, 7);
  boundaries::NodeList nodes(KernelType::WendlandC2, kH, b.first_wall, b.gx, b.gy,
                             std::numeric_limits<double>::infinity());
  // The wall densities from the list and from the scan of `reach` cells: how many differ.
  auto differ = [&](int reach) {
    Particles listed = b.P;
    b.ghosts->apply(listed, *b.cells, reach, &nodes);
    b.ghosts->apply(b.P, *b.cells, reach);
    int n = 0;
    for (std::size_t i = 0; i < b.P.size(); ++i) n += listed.rho[i] != b.P.rho[i];
    return n;
  };
  // The list's skin: the cells' side less the support (2 h for Wendland C2).
  const double skin = b.cells->cell_size() - 2.0 * kH;
  CHECK(nodes.update(b.P, *b.cells));  // built at the binning
  CHECK(differ(1) == 0);
  // Every fluid particle towards the bed by 0.4 skin (the wall stays): the list still covers.
  for (std::size_t i = 0; i < b.P.size(); ++i)
    if (b.P.is_fluid(i)) b.P.y[i] -= 0.4 * skin;
  CHECK(nodes.update(b.P, *b.cells));
  CHECK(differ(1) == 0);
  // By 6 skins in all (a spacing): water from beyond the list's radius is now well inside the
  // support (near its edge W is below a float's resolution of rho), so the list misses it and
  // must say so; the driver then scans two cells around, as it does once particles drift far.
  for (std::size_t i = 0; i < b.P.size(); ++i)
    if (b.P.is_fluid(i)) b.P.y[i] -= 5.6 * skin;
  CHECK_FALSE(nodes.update(b.P, *b.cells));
  CHECK(differ(2) > 0);
}

TEST_CASE("mDBC ghost nodes: Shepard under a film, rho0 with no fluid, never below rho0") {
  SUBCASE("a single row of fluid: the system is singular, the Shepard mean is taken") {
    Bed b = make_bed(1, 1, [](double) { return 1003.0; });
    b.ghosts->apply(b.P, *b.cells);
    for (std::size_t i = 0; i < b.P.size(); ++i)
      if (!b.P.is_fluid(i) && b.P.x[i] > 0.1 && b.P.x[i] < 0.3)
        CHECK(b.P.rho[i] == doctest::Approx(1003.0).epsilon(1e-5));
  }
  SUBCASE("fluid lighter than rho0 (tension): the wall stays at rho0") {
    Bed b = make_bed(10, 2, [](double) { return 990.0; });
    b.ghosts->apply(b.P, *b.cells);
    for (std::size_t i = 0; i < b.P.size(); ++i)
      if (!b.P.is_fluid(i)) CHECK(b.P.rho[i] == doctest::Approx(kRho0));
  }
  SUBCASE("no fluid near the ghost nodes: rho0") {
    Bed b = make_bed(0, 2, [](double) { return 1010.0; });
    for (std::size_t i = 0; i < b.P.size(); ++i) b.P.rho[i] = 1234.0f;
    b.ghosts->apply(b.P, *b.cells);
    for (std::size_t i = 0; i < b.P.size(); ++i) CHECK(b.P.rho[i] == doctest::Approx(kRho0));
  }
}

TEST_CASE("NodeSupport keeps the fluid within the support of a node, in index order") {
  // The jittered bed: for every wall particle's node, from the node list and from the cells,
  // the same particles as a brute-force test of every particle, with the same separations.
  auto rho = [](double) { return kRho0; };
  Bed b = make_bed(8, 3, rho);
  jitter(b, 11);
  boundaries::NodeList nodes(KernelType::WendlandC2, kH, b.first_wall, b.gx, b.gy,
                             std::numeric_limits<double>::infinity());
  REQUIRE(nodes.update(b.P, *b.cells));
  const double support2 = 4.0 * kH * kH;
  boundaries::NodeSupport listed, scanned;
  std::size_t walls = 0, kept = 0;
  for (std::size_t w = 0; w < b.P.size(); ++w) {
    if (b.P.is_fluid(w)) continue;
    const auto k = static_cast<std::size_t>(b.P.id[w] - b.first_wall);
    const double xg = b.P.x[w] + b.gx[k], yg = b.P.y[w] + b.gy[k];
    listed.gather(b.P, &nodes, *b.cells, w, xg, yg, 1, support2);
    scanned.gather(b.P, nullptr, *b.cells, w, xg, yg, 1, support2);
    std::vector<std::uint32_t> expected;
    for (std::size_t j = 0; j < b.P.size(); ++j) {
      const double dx = b.P.x[j] - xg, dy = b.P.y[j] - yg;
      if (b.P.is_fluid(j) && dx * dx + dy * dy < support2)
        expected.push_back(static_cast<std::uint32_t>(j));
    }
    REQUIRE(listed.size == expected.size());
    REQUIRE(scanned.size == expected.size());
    for (std::size_t t = 0; t < expected.size(); ++t) {
      const std::uint32_t j = expected[t];
      CHECK(listed.j[t] == j);
      CHECK(scanned.j[t] == j);
      CHECK(listed.dx[t] == b.P.x[j] - xg);
      CHECK(listed.dy[t] == b.P.y[j] - yg);
      CHECK(scanned.r2[t] == listed.r2[t]);
    }
    ++walls, kept += expected.size();
  }
  CHECK(walls == 3 * 40);
  CHECK(kept > 0);
}
