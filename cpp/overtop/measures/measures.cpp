#include "measures/measures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtop::measures {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The furthest s (m along the slope) of the particles joined to the shoreline s0 by links
/// shorter than `link` (m), over `by_s`: the particles over the slope with their s, furthest
/// first. NaN where no particle lies within `link` of the shoreline. Every link is followed from
/// those seeds (a stack of particles to visit); a particle's partners are found among those
/// within `link` of it in s.
double linked_front(const Particles& P, const std::vector<std::pair<double, std::size_t>>& by_s,
                    double s0, double link) {
  const std::size_t n = by_s.size();
  std::vector<char> joined(n, 0);
  std::vector<std::size_t> queue;  // positions in by_s
  for (std::size_t k = 0; k < n; ++k)
    if (by_s[k].first < s0 + link) joined[k] = 1, queue.push_back(k);
  const double link2 = link * link;
  double front = kNaN;
  while (!queue.empty()) {
    const std::size_t k = queue.back();
    queue.pop_back();
    const auto [s_k, i] = by_s[k];
    if (!(front >= s_k)) front = s_k;
    // by_s falls with the position: partners lie in (s_k + link, s_k - link) in that order
    const auto first = std::partition_point(by_s.begin(), by_s.end(),
                                            [&](const auto& e) { return e.first >= s_k + link; });
    for (auto it = first; it != by_s.end() && it->first > s_k - link; ++it) {
      const std::size_t m = static_cast<std::size_t>(it - by_s.begin());
      if (joined[m]) continue;
      const double dx = P.x[it->second] - P.x[i], dy = P.y[it->second] - P.y[i];
      if (dx * dx + dy * dy < link2) joined[m] = 1, queue.push_back(m);
    }
  }
  return front;
}
}  // namespace

double surface_at(const Particles& P, KernelType kernel, double h, double mass, double x_g,
                  double dp) {
  return kernels::with_kernel(kernel, h, [&](auto K) {
    const double reach = K.support_radius;
    // Particles within one support of the line: fluid, and the bed's wall particles (so the
    // bed counts as "not air" and the kernel is not truncated next to it).
    std::vector<std::size_t> near;
    double y_low = std::numeric_limits<double>::infinity(), y_high = -y_low;
    for (std::size_t j = 0; j < P.size(); ++j) {
      if (std::fabs(P.x[j] - x_g) >= reach) continue;
      // Walls count only where they face up (a bed, a slope): a side wall rising above the
      // water would otherwise read as water next to it.
      if (!P.is_fluid(j) && P.ny[j] <= 0.5f) continue;
      near.push_back(j);
      if (P.is_fluid(j)) y_low = std::min(y_low, P.y[j]), y_high = std::max(y_high, P.y[j]);
    }
    if (!std::isfinite(y_low)) return kNaN;
    auto fraction = [&](double yq) {
      double s = 0.0;
      for (auto j : near) {
        const double dx = x_g - P.x[j], dy = yq - P.y[j];
        const double r = std::sqrt(dx * dx + dy * dy);
        if (r < reach) s += mass / P.rho[j] * K.W(static_cast<float>(r));
      }
      return s;
    };
    // Up from the lowest fluid particle: into the water (fraction >= 1/2), then out of it.
    const double step = 0.25 * dp;
    double yq = y_low;
    while (fraction(yq) < 0.5)
      if ((yq += step) > y_high + reach) return kNaN;  // no continuous water on this line
    double prev_y = yq, prev_f = fraction(yq);
    for (yq += step;; yq += step) {
      const double f = fraction(yq);
      if (f < 0.5) return prev_y + (prev_f - 0.5) / (prev_f - f) * (yq - prev_y);
      prev_y = yq, prev_f = f;
    }
  });
}

int fluid_neighbours(const Particles& P, const CellList& cells, std::size_t i, double radius,
                     int enough) {
  const double r2 = radius * radius;
  int n = 0;
  cells.for_each_range(P.x[i], P.y[i], [&](std::size_t b, std::size_t e) {
    for (std::size_t j = b; j < e && n < enough; ++j) {
      const double dx = P.x[i] - P.x[j], dy = P.y[i] - P.y[j];
      n += (j != i && P.is_fluid(j) && dx * dx + dy * dy < r2);
    }
  });
  return n;
}

RunupResult runup(const Particles& P, const CellList& cells, const RunupSpec& slope, double swl,
                  double dp, double film, int min_neighbours, double link) {
  const Vec2 A = slope.slope_start, B = slope.slope_end;
  const double L = (B - A).norm();
  const Vec2 t = (B - A) / L, n(-t.y(), t.x());
  // Still-water shoreline on the slope: where the slope line reaches y = swl.
  const double s0 = std::clamp((swl - A.y()) / t.y(), 0.0, L);
  const double reach = L + 2.0 * dp;  // bins up to (and just past) the end of the slope
  const double film_cap = std::max(4.0 * dp, 4.0 * film);  // ignore spray high above the slope
  const int nbins = static_cast<int>(std::ceil(reach / dp)) + 1;
  std::vector<int> count(nbins, 0);
  std::vector<double> s_max(nbins, -1.0);
  std::vector<std::pair<double, std::size_t>> by_s;  // fluid particles over the slope, with s
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!P.is_fluid(i)) continue;
    const Vec2 d(P.x[i] - A.x(), P.y[i] - A.y());
    const double s = d.dot(t), nn = d.dot(n);
    if (s < s0 || s > reach || nn < -dp || nn > film_cap) continue;
    by_s.emplace_back(s, i);
    const int b = static_cast<int>(s / dp);
    ++count[b];
    s_max[b] = std::max(s_max[b], s);
  }
  RunupResult r{0.0, 0.0, 0.0, 0.0, 0.0};  // 0 until the water climbs above the still level
  // The front is where the water reaches along the slope: R is the slope's elevation at the
  // furthest qualifying particle's projection (the wetted line), not the particle's own height.
  auto elevation = [&](double s) { return A.y() + std::min(s, L) * t.y() - swl; };
  std::sort(by_s.begin(), by_s.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  bool have_connected = false;
  for (const auto& [s, i] : by_s) {
    if (!(r.highest_particle > 0.0)) r.highest_particle = elevation(s);
    const int c = fluid_neighbours(P, cells, i, 2.0 * dp, 2 * min_neighbours);
    if (!have_connected && c >= min_neighbours) {
      r.connected = elevation(s);
      have_connected = true;
    }
    if (c >= 2 * min_neighbours) {
      r.connected_strict = elevation(s);
      break;
    }
  }
  const int needed = std::max(1, static_cast<int>(std::ceil(film / dp - 1e-9)));
  int last_wet = -1, gap = 0;
  for (int b = static_cast<int>(s0 / dp); b < nbins; ++b) {
    if (count[b] >= needed) {
      last_wet = b, gap = 0;
    } else if (++gap > 1) {
      break;
    }
  }
  if (last_wet >= 0) r.film_tip = A.y() + std::min(s_max[last_wet], L) * t.y() - swl;
  if (const double s_f = linked_front(P, by_s, s0, link); std::isfinite(s_f))
    r.linked = elevation(s_f);
  return r;
}

double crossing_volume(const Particles& P, double x_c, double particle_volume) {
  long long net = 0;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static) reduction(+ : net)
  for (std::size_t i = 0; i < n; ++i) {
    if (!P.is_fluid(i)) continue;
    if (P.x0[i] < x_c && P.x[i] >= x_c) ++net;
    if (P.x0[i] >= x_c && P.x[i] < x_c) --net;
  }
  return static_cast<double>(net) * particle_volume;
}

}  // namespace overtop::measures
