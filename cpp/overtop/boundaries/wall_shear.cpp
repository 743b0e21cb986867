#include "boundaries/wall_shear.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "boundaries/node_list.hpp"
#include "kernels/kernels.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/particles.hpp"

namespace overtop::boundaries {

WallShear::WallShear(KernelType kernel, double h, double dp, double rho0, double nu,
                     double roughness, std::int32_t first_id, const std::vector<float>& offset_x,
                     const std::vector<float>& offset_y)
    : h_(h),
      dp_(dp),
      rho0_(rho0),
      nu_(nu),
      roughness_(roughness),
      first_id_(first_id),
      offset_x_(offset_x),
      offset_y_(offset_y) {
  for (std::size_t k = 0; k < offset_x_.size(); ++k)
    if (std::hypot(offset_x_[k], offset_y_[k]) >= 2.0 * dp) offset_x_[k] = offset_y_[k] = 0.0f;
  fn_ = kernels::with_kernel(
      kernel, h, [](auto k) -> Fn { return &WallShear::apply_with<typename decltype(k)::shape>; });
}

double WallShear::friction_velocity(double u_t, double y) const {
  const double u = std::fabs(u_t);
  if (!(u > 0.0) || !(y > 0.0)) return 0.0;
  const double laminar = std::sqrt(nu_ * u / y);  // tau = rho nu u / y
  if (roughness_ <= 0.0 && laminar * y / nu_ < kSublayerPlus) return laminar;
  // Log law: Newton's iteration on f(u*) = u* ln(y / y0(u*)) / kappa - u from the laminar value,
  // f'(u*) = (ln(y / y0) + nu / (9 u* y0)) / kappa > 0 (ln(y / y0) is above kappa here); a step
  // to u* <= 0 halves u* instead. About 5 logarithms where the fixed point u* = kappa u /
  // ln(y / y0(u*)) took about 13 (docs/performance.md, session 14).
  double us = std::max(laminar, 1e-6);
  for (int it = 0; it < 50; ++it) {
    const double y0 = nu_ / (9.0 * us) + roughness_ / 30.0;
    if (y <= y0 * std::exp(kKappa)) return laminar;  // within the roughness/sublayer
    const double L = std::log(y / y0);
    const double f = us * L / kKappa - u, df = (L + nu_ / (9.0 * us * y0)) / kKappa;
    double next = us - f / df;
    if (!(next > 0.0)) next = 0.5 * us;
    if (std::fabs(next - us) <= 1e-10 * us) return next;
    us = next;
  }
  return us;
}

void WallShear::apply(Particles& P, const CellList& cells, int reach, const NodeList* nodes) {
  fn_(*this, P, cells, reach, nodes);
}

template <class Shape>
void WallShear::apply_with(WallShear& s, Particles& P, const CellList& cells, int reach,
                           const NodeList* nodes) {
  const kernels::Kernel<Shape> kernel(s.h_);
  const double support2 = static_cast<double>(kernel.support2);
  const double mass = s.rho0_ * s.dp_ * s.dp_;  // kg/m
  const std::size_t n = P.size();
  // The particles are taken in chunks of kChunk indices, handed out to the threads as they come
  // free (the wetted wall is in some parts of the index range only). Each thread lists the
  // accelerations its chunks would add, and where each chunk's part of its list lies; the lists
  // are then added chunk by chunk, in index order: the same additions in the same order as a
  // serial loop over the wall, so the result does not depend on the number of threads.
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (s.scratch_.size() < threads) s.scratch_.resize(threads);
  for (Scratch& sc : s.scratch_) sc.pushes.clear();
  s.chunk_pushes_.resize(chunks);
#pragma omp parallel
  {
    const auto me = static_cast<std::uint32_t>(omp_get_thread_num());
    Scratch& sc = s.scratch_[me];
    std::vector<Push>& out = sc.pushes;
    NodeSupport& near = sc.near;
    std::vector<double>& w = sc.w;
#pragma omp for schedule(dynamic, 1)
    for (std::size_t c = 0; c < chunks; ++c) {
      const auto begin = static_cast<std::uint32_t>(out.size());
      const std::size_t last = std::min(n, (c + 1) * kChunk);
      for (std::size_t b = c * kChunk; b < last; ++b) {
        if (P.is_fluid(b)) continue;
        const auto k = static_cast<std::size_t>(P.id[b] - s.first_id_);
        const double ox = s.offset_x_[k], oy = s.offset_y_[k];
        if (ox == 0.0 && oy == 0.0) continue;  // not in the first layer
        const double dist = std::hypot(ox, oy), nx = ox / dist, ny = oy / dist;
        const double xg = P.x[b] + ox, yg = P.y[b] + oy;
        near.gather(P, nodes, cells, b, xg, yg, reach, support2);
        const std::size_t count = near.size;
        if (w.size() < count) w.resize(count);
        const std::uint32_t* j = near.j.data();
        const double* r2 = near.r2.data();
        double* wj = w.data();
#pragma omp simd
        for (std::size_t t = 0; t < count; ++t)  // W V_j, m^2 per m^2
          wj[t] = kernel.W(static_cast<float>(std::sqrt(r2[t]))) * mass / P.rho[j[t]];
        double sw = 0.0, su = 0.0, sv = 0.0, nearest2 = support2;
        for (std::size_t t = 0; t < count; ++t) {
          nearest2 = std::min(nearest2, r2[t]);
          sw += wj[t], su += wj[t] * P.u[j[t]], sv += wj[t] * P.v[j[t]];
        }
        // Only a wetted wall: fluid within a spacing of the node (y = dp/2 in front of the wall),
        // so that a film one particle thick drags on the bed under it, and the tip of a film on
        // about the length it covers.
        if (!(sw > 0.0) || nearest2 > s.dp_ * s.dp_) continue;
        const double du = su / sw - P.u[b], dv = sv / sw - P.v[b];  // relative to the wall
        const double un = du * nx + dv * ny, tx = du - un * nx, ty = dv - un * ny;
        const double ut = std::hypot(tx, ty);
        if (!(ut > 0.0)) continue;
        const double us = s.friction_velocity(ut, 0.5 * dist);
        // Force per unit width tau ds against the slip (ds = dp along the wall), shared by weight.
        const double force = s.rho0_ * us * us * s.dp_;
        const double fx = -force * tx / ut, fy = -force * ty / ut;
        for (std::size_t t = 0; t < count; ++t) {
          // 1/kg per metre of width, from the weight rounded to float
          const double share = static_cast<float>(wj[t]) / sw / mass;
          out.push_back({j[t], static_cast<float>(fx * share), static_cast<float>(fy * share)});
        }
      }
      s.chunk_pushes_[c] = {me, begin, static_cast<std::uint32_t>(out.size())};
    }
    // (the loop's barrier: every list is complete) The lists are added on all threads, each
    // thread to its own range of particles, reading the chunks in index order: every particle
    // gets its pushes in the serial loop's order.
    const auto team = static_cast<std::size_t>(omp_get_num_threads());
    const auto lo = static_cast<std::uint32_t>(n * me / team);
    const auto hi = static_cast<std::uint32_t>(n * (me + 1) / team);
    for (std::size_t c = 0; c < chunks; ++c) {
      const ChunkPushes& r = s.chunk_pushes_[c];
      const Push* q = s.scratch_[r.thread].pushes.data();
      for (std::uint32_t t = r.begin; t < r.end; ++t)
        if (q[t].j >= lo && q[t].j < hi) P.ax[q[t].j] += q[t].ax, P.ay[q[t].j] += q[t].ay;
    }
  }
}

}  // namespace overtop::boundaries
