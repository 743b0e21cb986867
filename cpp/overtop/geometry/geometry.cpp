#include "geometry/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace overtop::geometry {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 left_normal(const Vec2& t) { return Vec2(-t.y(), t.x()); }

/// Greedy removal of points closer than `min_dist` to an earlier point (hash grid, O(N)).
std::vector<char> thin_points(const std::vector<Vec2>& pts, double min_dist) {
  std::vector<char> keep(pts.size(), 1);
  auto key = [&](long long i, long long j) { return i * 73856093LL ^ j * 19349663LL; };
  std::unordered_multimap<long long, std::size_t> grid;
  const double inv = 1.0 / min_dist;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const long long ci = static_cast<long long>(std::floor(pts[k].x() * inv));
    const long long cj = static_cast<long long>(std::floor(pts[k].y() * inv));
    bool clash = false;
    for (long long di = -1; di <= 1 && !clash; ++di)
      for (long long dj = -1; dj <= 1 && !clash; ++dj) {
        auto range = grid.equal_range(key(ci + di, cj + dj));
        for (auto it = range.first; it != range.second; ++it)
          if ((pts[it->second] - pts[k]).norm() < min_dist) clash = true;
      }
    if (clash) {
      keep[k] = 0;
    } else {
      grid.emplace(key(ci, cj), k);
    }
  }
  return keep;
}

/// A lattice point (column i, row j) as a set key: the pair itself, so no two points share a key
/// however many rows and columns a region spans (an index i * 1000003 + j collided beyond 1e6
/// rows, and dropped particles).
struct LatticeHash {
  std::size_t operator()(const std::pair<long long, long long>& k) const {
    const auto a = static_cast<unsigned long long>(k.first);
    const auto b = static_cast<unsigned long long>(k.second);
    return std::hash<unsigned long long>{}(a * 0x9E3779B97F4A7C15ULL ^ b);
  }
};

}  // namespace

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double side(const Vec2& p, const Vec2& a, const Vec2& b) { return cross(b - a, p - a); }

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = side(c, a, b), d2 = side(d, a, b), d3 = side(a, c, d), d4 = side(b, c, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on segment pq (collinear)
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on(a, b, c)) || (d2 == 0 && on(a, b, d)) || (d3 == 0 && on(c, d, a)) ||
         (d4 == 0 && on(c, d, b));
}

bool point_in_polygon(const Vec2& p, const std::vector<Vec2>& poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

WallPoints lay_walls(const std::vector<WallSpec>& walls, double dp, int default_layers) {
  WallPoints out;
  auto add = [&](const Vec2& p, const Vec2& n, int w, double depth) {
    out.pos.push_back(p);
    out.normal.push_back(n);
    out.wall.push_back(w);
    out.depth.push_back(depth);
  };
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const auto& pts = walls[w].points;
    const int layers = walls[w].layers > 0 ? walls[w].layers : default_layers;
    for (std::size_t s = 0; s + 1 < pts.size(); ++s) {
      const Vec2 a = pts[s], b = pts[s + 1];
      const double len = (b - a).norm();
      const Vec2 t = (b - a) / len, n = left_normal(t);
      // Points at the segment's ends are shared with the next segment: lay them from this one
      // only at the polyline's last point, so straight joints keep the spacing dp.
      const int count = std::max(1, static_cast<int>(std::lround(len / dp)));
      const double ds = len / count;
      const int last = (s + 2 == pts.size()) ? count : count - 1;
      for (int layer = 0; layer < layers; ++layer) {
        const Vec2 off = -(layer + 0.5) * dp * n;
        for (int k = 0; k <= last; ++k)
          add(a + k * ds * t + off, n, static_cast<int>(w), (layer + 0.5) * dp);
      }
      // Outer side of a corner that turns left (the solid wraps round the vertex): fill the
      // wedge between the two offset rows with arcs of points at the same radii.
      if (s + 2 < pts.size()) {
        const Vec2 t2 = (pts[s + 2] - b).normalized();
        const double turn = std::atan2(cross(t, t2), t.dot(t2));
        if (turn > 1e-9) {
          for (int layer = 0; layer < layers; ++layer) {
            const double r = (layer + 0.5) * dp;
            // m + 1 arcs of at most dp from the row's end at the vertex (phi = 0, which the
            // row leaves out as the vertex's point) to the next row's start (phi = turn).
            // (The vertex end is left out where the rows' ends nearly meet: a slight turn.)
            const int m = std::max(0, static_cast<int>(std::ceil(turn * r / dp - 1e-9)) - 1);
            const int k0 = 2.0 * r * std::sin(0.5 * turn) < 0.5 * dp ? 1 : 0;
            for (int k = k0; k <= m; ++k) {
              const double phi = turn * k / (m + 1);
              // rotate -n by phi (counter-clockwise) around the vertex
              const Vec2 dir = -(std::cos(phi) * n + std::sin(phi) * left_normal(n));
              const Vec2 nn = -dir;
              add(b + r * dir, nn, static_cast<int>(w), r);
            }
          }
        }
      }
    }
  }
  const auto keep = thin_points(out.pos, 0.5 * dp);
  WallPoints thinned;
  for (std::size_t k = 0; k < keep.size(); ++k)
    if (keep[k]) {
      thinned.pos.push_back(out.pos[k]);
      thinned.normal.push_back(out.normal[k]);
      thinned.wall.push_back(out.wall[k]);
      thinned.depth.push_back(out.depth[k]);
    }
  return thinned;
}

