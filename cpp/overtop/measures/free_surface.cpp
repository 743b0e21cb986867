#include "measures/free_surface.hpp"

#include <cmath>

#include "kernels/kernels.hpp"

namespace overtop::measures {

void free_surface(const Particles& P, const CellList& cells, int reach, KernelType kernel, double h,
                  double mass, std::vector<std::int8_t>& flag) {
  const std::size_t n = P.size();
  flag.assign(n, 0);
  kernels::with_kernel(kernel, h, [&](auto K) {
    const double near2 = 2.0 * h * h;  // (sqrt(2) h)^2: the cone's reach
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      if (!P.is_fluid(i)) continue;
      const Renormalisation L = renormalisation(P, cells, reach, K, mass, i, [](std::size_t) {});
      const double lxx = L.xx, lxy = L.xy, lyy = L.yy, gx = L.gx, gy = L.gy;
      // Smallest eigenvalue of the symmetric 2x2 matrix.
      const double mean = 0.5 * (lxx + lyy), half_gap = std::hypot(0.5 * (lxx - lyy), lxy);
      const double lambda = mean - half_gap;
      if (lambda > FreeSurfaceThresholds::interior) continue;
      if (lambda <= FreeSurfaceThresholds::surface) {
        flag[i] = 1;
        continue;
      }
      const double g = std::hypot(gx, gy);
      if (!(g > 0.0)) continue;  // a symmetric neighbourhood: no direction to the air
      const double nx = -gx / g, ny = -gy / g;  // outward normal
      const double tx = P.x[i] + h * nx, ty = P.y[i] + h * ny;
      bool covered = false;
      cells.for_each_range(P.x[i], P.y[i], reach, [&](std::size_t b, std::size_t e) {
        for (std::size_t j = b; j < e && !covered; ++j) {
          if (j == i) continue;
          const double rx = P.x[j] - P.x[i], ry = P.y[j] - P.y[i];
          const double sx = P.x[j] - tx, sy = P.y[j] - ty;
          if (rx * rx + ry * ry >= near2) {
            covered = sx * sx + sy * sy < h * h;
          } else {
            covered = std::fabs(nx * sx + ny * sy) + std::fabs(-ny * rx + nx * ry) < h;
          }
        }
      });
      flag[i] = covered ? 0 : 1;
    }
  });
}

}  // namespace overtop::measures
