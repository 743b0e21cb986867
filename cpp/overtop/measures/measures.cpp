#include "measures/measures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtop::measures {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double surface_at(const Particles& P, KernelType kernel, double h, double mass, double x_g,
                  double dp) {
  return kernels::with_kernel(kernel, h, [&](auto K) {
    const double reach = K.support_radius;
    // Fluid particles within one support of the line, from the cells of its column.
    std::vector<std::size_t> near;
    for (std::size_t j = 0; j < P.size(); ++j)
      if (P.is_fluid(j) && std::fabs(P.x[j] - x_g) < reach) near.push_back(j);
    if (near.empty()) return kNaN;
    double y_low = std::numeric_limits<double>::infinity();
    for (auto j : near) y_low = std::min(y_low, P.y[j]);
    auto fraction = [&](double yq) {
      double s = 0.0;
      for (auto j : near) {
        const double dx = x_g - P.x[j], dy = yq - P.y[j];
        const double r = std::sqrt(dx * dx + dy * dy);
        if (r < reach) s += mass / P.rho[j] * K.W(static_cast<float>(r));
      }
      return s;
    };
    const double step = 0.25 * dp;
    double prev_y = y_low, prev_f = fraction(y_low);
    if (prev_f < 0.5) return kNaN;
    for (double yq = y_low + step;; yq += step) {
      const double f = fraction(yq);
      if (f < 0.5) return prev_y + (prev_f - 0.5) / (prev_f - f) * (yq - prev_y);
      prev_y = yq, prev_f = f;
    }
  });
}

RunupResult runup(const Particles& P, const RunupSpec& slope, double swl, double dp, double film) {
  const Vec2 A = slope.slope_start, B = slope.slope_end;
  const double L = (B - A).norm();
  const Vec2 t = (B - A) / L, n(-t.y(), t.x());
  // Still-water shoreline on the slope: where the slope line reaches y = swl.
  const double s0 = std::clamp((swl - A.y()) / t.y(), 0.0, L);
  const double reach = L + 2.0 * dp;  // bins up to (and just past) the end of the slope
  const int nbins = static_cast<int>(std::ceil(reach / dp)) + 1;
  std::vector<int> count(nbins, 0);
  std::vector<double> s_max(nbins, -1.0);
  RunupResult r{kNaN, kNaN};
  const double film_cap = std::max(4.0 * dp, 4.0 * film);  // ignore spray high above the slope
  double highest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!P.is_fluid(i)) continue;
    const Vec2 d(P.x[i] - A.x(), P.y[i] - A.y());
    const double s = d.dot(t), nn = d.dot(n);
    if (s < s0 || s > reach || nn < -dp || nn > film_cap) continue;
    highest = std::max(highest, P.y[i]);
    const int b = static_cast<int>(s / dp);
    ++count[b];
    s_max[b] = std::max(s_max[b], s);
  }
  if (std::isfinite(highest)) r.highest_particle = highest - swl;
  const int needed = std::max(1, static_cast<int>(std::ceil(film / dp - 1e-9)));
  int b = static_cast<int>(s0 / dp), last_wet = -1, gap = 0;
  for (; b < nbins; ++b) {
    if (count[b] >= needed) {
      last_wet = b, gap = 0;
    } else if (++gap > 1) {
      break;
    }
  }
  if (last_wet >= 0) {
    const double s_tip = std::min(s_max[last_wet], L);
    r.film_tip = A.y() + s_tip * t.y() - swl;
  } else {
    r.film_tip = 0.0;
  }
  return r;
}

double crossing_volume(const Particles& P, double x_c, double particle_volume) {
  long long net = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!P.is_fluid(i)) continue;
    if (P.x0[i] < x_c && P.x[i] >= x_c) ++net;
    if (P.x0[i] >= x_c && P.x[i] < x_c) --net;
  }
  return static_cast<double>(net) * particle_volume;
}

}  // namespace overtop::measures
