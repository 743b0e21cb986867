// Cell-list neighbour search (neighbours/cell_list.hpp) against the O(N^2) brute force.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "overtop/neighbours/cell_list.hpp"
#include "overtop/neighbours/neighbour_list.hpp"

using namespace overtop;

namespace {

struct Box {
  double x_min, x_max, y_min, y_max;
};

struct Points {
  std::vector<double> x, y;
  void add(double px, double py) {
    x.push_back(px);
    y.push_back(py);
  }
};

/// Uniform in [a, b) from the raw 32-bit generator output (the same numbers on every standard
/// library, unlike std::uniform_real_distribution).
double uniform(std::mt19937& gen, double a, double b) {
  return a + (b - a) * (static_cast<double>(gen()) / 4294967296.0);
}

/// n random points: most inside the grid box, some up to two cells outside it and a few far
/// outside (all clamped into the border cells), plus points exactly on cell edges and corners
/// and pairs just under one cell apart across an edge.
Points random_points(std::uint32_t seed, std::size_t n, const Box& box, double cell) {
  std::mt19937 gen(seed);
  Points p;
  const std::size_t inside = n * 8 / 10, near_out = n / 10;
  for (std::size_t i = 0; i < inside; ++i)
    p.add(uniform(gen, box.x_min, box.x_max), uniform(gen, box.y_min, box.y_max));
  for (std::size_t i = 0; i < near_out; ++i)
    p.add(uniform(gen, box.x_min - 2 * cell, box.x_max + 2 * cell),
          uniform(gen, box.y_min - 2 * cell, box.y_max + 2 * cell));
  for (int i = 0; i < 8; ++i)  // far outside, on every side and corner
    p.add(i % 3 == 0   ? box.x_min - 10 * cell
          : i % 3 == 1 ? box.x_max + 10 * cell
                       : uniform(gen, box.x_min, box.x_max),
          i < 3   ? box.y_min - 7 * cell
          : i < 6 ? box.y_max + 7 * cell
                  : box.y_min);
  const int nx = static_cast<int>((box.x_max - box.x_min) / cell);
  const int ny = static_cast<int>((box.y_max - box.y_min) / cell);
  while (p.x.size() < n) {
    const int a = static_cast<int>(gen() % (nx + 1)), b = static_cast<int>(gen() % (ny + 1));
    const double ex = box.x_min + a * cell, ey = box.y_min + b * cell;  // a grid node
    switch (gen() % 4) {
      case 0:  // a corner
        p.add(ex, ey);
        break;
      case 1:  // on a vertical edge
        p.add(ex, uniform(gen, box.y_min, box.y_max));
        break;
      case 2:  // on a horizontal edge
        p.add(uniform(gen, box.x_min, box.x_max), ey);
        break;
      default:  // a pair just under one cell apart, straddling a vertical edge
        const double y = uniform(gen, box.y_min, box.y_max), d = cell * (1.0 - 1e-12);
        p.add(ex - 0.5 * d, y);
        p.add(ex + 0.5 * d, y);
    }
  }
  return p;
}

/// Sorts the points with the cell list, searches, maps the neighbour indices back through the
/// permutation and compares with the brute force on the unsorted points.
void check_against_brute_force(const Points& p, const Box& box, double cell, double radius) {
  CellList cl(box.x_min, box.x_max, box.y_min, box.y_max, cell);
  const std::vector<std::size_t> order = cl.sort_order(p.x, p.y);
  const std::size_t n = p.x.size();
  REQUIRE(order.size() == n);
  std::vector<char> seen(n, 0);
  for (const std::size_t o : order) {
    REQUIRE(o < n);
    REQUIRE(!seen[o]);
    seen[o] = 1;
  }

  Points s;
  for (const std::size_t o : order) s.add(p.x[o], p.y[o]);
  cl.build_sorted(s.x, s.y);
  // Sorted by cell (row-major) and stable inside a cell.
  for (std::size_t i = 1; i < n; ++i) {
    const int c0 = cl.cell_y(s.y[i - 1]) * cl.nx() + cl.cell_x(s.x[i - 1]);
    const int c1 = cl.cell_y(s.y[i]) * cl.nx() + cl.cell_x(s.x[i]);
    REQUIRE(c0 <= c1);
    if (c0 == c1) REQUIRE(order[i - 1] < order[i]);
  }

  const auto found = cl.neighbour_lists(s.x, s.y, radius);
  const auto expected = brute_force_neighbours(p.x, p.y, radius);
  std::size_t mismatches = 0, pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> mapped;
    for (const std::size_t j : found[i]) mapped.push_back(order[j]);
    std::sort(mapped.begin(), mapped.end());
    pairs += expected[order[i]].size();
    if (mapped != expected[order[i]]) ++mismatches;
  }
  CAPTURE(pairs);
  CHECK(mismatches == 0);
  CHECK(pairs > n);  // the sets are dense enough that the comparison means something
}

}  // namespace

