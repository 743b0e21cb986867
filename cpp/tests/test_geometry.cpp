// Scene geometry (geometry/geometry.hpp): wall particles along the true polylines, the fluid
// lattice, and the planar predicates they rest on.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "overtop/geometry/geometry.hpp"

using namespace overtop;
using namespace overtop::geometry;

namespace {

WallSpec wall(std::vector<Vec2> points, int layers = 0) {
  WallSpec w;
  w.points = std::move(points);
  w.layers = layers;
  return w;
}

/// The closed tank x in [0, L], y >= 0: down the left side, along the bed, up the right side
/// (fluid on the left when walking the polyline, i.e. inside).
WallSpec tank(double length, double height, int layers = 0) {
  return wall({Vec2(0.0, height), Vec2(0.0, 0.0), Vec2(length, 0.0), Vec2(length, height)}, layers);
}

double min_pair_distance(const std::vector<Vec2>& pts) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j)
      best = std::min(best, (pts[i] - pts[j]).norm());
  return best;
}

double nearest_distance(const Vec2& p, const std::vector<Vec2>& pts) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& q : pts) best = std::min(best, (p - q).norm());
  return best;
}

/// Offsets of the points from the directed line a -> b: along it (s, from a) and along its left
/// normal (n, < 0 on the solid side).
struct LineCoords {
  double s, n;
};
LineCoords line_coords(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 t = (b - a).normalized(), nl(-t.y(), t.x());
  return {(p - a).dot(t), (p - a).dot(nl)};
}

/// Every point of the solid within `thickness` of the corner vertex (the solid being all but the
/// fluid's quadrant (fx, fy), as round the outer side of a left turn), on a lattice of spacing
/// dp/2, has a wall point within 0.75 dp: no hole (a lattice of spacing dp has at most 0.71 dp).
void check_corner_filled(const WallPoints& wp, const Vec2& vertex, double fx, double fy,
                         double thickness, double dp) {
  const int n = static_cast<int>(std::ceil(2.0 * thickness / dp));
  double worst = 0.0;
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j) {
      const Vec2 off((i + 0.5) * 0.5 * dp, (j + 0.5) * 0.5 * dp);
      if (off.norm() > thickness || (off.x() * fx > 0.0 && off.y() * fy > 0.0)) continue;
      worst = std::max(worst, nearest_distance(vertex + off, wp.pos));
    }
  CAPTURE(worst / dp);
  CHECK(worst <= 0.75 * dp);
}

}  // namespace

TEST_CASE("lay_walls: straight bed") {
  const double dp = 0.01;
  const int layers = 3;
  const WallPoints wp = lay_walls({wall({Vec2(0.0, 0.0), Vec2(1.0, 0.0)})}, dp, layers);
  REQUIRE(wp.pos.size() == static_cast<std::size_t>(layers * 101));
  REQUIRE(wp.normal.size() == wp.pos.size());
  REQUIRE(wp.wall.size() == wp.pos.size());
  std::map<int, std::vector<double>> rows;  // row k -> abscissae
  for (std::size_t i = 0; i < wp.pos.size(); ++i) {
    const double k = -wp.pos[i].y() / dp - 0.5;  // y = -(k + 1/2) dp
    const int row = static_cast<int>(std::lround(k));
    CHECK(std::fabs(k - row) < 1e-9);
    CHECK(wp.normal[i].x() == doctest::Approx(0.0));
    CHECK(wp.normal[i].y() == doctest::Approx(1.0));
    CHECK(wp.wall[i] == 0);
    rows[row].push_back(wp.pos[i].x());
  }
  REQUIRE(rows.size() == static_cast<std::size_t>(layers));
  for (auto& [row, xs] : rows) {
    CAPTURE(row);
    CHECK(row >= 0);
    CHECK(row < layers);
    std::sort(xs.begin(), xs.end());
    REQUIRE(xs.size() == 101u);
    CHECK(xs.front() == doctest::Approx(0.0));
    for (std::size_t i = 1; i < xs.size(); ++i) CHECK(xs[i] - xs[i - 1] == doctest::Approx(dp));
  }
}