bool in_fluid_side(const Vec2& p, const std::vector<WallSpec>& walls, double clearance) {
  double best = std::numeric_limits<double>::infinity(), best_side = 1.0;
  for (const auto& w : walls)
    for (std::size_t s = 0; s + 1 < w.points.size(); ++s) {
      const double d = distance_to_segment(p, w.points[s], w.points[s + 1]);
      if (d < clearance - 1e-9 * clearance) return false;
      if (d < best - 1e-12) {
        best = d;
        best_side = side(p, w.points[s], w.points[s + 1]);
      }
    }
  return best_side > 0.0 || !std::isfinite(best);
}

FluidPoints fill_fluid(const Case& c, double dp,
                       const std::function<double(double)>& surface_offset) {
  FluidPoints out;
  std::unordered_set<std::pair<long long, long long>, LatticeHash> taken;
  const double clearance = 0.5 * dp;
  for (std::size_t region = 0; region < c.fluid.size(); ++region) {
    const FluidRegionSpec& r = c.fluid[region];
    double x0, x1, y0, y1;
    if (r.kind == FluidRegionSpec::Kind::Level) {
      x0 = r.x_min, x1 = r.x_max, y0 = c.y_min, y1 = r.level;
      double top = r.level;
      for (double xs = x0; xs <= x1; xs += dp) top = std::max(top, r.level + surface_offset(xs));
      y1 = top;
    } else {
      x0 = x1 = r.polygon[0].x(), y0 = y1 = r.polygon[0].y();
      for (const auto& q : r.polygon) {
        x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x());
        y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
      }
    }
    const long long i0 = static_cast<long long>(std::floor(x0 / dp - 0.5));
    const long long i1 = static_cast<long long>(std::ceil(x1 / dp - 0.5));
    const long long j0 = static_cast<long long>(std::floor(y0 / dp - 0.5));
    const long long j1 = static_cast<long long>(std::ceil(y1 / dp - 0.5));
    auto inside_domain = [&](const Vec2& p) {
      return p.x() >= c.x_min && p.x() <= c.x_max && p.y() >= c.y_min && p.y() <= c.y_max;
    };
    auto add = [&](const Vec2& p, long long i, long long j, double surface) {
      if (!taken.emplace(i, j).second) return;
      out.pos.push_back(p);
      out.surface.push_back(surface);
      out.region.push_back(static_cast<int>(region));
    };
    double carry = 0.0;  // rows owed to the next column (Level regions)
    for (long long i = i0; i <= i1; ++i) {
      const double px = (static_cast<double>(i) + 0.5) * dp;
      if (r.kind == FluidRegionSpec::Kind::Polygon) {
        for (long long j = j0; j <= j1; ++j) {
          const Vec2 p(px, (static_cast<double>(j) + 0.5) * dp);
          if (point_in_polygon(p, r.polygon) && inside_domain(p) &&
              in_fluid_side(p, c.walls, clearance))
            add(p, i, j, y1);
        }
        continue;
      }
      if (px < x0 || px > x1) continue;
      // A column under a surface `top` (still level + wave): from its lowest lattice point in
      // the fluid, n points spaced (top - y_low) / (n - 1/2), the top one half a spacing below
      // the surface. n is rounded with the remainder carried to the next column, so a wave keeps
      // its volume and its low tails; with no wave and a whole number of rows the column is the
      // plain lattice.
      const double top = r.level + surface_offset(px);
      long long j = j0;
      for (; j <= j1; ++j) {
        const Vec2 p(px, (static_cast<double>(j) + 0.5) * dp);
        if (p.y() >= top) break;
        if (inside_domain(p) && in_fluid_side(p, c.walls, clearance)) break;
      }
      const double y_low = (static_cast<double>(j) + 0.5) * dp;
      if (j > j1 || y_low >= top) continue;
      const double rows = (top - y_low) / dp + 0.5 + carry;
      const double n = std::max(1.0, std::round(rows));
      carry = rows - n;
      const double spacing = n > 1.0 ? (top - y_low) / (n - 0.5) : dp;
      for (int k = 0; k < static_cast<int>(n); ++k) {
        const Vec2 p(px, y_low + k * spacing);
        if (inside_domain(p) && in_fluid_side(p, c.walls, clearance)) add(p, i, j + k, top);
      }
    }
  }
  return out;
}

namespace {

/// Signed depth of p behind segment a -> b (> 0 on the solid, right side) when its foot lies
/// strictly inside the segment; NaN otherwise.
double depth_behind(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = (p - a).dot(ab) / len2;
  if (!(t > 1e-9 && t < 1.0 - 1e-9)) return std::numeric_limits<double>::quiet_NaN();
  return -side(p, a, b) / std::sqrt(len2);
}

}  // namespace