TEST_CASE("cell list equals brute force: random sets, edges, corners, clamped outsiders") {
  struct Setup {
    std::uint32_t seed;
    std::size_t n;
    Box box;
    double cell;
  };
  // Several densities: from ~2 to ~30 points per cell.
  const Setup setups[] = {
      {1u, 500, {0.0, 1.0, 0.0, 0.5}, 0.05},
      {2u, 1500, {-0.3, 0.7, -0.2, 0.3}, 0.04},
      {3u, 3000, {-1.0, 2.0, 0.0, 1.0}, 0.1},
      {4u, 3000, {0.0, 0.3, 0.0, 0.2}, 0.02},
  };
  for (const Setup& su : setups) {
    CAPTURE(su.seed);
    const Points p = random_points(su.seed, su.n, su.box, su.cell);
    for (const double radius : {0.5 * su.cell, 0.9 * su.cell, su.cell}) {
      CAPTURE(radius / su.cell);
      check_against_brute_force(p, su.box, su.cell, radius);
    }
  }
}

TEST_CASE("cell list: construction errors and clamping") {
  CHECK_THROWS_AS(CellList(0.0, 1.0, 0.0, 1.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(CellList(1.0, 1.0, 0.0, 1.0, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(CellList(0.0, 1.0, 0.5, 0.2, 0.1), std::invalid_argument);
  const CellList cl(0.0, 1.0, 0.0, 0.5, 0.1);
  CHECK(cl.cell_x(-5.0) == 0);
  CHECK(cl.cell_x(5.0) == cl.nx() - 1);
  CHECK(cl.cell_y(-5.0) == 0);
  CHECK(cl.cell_y(5.0) == cl.ny() - 1);
  CHECK(cl.cell_x(0.25) == 2);
}

TEST_CASE("neighbour list: every pair within the radius once, segments scheduled largest first") {
  // Three segments' worth of points (NeighbourList has 2048 particles a segment), uneven in
  // density so that the segments differ in size.
  const Box box{0.0, 2.0, 0.0, 1.0};
  const double cell = 0.03;
  Points p = random_points(7u, 7000, box, cell);
  for (std::size_t i = 0; i < p.x.size(); i += 3) p.x[i] *= 0.5;  // denser on the left
  CellList cl(box.x_min, box.x_max, box.y_min, box.y_max, cell);
  const std::vector<std::uint32_t> order = cl.bin(p.x, p.y);
  Points s;
  for (const std::uint32_t o : order) s.add(p.x[o], p.y[o]);
  const std::vector<std::int8_t> kind(s.x.size(), 0);
  const double radius = cell;
  NeighbourList list;
  list.build(cl, s.x, s.y, kind, radius, NeighbourList::Pairs::All);
  const auto& segments = list.segments();
  REQUIRE(segments.size() == 3);

  const auto expected = brute_force_neighbours(s.x, s.y, radius);
  std::size_t mismatches = 0, listed = 0;
  for (const NeighbourList::Segment& g : segments)
    for (std::size_t i = g.first; i < g.last; ++i) {
      std::vector<std::size_t> found;
      for (std::uint32_t t = g.start[i - g.first]; t < g.start[i - g.first + 1]; ++t)
        found.push_back(g.index[t] & NeighbourList::kIndex);
      listed += found.size();
      std::vector<std::size_t> forward;  // the list keeps each pair at its lower index
      for (const std::size_t j : expected[i])
        if (j > i) forward.push_back(j);
      if (found != forward) ++mismatches;
    }
  CHECK(mismatches == 0);
  CHECK(listed == list.pairs());

  // The schedule is a permutation of the segments by non-increasing number of entries.
  const auto& schedule = list.schedule();
  REQUIRE(schedule.size() == segments.size());
  std::vector<char> seen(segments.size(), 0);
  for (std::size_t k = 0; k < schedule.size(); ++k) {
    REQUIRE(schedule[k] < segments.size());
    CHECK(!seen[schedule[k]]);
    seen[schedule[k]] = 1;
    if (k > 0) CHECK(segments[schedule[k - 1]].start.back() >= segments[schedule[k]].start.back());
  }
  CHECK(segments[schedule.front()].start.back() > segments[schedule.back()].start.back());
}