TEST_CASE("lay_walls: a 1:9.31 slope gets normal offsets, not a staircase") {
  const double dp = 0.01, tan_beta = 1.0 / 9.31;  // 0.1074
  const int layers = 3;
  const Vec2 toe(0.0, 0.0), top(0.6, 0.6 * tan_beta);
  // Flat, slope (a left turn at the toe), then a flat crest (a right turn at the top).
  const WallPoints wp =
      lay_walls({wall({Vec2(-0.3, 0.0), toe, top, Vec2(0.9, top.y())})}, dp, layers);
  const double len = (top - toe).norm();
  std::map<int, int> per_row;
  for (const Vec2& p : wp.pos) {
    const LineCoords lc = line_coords(p, toe, top);
    if (lc.s < -1e-12 || lc.s > len - 0.5 * dp) continue;  // the slope's own points
    const double k = -lc.n / dp - 0.5;
    const int row = static_cast<int>(std::lround(k));
    CAPTURE(lc.s);
    CAPTURE(lc.n / dp);
    CHECK(std::fabs(k - row) < 1e-9);  // exactly (k + 1/2) dp from the slope line
    ++per_row[row];
  }
  // The first row (0.5 dp from the line) is complete: one point every ~dp along the slope.
  CHECK(per_row[0] == static_cast<int>(std::lround(len / dp)));
  CHECK(per_row.size() == static_cast<std::size_t>(layers));
  CHECK(min_pair_distance(wp.pos) >= 0.5 * dp * (1.0 - 1e-12));
}

TEST_CASE("lay_walls: the outer corners of a tank (left turns) are filled") {
  const double dp = 0.01, length = 0.3;
  for (const int layers : {1, 2, 3, 4}) {
    CAPTURE(layers);
    const WallPoints wp = lay_walls({tank(length, 0.2, layers)}, dp, 3);
    check_corner_filled(wp, Vec2(0.0, 0.0), 1.0, 1.0, layers * dp, dp);
    check_corner_filled(wp, Vec2(length, 0.0), -1.0, 1.0, layers * dp, dp);
    CHECK(min_pair_distance(wp.pos) >= 0.5 * dp * (1.0 - 1e-12));
  }
}

TEST_CASE("fill_fluid: lattice counts and clearance from the walls") {
  const double dp = 0.005;
  Case c;
  c.dp = dp;
  c.x_min = -0.1, c.x_max = 0.4, c.y_min = -0.1, c.y_max = 0.3;
  c.walls = {tank(0.3, 0.2)};
  auto box = [](double x0, double y0, double x1, double y1) {
    FluidRegionSpec r;
    r.kind = FluidRegionSpec::Kind::Polygon;
    r.polygon = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
    return r;
  };
  auto level = [](double y, double x0, double x1) {
    FluidRegionSpec r;
    r.kind = FluidRegionSpec::Kind::Level;
    r.level = y, r.x_min = x0, r.x_max = x1;
    return r;
  };
  struct Expect {
    const char* what;
    FluidRegionSpec region;
    std::size_t count;
  };
  const Expect cases[] = {
      {"0.1 x 0.05 box in the corner", box(0.0, 0.0, 0.1, 0.05), 20u * 10u},
      {"0.1 x 0.05 box on the bed", box(0.1, 0.0, 0.2, 0.05), 20u * 10u},
      {"0.1 x 0.05 box afloat", box(0.1, 0.1, 0.2, 0.15), 20u * 10u},
      {"level 0.05 across the tank", level(0.05, 0.0, 0.3), 60u * 10u},
      {"level 0.05 wider than the tank", level(0.05, -0.1, 0.4), 60u * 10u},
  };
  for (const Expect& e : cases) {
    CAPTURE(e.what);
    c.fluid = {e.region};
    const FluidPoints fp = fill_fluid(c, dp, [](double) { return 0.0; });
    CHECK(fp.pos.size() == e.count);
    CHECK(fp.surface.size() == fp.pos.size());
    double clearance = std::numeric_limits<double>::infinity();
    for (const Vec2& p : fp.pos)
      for (std::size_t s = 0; s + 1 < c.walls[0].points.size(); ++s)
        clearance = std::min(
            clearance, distance_to_segment(p, c.walls[0].points[s], c.walls[0].points[s + 1]));
    CHECK(clearance >= 0.5 * dp * (1.0 - 1e-9));
  }
}