std::vector<BehindWall> fluid_behind_walls(const std::vector<Vec2>& fluid,
                                           const std::vector<WallSpec>& walls, double dp,
                                           int default_layers) {
  std::vector<BehindWall> out;
  if (fluid.empty()) return out;
  // Hash grid of the fluid points, cells dp wide.
  auto key = [](long long i, long long j) {
    return static_cast<unsigned long long>(i) * 0x9E3779B97F4A7C15ULL ^
           static_cast<unsigned long long>(j);
  };
  const double inv = 1.0 / dp;
  std::unordered_multimap<unsigned long long, std::size_t> grid;
  grid.reserve(fluid.size());
  for (std::size_t k = 0; k < fluid.size(); ++k)
    grid.emplace(key(static_cast<long long>(std::floor(fluid[k].x() * inv)),
                     static_cast<long long>(std::floor(fluid[k].y() * inv))),
                 k);
  std::vector<char> flagged(fluid.size(), 0);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const auto& pts = walls[w].points;
    const int layers = walls[w].layers > 0 ? walls[w].layers : default_layers;
    const double reach = (layers + 1) * dp;
    const long long r = static_cast<long long>(std::ceil(reach * inv)) + 1;
    for (std::size_t s = 0; s + 1 < pts.size(); ++s) {
      const Vec2 a = pts[s], b = pts[s + 1];
      const double len = (b - a).norm();
      // Walk the segment in steps of a cell and look at the cells within reach of each step.
      const long long steps = std::max(1LL, static_cast<long long>(std::ceil(len * inv)));
      long long last_ci = std::numeric_limits<long long>::min(), last_cj = last_ci;
      for (long long k = 0; k <= steps; ++k) {
        const Vec2 q = a + (b - a) * (static_cast<double>(k) / static_cast<double>(steps));
        const long long ci = static_cast<long long>(std::floor(q.x() * inv));
        const long long cj = static_cast<long long>(std::floor(q.y() * inv));
        if (ci == last_ci && cj == last_cj) continue;
        last_ci = ci, last_cj = cj;
        for (long long di = -r; di <= r; ++di)
          for (long long dj = -r; dj <= r; ++dj) {
            auto range = grid.equal_range(key(ci + di, cj + dj));
            for (auto it = range.first; it != range.second; ++it) {
              const std::size_t f = it->second;
              if (flagged[f]) continue;
              const double depth = depth_behind(fluid[f], a, b);
              if (depth > 0.0 && depth < reach) {
                flagged[f] = 1;
                out.push_back({f, static_cast<int>(w)});
              }
            }
          }
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const BehindWall& x, const BehindWall& y) { return x.point < y.point; });
  return out;
}

std::vector<OutsideFluid> polygon_points_through_walls(const Case& c, double dp,
                                                       int default_layers) {
  std::vector<OutsideFluid> out;
  for (std::size_t region = 0; region < c.fluid.size(); ++region) {
    const FluidRegionSpec& r = c.fluid[region];
    if (r.kind != FluidRegionSpec::Kind::Polygon) continue;
    double x0 = r.polygon[0].x(), x1 = x0, y0 = r.polygon[0].y(), y1 = y0;
    for (const auto& q : r.polygon) {
      x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x());
      y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
    }
    for (long long i = static_cast<long long>(std::floor(x0 / dp - 0.5));
         i <= static_cast<long long>(std::ceil(x1 / dp - 0.5)); ++i)
      for (long long j = static_cast<long long>(std::floor(y0 / dp - 0.5));
           j <= static_cast<long long>(std::ceil(y1 / dp - 0.5)); ++j) {
        const Vec2 p((static_cast<double>(i) + 0.5) * dp, (static_cast<double>(j) + 0.5) * dp);
        if (p.x() < c.x_min || p.x() > c.x_max || p.y() < c.y_min || p.y() > c.y_max ||
            !point_in_polygon(p, r.polygon) || in_fluid_side(p, c.walls, 0.0))
          continue;
        // On the solid side of its nearest segment: through the wall when beyond its layers.
        double best = std::numeric_limits<double>::infinity();
        int layers = default_layers;
        for (const auto& w : c.walls)
          for (std::size_t s = 0; s + 1 < w.points.size(); ++s) {
            const double d = distance_to_segment(p, w.points[s], w.points[s + 1]);
            if (d < best) best = d, layers = w.layers > 0 ? w.layers : default_layers;
          }
        if (best > (layers + 1) * dp) {
          out.push_back({static_cast<int>(region), p});
          break;  // one point per column is enough to say so
        }
      }
  }
  return out;
}

double bed_elevation(const std::vector<WallSpec>& walls, double x, double y_top) {
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const auto& w : walls)
    for (std::size_t s = 0; s + 1 < w.points.size(); ++s) {
      const Vec2 a = w.points[s], b = w.points[s + 1];
      if (x < std::min(a.x(), b.x()) || x > std::max(a.x(), b.x()) || a.x() == b.x()) continue;
      const double yb = a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
      if (yb <= y_top && (std::isnan(best) || yb > best)) best = yb;
    }
  return best;
}

}  // namespace overtop::geometry
