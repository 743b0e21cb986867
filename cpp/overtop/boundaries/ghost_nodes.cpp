#include "boundaries/ghost_nodes.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "boundaries/node_list.hpp"
#include "kernels/kernels.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/particles.hpp"

namespace overtop::boundaries {

GhostNodes::GhostNodes(KernelType kernel, double h, double mass, double rho0, std::int32_t first_id,
                       std::vector<float> offset_x, std::vector<float> offset_y)
    : h_(h),
      mass_(mass),
      rho0_(rho0),
      first_id_(first_id),
      offset_x_(std::move(offset_x)),
      offset_y_(std::move(offset_y)) {
  fn_ = kernels::with_kernel(
      kernel, h, [](auto k) -> Fn { return &GhostNodes::apply_with<typename decltype(k)::shape>; });
}

double GhostNodes::ghost_x(const Particles& P, std::size_t i) const {
  return P.x[i] + offset_x_[static_cast<std::size_t>(P.id[i] - first_id_)];
}

double GhostNodes::ghost_y(const Particles& P, std::size_t i) const {
  return P.y[i] + offset_y_[static_cast<std::size_t>(P.id[i] - first_id_)];
}

void GhostNodes::apply(Particles& P, const CellList& cells, int reach,
                       const NodeList* nodes) const {
  fn_(*this, P, cells, reach, nodes);
}

template <class Shape>
void GhostNodes::apply_with(const GhostNodes& g, Particles& P, const CellList& cells, int reach,
                            const NodeList* nodes) {
  const kernels::Kernel<Shape> kernel(g.h_);
  const double m = g.mass_;
  const auto rho0 = static_cast<float>(g.rho0_);
  const double support2 = static_cast<double>(kernel.support2);
  const std::size_t n = P.size();
  const float* rho = P.rho.data();
#pragma omp parallel
  {
    NodeSupport near;             // the fluid within the support of the node
    std::vector<double> W, F, V;  // W (1/m^2), F (1/m^4) and m / rho (m^2) of each
#pragma omp for schedule(dynamic, 64)
    for (std::size_t b = 0; b < n; ++b) {
      if (P.is_fluid(b)) continue;
      const auto k = static_cast<std::size_t>(P.id[b] - g.first_id_);
      const double ox = g.offset_x_[k], oy = g.offset_y_[k];
      const double xg = P.x[b] + ox, yg = P.y[b] + oy;
      near.gather(P, nodes, cells, b, xg, yg, reach, support2);
      const std::size_t count = near.size;
      if (W.size() < count) W.resize(count), F.resize(count), V.resize(count);
      const std::uint32_t* j = near.j.data();
      const double* r2 = near.r2.data();
      double *w = W.data(), *f = F.data(), *v = V.data();
#pragma omp simd
      for (std::size_t t = 0; t < count; ++t) {
        const auto r = static_cast<float>(std::sqrt(r2[t]));
        w[t] = kernel.W(r), f[t] = kernel.F(r), v[t] = m / rho[j[t]];
      }
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
      Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
      for (std::size_t t = 0; t < count; ++t) {
        const double dx = near.dx[t], dy = near.dy[t];
        const Eigen::Vector3d row(w[t], -dx * f[t], -dy * f[t]);  // W and grad_g W = (x_g - x_j) F
        const Eigen::Vector3d col(1.0, dx, dy);
        A.noalias() += v[t] * row * col.transpose();
        rhs += m * row;
      }
      float rho_b = rho0;
      if (std::fabs(A.determinant()) >= kDeterminantLimit) {
        const Eigen::Vector3d s = A.partialPivLu().solve(rhs);  // rho_g, d rho/dx, d rho/dy
        rho_b = static_cast<float>(s(0) - ox * s(1) - oy * s(2));
      } else if (A(0, 0) > 0.0) {
        rho_b = static_cast<float>(rhs(0) / A(0, 0));
      }
      P.rho[b] = std::max(rho_b, rho0);
    }
  }
}

}  // namespace overtop::boundaries