TEST_CASE("fill_fluid: lattice points a million rows apart are distinct") {
  // Two one-point regions, at column 0 row 1000003 and at column 1 row 0: with the old lattice
  // key i * 1000003 + j they shared a key and the second point was dropped.
  const double dp = 1.0;
  Case c;
  c.dp = dp;
  c.x_min = -1.0, c.x_max = 3.0, c.y_min = -1.0, c.y_max = 2e6;
  auto cell = [&](long long i, long long j) {
    FluidRegionSpec r;
    r.kind = FluidRegionSpec::Kind::Polygon;
    const double x = static_cast<double>(i) * dp, y = static_cast<double>(j) * dp;
    r.polygon = {Vec2(x + 0.25, y + 0.25), Vec2(x + 0.75, y + 0.25), Vec2(x + 0.75, y + 0.75),
                 Vec2(x + 0.25, y + 0.75)};
    return r;
  };
  c.fluid = {cell(0, 1000003), cell(1, 0)};
  const FluidPoints fp = fill_fluid(c, dp, [](double) { return 0.0; });
  REQUIRE(fp.pos.size() == 2u);
  CHECK(fp.pos[0].y() == doctest::Approx(1000003.5));
  CHECK(fp.pos[1].y() == doctest::Approx(0.5));
  c.fluid = {cell(1, 0), cell(1, 0)};  // overlapping regions still give each point once
  CHECK(fill_fluid(c, dp, [](double) { return 0.0; }).pos.size() == 1u);
}

TEST_CASE("fluid_behind_walls and polygon_points_through_walls: fluid on the solid side") {
  const double dp = 0.01;
  Case c;
  c.dp = dp;
  c.x_min = -0.1, c.x_max = 0.4, c.y_min = -0.1, c.y_max = 0.3;
  FluidRegionSpec level;
  level.kind = FluidRegionSpec::Kind::Level;
  level.level = 0.1, level.x_min = 0.0, level.x_max = 0.3;
  c.fluid = {level};
  auto behind = [&] {
    const FluidPoints fp = fill_fluid(c, dp, [](double) { return 0.0; });
    return fluid_behind_walls(fp.pos, c.walls, dp, 3);
  };

  SUBCASE("a tank walked the right way: none") {
    c.walls = {tank(0.3, 0.2)};
    CHECK(behind().empty());
    CHECK(polygon_points_through_walls(c, dp, 3).empty());
  }
  SUBCASE("a one-sided plate standing in the water: the water behind it, next to the bed") {
    c.walls = {tank(0.3, 0.2), wall({Vec2(0.15, 0.0), Vec2(0.15, 0.15)})};  // fluid at x < 0.15
    const auto b = behind();
    REQUIRE(!b.empty());
    CHECK(b.front().wall == 1);
  }
  SUBCASE("a bed walked the wrong way between two side walls") {
    c.walls = {wall({Vec2(0.0, 0.2), Vec2(0.0, 0.0)}), wall({Vec2(0.3, 0.0), Vec2(0.0, 0.0)}),
               wall({Vec2(0.3, 0.0), Vec2(0.3, 0.2)})};
    const auto b = behind();
    REQUIRE(!b.empty());
    CHECK(b.front().wall == 1);
  }
  SUBCASE("a polygon reaching through the tank's side wall") {
    c.walls = {tank(0.3, 0.2)};
    FluidRegionSpec box;
    box.kind = FluidRegionSpec::Kind::Polygon;
    box.polygon = {Vec2(0.2, 0.0), Vec2(0.38, 0.0), Vec2(0.38, 0.1), Vec2(0.2, 0.1)};
    c.fluid = {level, box};
    const auto t = polygon_points_through_walls(c, dp, 3);
    REQUIRE(!t.empty());
    CHECK(t.front().region == 1);
    CHECK(t.front().point.x() > 0.3 + 4 * dp);
    box.polygon = {Vec2(0.2, 0.0), Vec2(0.32, 0.0), Vec2(0.32, 0.1), Vec2(0.2, 0.1)};
    c.fluid = {level, box};  // into the wall's own thickness only: cut off, not an error
    CHECK(polygon_points_through_walls(c, dp, 3).empty());
  }
}

TEST_CASE("point_in_polygon: convex and concave, either orientation") {
  const std::vector<Vec2> ell = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1),
                                 Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)};
  std::vector<Vec2> reversed(ell.rbegin(), ell.rend());
  struct Probe {
    Vec2 p;
    bool inside;
  };
  const Probe probes[] = {
      {Vec2(0.5, 0.5), true},   {Vec2(1.5, 0.5), true},  {Vec2(0.5, 1.5), true},
      {Vec2(1.5, 1.5), false},  {Vec2(3.0, 0.5), false}, {Vec2(-0.1, 0.5), false},
      {Vec2(0.5, -0.1), false}, {Vec2(0.5, 2.1), false}, {Vec2(1.01, 1.99), false},
  };
  for (const Probe& pr : probes) {
    CAPTURE(pr.p.transpose());
    CHECK(point_in_polygon(pr.p, ell) == pr.inside);
    CHECK(point_in_polygon(pr.p, reversed) == pr.inside);
  }
  const std::vector<Vec2> triangle = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  CHECK(point_in_polygon(Vec2(0.2, 0.2), triangle));
  CHECK_FALSE(point_in_polygon(Vec2(0.6, 0.6), triangle));
}

TEST_CASE("segments_intersect: crossing, touching, collinear, disjoint") {
  struct Pair {
    const char* what;
    Vec2 a, b, c, d;
    bool expected;
  };
  const Pair pairs[] = {
      {"crossing", Vec2(0, 0), Vec2(1, 1), Vec2(0, 1), Vec2(1, 0), true},
      {"T: an end on the other's interior", Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(1, 1), true},
      {"shared end point", Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(2, 1), true},
      {"collinear overlap", Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(3, 0), true},
      {"collinear, one inside the other", Vec2(0, 0), Vec2(3, 3), Vec2(1, 1), Vec2(2, 2), true},
      {"collinear, end to end", Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(2, 0), true},
      {"collinear disjoint", Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(3, 0), false},
      {"parallel disjoint", Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(1, 1), false},
      {"lines cross beyond the ends", Vec2(0, 0), Vec2(1, 0), Vec2(2, -1), Vec2(2, 1), false},
      {"near miss of an end", Vec2(0, 0), Vec2(1, 1), Vec2(1.5, 0), Vec2(0.6, 0.5), false},
  };
  for (const Pair& p : pairs) {
    CAPTURE(p.what);
    // The answer does not depend on the order of the segments or of their end points.
    CHECK(segments_intersect(p.a, p.b, p.c, p.d) == p.expected);
    CHECK(segments_intersect(p.b, p.a, p.d, p.c) == p.expected);
    CHECK(segments_intersect(p.c, p.d, p.a, p.b) == p.expected);
    CHECK(segments_intersect(p.d, p.c, p.b, p.a) == p.expected);
  }
}

TEST_CASE("bed_elevation: flat then slope, with a side wall and a roof") {
  const double tan_beta = 1.0 / 9.31;
  const std::vector<WallSpec> walls = {
      wall({Vec2(-1.0, 0.5), Vec2(-1.0, 0.0), Vec2(0.0, 0.0), Vec2(1.0, tan_beta)}),
      wall({Vec2(1.0, 0.4), Vec2(-1.0, 0.4)}),  // a roof, fluid below
  };
  CHECK(bed_elevation(walls, -0.5, 0.3) == 0.0);
  CHECK(bed_elevation(walls, -1.0, 0.3) == 0.0);  // the vertical side wall is no bed
  CHECK(bed_elevation(walls, 0.0, 0.3) == 0.0);
  CHECK(bed_elevation(walls, 0.5, 0.3) == doctest::Approx(0.5 * tan_beta).epsilon(1e-12));
  CHECK(bed_elevation(walls, 1.0, 0.3) == doctest::Approx(tan_beta).epsilon(1e-12));
  CHECK(bed_elevation(walls, 0.5, 1.0) == doctest::Approx(0.4));  // the highest below y_top
  CHECK(std::isnan(bed_elevation(walls, 0.5, 0.01)));             // the slope is above y_top
  CHECK(std::isnan(bed_elevation(walls, 2.0, 1.0)));              // beyond every segment
}
