#include "physics/interactions.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "boundaries/wall_models.hpp"
#include "common/numbers.hpp"
#include "kernels/kernels.hpp"
#include "neighbours/neighbour_list.hpp"

namespace overtop {

namespace {

/// Whether a viscosity term has its own form for fluid-wall pairs (apply_wall).
template <class V, class = void>
struct has_apply_wall : std::false_type {};
template <class V>
struct has_apply_wall<V, std::void_t<decltype(&V::apply_wall)>> : std::true_type {};

/// Whether a viscosity term reads the SPS stress of the pair (terms::LaminarSps).
template <class V, class = void>
struct uses_sps : std::false_type {};
template <class V>
struct uses_sps<V, std::void_t<decltype(V::sps)>> : std::bool_constant<V::sps> {};

/// The pair seen from j: separation and velocity difference reversed, densities swapped (the SPS
/// stress sum is symmetric). (Field by field: a copy of the whole struct would keep the loops
/// from vectorising.)
template <class Viscosity>
inline terms::Pair reversed(const terms::Pair& q) {
  terms::Pair r;
  r.dx = -q.dx, r.dy = -q.dy, r.r2 = q.r2, r.F = q.F, r.dvx = -q.dvx, r.dvy = -q.dvy;
  r.rho_i = q.rho_j, r.rho_j = q.rho_i, r.y_diff = -q.y_diff;
  if constexpr (uses_sps<Viscosity>::value) r.sxx = q.sxx, r.sxy = q.sxy, r.syy = q.syy;
  return r;
}

/// The furthest a segment of the list looks past its end (its buffer's reach).
inline std::size_t look_ahead(const std::vector<NeighbourList::Segment>& segments) {
  std::size_t ahead = 0;
  for (const auto& g : segments) ahead = std::max(ahead, g.span_end - g.last);
  return ahead;
}

/// The first segment whose buffer reaches into segment s: a particle of s sums the buffers of
/// segments [first_reaching, s] that cover it, in segment order.
inline std::size_t first_reaching(const std::vector<NeighbourList::Segment>& segments,
                                  std::size_t s, std::size_t ahead) {
  std::size_t s0 = s;
  while (s0 > 0 && segments[s0 - 1].last + ahead > segments[s].first) --s0;
  return s0;
}

/// The most neighbours one particle of a segment has (the size its j-side buffers need).
inline std::size_t longest_row(const NeighbourList::Segment& g) {
  std::size_t longest = 0;
  for (std::size_t i = g.first; i < g.last; ++i)
    longest = std::max<std::size_t>(longest, g.start[i - g.first + 1] - g.start[i - g.first]);
  return longest;
}

/// Floats in one vector register of the target (the width the pair loop's rows are padded to).
#if defined(__AVX512F__)
constexpr std::size_t kLanes = 16;
#elif defined(__AVX__)
constexpr std::size_t kLanes = 8;
#else
constexpr std::size_t kLanes = 4;
#endif
static_assert(kLanes <= NeighbourList::kPad);

/// A row's length rounded up to whole vectors.
inline std::size_t padded(std::size_t count) { return (count + kLanes - 1) / kLanes * kLanes; }

/// One j-side term of a particle's pairs, computed by a vectorised loop into `from` (by entry),
/// and the segment's sum it adds to, `to` (by particle).
struct Into {
  const float* from;
  float* to;
};

/// Adds the j-side terms of one particle's pairs to the segment's sums (the j of a list are
/// distinct), all of them in one pass over the entries.
template <class... Terms>
inline void scatter(const std::uint32_t* nb, std::size_t count, Terms... terms) {
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t j = nb[t] & NeighbourList::kIndex;
    ((terms.to[j] += terms.from[t]), ...);
  }
}

/// The viscosity of a pair on its first particle, fluid-fluid or (a term's apply_wall, where it
/// has one) with a wall particle as the second; added to (ax, ay) as one sum.
template <class Viscosity>
inline void viscosity(const terms::Pair& q, const terms::Constants& k, bool wall_partner, float& ax,
                      float& ay) {
  float fx = 0.0f, fy = 0.0f, wx = 0.0f, wy = 0.0f;
  Viscosity::apply(q, k, fx, fy);
  if constexpr (has_apply_wall<Viscosity>::value) {
    Viscosity::apply_wall(q, k, wx, wy);
  } else {
    wx = fx, wy = fy;
  }
  ax += wall_partner ? wx : fx;
  ay += wall_partner ? wy : fy;
}

/// The pair loop, instantiated once per combination of terms: each pair of the neighbour list
/// (i < j) is computed once and acts on both particles (the pressure and viscosity forces are
/// opposite, the continuity terms equal, density diffusion and the wall terms each side's own:
/// every term is applied from both ends, with the pair reversed for j).
///
/// Threads need no atomics: a segment of the list adds its particles' (j-side) terms into its
/// own buffer, which covers the particles it looks ahead to; the buffers are then summed per
/// particle in segment order. The segments depend on the particle count only, so the sums, and
/// the results, are the same on any number of threads.
///
/// The inner loops are written to vectorise (omp simd): no branches (a pair beyond the support,
/// in the list's skin, gets F = 0, so every term it feeds adds an exact zero; a term that applies
/// to some pairs only is selected), the wall flag comes with the index, the constants are
/// private copies, and the j's of one list are distinct, so the j-side additions do not collide.
/// A row runs in whole vectors: the lanes past its end read the entries after it
/// (NeighbourList::kPad) and are masked like pairs beyond the support, instead of a scalar
/// remainder loop, which cost as much as the row's vector iterations for rows of ~18 pairs.
///
/// kShift (numerics.shifting): the same pairs also sum particle shifting's concentration
/// gradient and divergence of position (ShiftField), over fluid and wall neighbours alike.
template <class Shape, class Viscosity, class Diffusion, class Wall, bool kShift>
Interaction::Result pair_loop(Particles& P, const Interaction::Work& w) {
  const kernels::Kernel<Shape> kernel(w.h);
  const terms::Constants k = w.k;
  const double* x = P.x.data();
  const double* y = P.y.data();
  const float* u = P.u.data();
  const float* v = P.v.data();
  const float* rho = P.rho.data();
  const std::int8_t* kind = P.kind.data();
  const float* wnx = P.nx.data();
  const float* wny = P.ny.data();
  const float* pr = w.prho2;
  constexpr bool kSps = uses_sps<Viscosity>::value;
  const float* sxx = w.sps_xx;
  const float* sxy = w.sps_xy;
  const float* syy = w.sps_yy;
  const double* x_ref = w.list->x_ref();
  const double* y_ref = w.list->y_ref();
  constexpr std::int8_t kFluid = static_cast<std::int8_t>(Kind::Fluid);
  constexpr std::uint32_t kIndex = NeighbourList::kIndex, kNotFluid = NeighbourList::kNotFluid;
  const auto& segments = w.list->segments();
  const auto& schedule = w.list->schedule();
  const std::size_t nseg = segments.size();
  std::vector<Interaction::Sums>& sums = *w.sums;
  sums.resize(nseg);

  std::vector<Interaction::Sums>& scratch = *w.scratch;  // per thread: one particle's j-sides
  scratch.resize(static_cast<std::size_t>(omp_get_max_threads()));

  float max_visc = 0.0f;
  double moved2 = 0.0;  // the largest squared displacement since the list was built
#pragma omp parallel firstprivate(kernel, k) reduction(max : max_visc, moved2)
  {
    Interaction::Sums& J = scratch[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 1)
    for (std::size_t order = 0; order < nseg; ++order) {
      const std::size_t s = schedule[order];  // the largest segments first
      const NeighbourList::Segment& g = segments[s];
      const float support2 = kernel.support2;
      Interaction::Sums& S = sums[s];
      const std::size_t longest = padded(longest_row(g));
      if (J.ax.size() < longest) J.ax.resize(longest), J.ay.resize(longest), J.dr.resize(longest);
      if (kShift && J.gx.size() < longest)
        J.gx.resize(longest), J.gy.resize(longest), J.dv.resize(longest);
      float* const jx = J.ax.data();
      float* const jy = J.ay.data();
      float* const jd = J.dr.data();
      float* const jgx = J.gx.data();
      float* const jgy = J.gy.data();
      float* const jdv = J.dv.data();
      const std::size_t span = g.span_end - g.first;
      S.ax.assign(span, 0.0f), S.ay.assign(span, 0.0f), S.dr.assign(span, 0.0f);
      if constexpr (kShift)
        S.gx.assign(span, 0.0f), S.gy.assign(span, 0.0f), S.dv.assign(span, 0.0f);
      const std::size_t o = g.first;
      // Indexed by particle: b*[j] for j in [g.first, g.span_end).
      float* const bx = S.ax.data();
      float* const by = S.ay.data();
      float* const bd = S.dr.data();
      float* const bgx = S.gx.data();
      float* const bgy = S.gy.data();
      float* const bdv = S.dv.data();
      // A row's j-side terms into the segment's sums, in one pass over its entries.
      auto scatter_row = [&](const std::uint32_t* nb, std::size_t count) {
        if constexpr (kShift)
          scatter(nb, count, Into{jx, bx - o}, Into{jy, by - o}, Into{jd, bd - o},
                  Into{jgx, bgx - o}, Into{jgy, bgy - o}, Into{jdv, bdv - o});
        else
          scatter(nb, count, Into{jx, bx - o}, Into{jy, by - o}, Into{jd, bd - o});
      };
      float seg_vmax = 0.0f;
      double seg_moved2 = 0.0;
      for (std::size_t i = g.first; i < g.last; ++i) {
        const std::uint32_t* nb = g.index.data() + g.start[i - o];
        const std::size_t count = g.start[i - o + 1] - g.start[i - o];
        const double xi = x[i], yi = y[i];
        const float ui = u[i], vi = v[i], rhoi = rho[i], pri = pr[i];
        const double mx = xi - x_ref[i], my = yi - y_ref[i];
        seg_moved2 = std::max(seg_moved2, mx * mx + my * my);
        float ax = 0.0f, ay = 0.0f, dr = 0.0f, vmax = 0.0f;
        float gcx = 0.0f, gcy = 0.0f, divr = 0.0f;       // shifting: grad C, div r
        const float vol_i = kShift ? k.m / rhoi : 0.0f;  // m^2 (m3/m)
        float sxx_i = 0.0f, sxy_i = 0.0f, syy_i = 0.0f;  // tau_i / rho_i^2 (laminar+sps)
        if constexpr (kSps) sxx_i = sxx[i], sxy_i = sxy[i], syy_i = syy[i];
        if (kind[i] == kFluid) {
          const std::size_t lanes = padded(count);
#pragma omp simd reduction(+ : ax, ay, dr, gcx, gcy, divr) reduction(max : vmax)
          for (std::size_t t = 0; t < lanes; ++t) {
            const std::uint32_t entry = nb[t];
            const std::uint32_t j = entry & kIndex;
            const bool fluid_j = (entry & kNotFluid) == 0;
            terms::Pair q;
            q.dx = static_cast<float>(xi - x[j]);
            q.dy = static_cast<float>(yi - y[j]);
            q.r2 = q.dx * q.dx + q.dy * q.dy;
            // In the sums: in the row (not a lane past its end), inside the support, and not a
            // wall that acts by its own force below.
            const bool sph = (t < count) & (q.r2 < support2) & (fluid_j | Wall::wall_as_fluid);
            const float Fk = kernel.F(std::sqrt(q.r2));
            q.F = sph ? Fk : 0.0f;
            q.dvx = ui - u[j];
            q.dvy = vi - v[j];
            q.rho_i = rhoi;
            q.rho_j = rho[j];
            q.y_diff = q.dy;
            if constexpr (kSps) {
              q.sxx = sxx_i + sxx[j], q.sxy = sxy_i + sxy[j], q.syy = syy_i + syy[j];
            }
            const terms::Pair qj = reversed<Viscosity>(q);
            const float vr = q.dvx * q.dx + q.dvy * q.dy;
            const float continuity = k.m * vr * q.F;
            const float fp = -k.m * (pri + pr[j]) * q.F;
            float vix = 0.0f, viy = 0.0f, vjx = 0.0f, vjy = 0.0f;
            viscosity<Viscosity>(q, k, !fluid_j, vix, viy);
            viscosity<Viscosity>(qj, k, false, vjx, vjy);
            const float di = Diffusion::apply(q, k), dj = Diffusion::apply(qj, k);
            ax += fp * q.dx + vix;
            ay += fp * q.dy + viy;
            dr += continuity + (fluid_j ? di : 0.0f);
            jx[t] = fp * qj.dx + vjx;
            jy[t] = fp * qj.dy + vjy;
            jd[t] = continuity + (fluid_j ? dj : 0.0f);
            const float visc = std::fabs(vr) / (q.r2 + k.eta2);
            vmax = std::max(vmax, sph ? visc : 0.0f);
            if constexpr (kShift) {  // grad_i W = r_ij F; walls count (kShift needs wall_as_fluid)
              const float vol_j = k.m / q.rho_j;
              gcx += vol_j * q.F * q.dx, gcy += vol_j * q.F * q.dy, divr -= vol_j * q.F * q.r2;
              jgx[t] = -vol_i * q.F * q.dx, jgy[t] = -vol_i * q.F * q.dy;
              jdv[t] = -vol_i * q.F * q.r2;
            }
          }
          scatter_row(nb, count);
          if constexpr (!Wall::wall_as_fluid) {
            for (std::size_t t = 0; t < count; ++t) {
              if ((nb[t] & kNotFluid) == 0) continue;
              const std::uint32_t j = nb[t] & kIndex;
              terms::Pair q{};
              q.dx = static_cast<float>(xi - x[j]);
              q.dy = static_cast<float>(yi - y[j]);
              q.r2 = q.dx * q.dx + q.dy * q.dy;
              if (q.r2 >= support2) continue;
              Wall::wall_force(q, wnx[j], wny[j], k, ax, ay);
            }
          }
        } else if constexpr (Wall::wall_as_fluid) {
          // A dynamic wall particle (its list holds only fluid): continuity on both, and the
          // pressure and wall viscosity on the fluid particle.
          const std::size_t lanes = padded(count);
#pragma omp simd reduction(+ : dr) reduction(max : vmax)
          for (std::size_t t = 0; t < lanes; ++t) {
            const std::uint32_t j = nb[t] & kIndex;
            terms::Pair q;
            q.dx = static_cast<float>(xi - x[j]);
            q.dy = static_cast<float>(yi - y[j]);
            q.r2 = q.dx * q.dx + q.dy * q.dy;
            const bool sph = (t < count) & (q.r2 < support2);
            const float Fk = kernel.F(std::sqrt(q.r2));
            q.F = sph ? Fk : 0.0f;
            q.dvx = ui - u[j];
            q.dvy = vi - v[j];
            q.rho_i = rhoi;
            q.rho_j = rho[j];
            q.y_diff = q.dy;
            if constexpr (kSps) {
              q.sxx = sxx_i + sxx[j], q.sxy = sxy_i + sxy[j], q.syy = syy_i + syy[j];
            }
            const terms::Pair qj = reversed<Viscosity>(q);
            const float vr = q.dvx * q.dx + q.dvy * q.dy;
            const float continuity = k.m * vr * q.F;
            const float fp = -k.m * (pri + pr[j]) * q.F;
            float vjx = 0.0f, vjy = 0.0f;
            viscosity<Viscosity>(qj, k, true, vjx, vjy);
            dr += continuity;
            jx[t] = fp * qj.dx + vjx;
            jy[t] = fp * qj.dy + vjy;
            jd[t] = continuity;
            const float visc = std::fabs(vr) / (q.r2 + k.eta2);
            vmax = std::max(vmax, sph ? visc : 0.0f);
            if constexpr (kShift) {  // the wall particle's share of its fluid partners' sums
              jgx[t] = -vol_i * q.F * q.dx, jgy[t] = -vol_i * q.F * q.dy;
              jdv[t] = -vol_i * q.F * q.r2;
            }
          }
          scatter_row(nb, count);
        } else {
          // A repulsive wall particle: its force on the fluid particles after it in the list.
          for (std::size_t t = 0; t < count; ++t) {
            const std::uint32_t j = nb[t] & kIndex;
            terms::Pair q{};  // seen from the fluid particle j
            q.dx = static_cast<float>(x[j] - xi);
            q.dy = static_cast<float>(y[j] - yi);
            q.r2 = q.dx * q.dx + q.dy * q.dy;
            if (q.r2 >= support2) continue;
            Wall::wall_force(q, wnx[i], wny[i], k, bx[j - o], by[j - o]);
          }
        }
        bx[i - o] += ax;
        by[i - o] += ay;
        bd[i - o] += dr;
        if constexpr (kShift) bgx[i - o] += gcx, bgy[i - o] += gcy, bdv[i - o] += divr;
        seg_vmax = std::max(seg_vmax, vmax);
      }
      max_visc = std::max(max_visc, seg_vmax);
      moved2 = std::max(moved2, seg_moved2);
    }
  }

  // Each particle's sum over the buffers that cover it, in segment order; gravity on the fluid.
  float* out_ax = P.ax.data();
  float* out_ay = P.ay.data();
  float* out_dr = P.drho.data();
  if constexpr (kShift) {
    const std::size_t n = P.size();
    w.shift->gcx.resize(n), w.shift->gcy.resize(n), w.shift->divr.resize(n);
  }
  float* out_gx = w.shift ? w.shift->gcx.data() : nullptr;
  float* out_gy = w.shift ? w.shift->gcy.data() : nullptr;
  float* out_dv = w.shift ? w.shift->divr.data() : nullptr;
  const std::size_t ahead = look_ahead(segments);
  float max_accel2 = 0.0f;
#pragma omp parallel for schedule(dynamic, 1) reduction(max : max_accel2)
  for (std::size_t s = 0; s < nseg; ++s) {
    const NeighbourList::Segment& g = segments[s];
    const std::size_t s0 = first_reaching(segments, s, ahead);
    for (std::size_t i = g.first; i < g.last; ++i) {
      float ax = 0.0f, ay = 0.0f, dr = 0.0f, gx = 0.0f, gy = 0.0f, dv = 0.0f;
      for (std::size_t r = s0; r <= s; ++r) {
        const NeighbourList::Segment& h = segments[r];
        if (i >= h.span_end) continue;
        ax += sums[r].ax[i - h.first];
        ay += sums[r].ay[i - h.first];
        dr += sums[r].dr[i - h.first];
        if constexpr (kShift) {
          gx += sums[r].gx[i - h.first], gy += sums[r].gy[i - h.first];
          dv += sums[r].dv[i - h.first];
        }
      }
      if constexpr (kShift) {
        const bool fluid = kind[i] == kFluid;
        out_gx[i] = fluid ? gx : 0.0f, out_gy[i] = fluid ? gy : 0.0f, out_dv[i] = fluid ? dv : 0.0f;
      }
      if (kind[i] == kFluid) {
        ay -= k.gravity;
        const float a2 = ax * ax + ay * ay;
        max_accel2 = a2 > max_accel2 ? a2 : max_accel2;
      } else {
        ax = 0.0f, ay = 0.0f;  // walls do not move by the fluid's forces; repulsive ones keep
        // their density, and those of the modified DBC take it from their ghost nodes
        if (!Wall::wall_as_fluid || Wall::density_from_ghost) dr = 0.0f;
      }
      out_ax[i] = ax;
      out_ay[i] = ay;
      out_dr[i] = dr;
    }
  }
  return {{std::sqrt(max_accel2), max_visc}, moved2};
}

/// laminar+sps, the first pass: the SPH velocity gradient of every fluid particle over its fluid
/// neighbours, grad u_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij (V_j = m / rho_j), then its
/// eddy viscosity and SPS stress (terms::sps_stress), stored as tau / rho^2 for the pair loop.
/// Fluid-fluid pairs only (a wall particle's velocity is no sample of the flow's shear: the
/// wall's friction is numerics.wall_friction's). Each pair of the list is computed once for both
/// ends, as in pair_loop: the pair's (u_j - u_i) (x) grad_i W_ij is the same seen from j (both
/// factors change sign), weighted by V_j on i and by V_i on j; the same segment buffers make the
/// sums the same on any number of threads.
template <class Shape>
float sps_pass(const Particles& P, const Interaction::SpsWork& w) {
  const kernels::Kernel<Shape> kernel(w.h);
  const terms::Constants k = w.k;
  const std::size_t n = P.size();
  SpsField& f = *w.field;
  for (auto* a : {&f.dudx, &f.dudy, &f.dvdx, &f.dvdy, &f.nu_t, &f.xx, &f.xy, &f.yy, &f.volume})
    a->resize(n);
  const double* x = P.x.data();
  const double* y = P.y.data();
  const float* u = P.u.data();
  const float* v = P.v.data();
  const float* rho = P.rho.data();
  const std::int8_t* kind = P.kind.data();
  float* vol = f.volume.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) vol[i] = k.m / rho[i];

  constexpr std::int8_t kFluid = static_cast<std::int8_t>(Kind::Fluid);
  constexpr std::uint32_t kIndex = NeighbourList::kIndex, kNotFluid = NeighbourList::kNotFluid;
  const auto& segments = w.list->segments();
  const auto& schedule = w.list->schedule();
  const std::size_t nseg = segments.size();
  std::vector<Interaction::GradientSums>& sums = *w.sums;
  sums.resize(nseg);
  std::vector<Interaction::GradientSums>& scratch = *w.scratch;  // per thread: j-sides
  scratch.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel firstprivate(kernel)
  {
    Interaction::GradientSums& J = scratch[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 1)
    for (std::size_t order = 0; order < nseg; ++order) {
      const std::size_t s = schedule[order];  // the largest segments first
      const NeighbourList::Segment& g = segments[s];
      const float support2 = kernel.support2;
      Interaction::GradientSums& S = sums[s];
      const std::size_t longest = padded(longest_row(g));
      for (auto* a : {&J.xx, &J.xy, &J.yx, &J.yy})
        if (a->size() < longest) a->resize(longest);
      const std::size_t span = g.span_end - g.first, o = g.first;
      for (auto* a : {&S.xx, &S.xy, &S.yx, &S.yy}) a->assign(span, 0.0f);
      float *jxx = J.xx.data(), *jxy = J.xy.data(), *jyx = J.yx.data(), *jyy = J.yy.data();
      // Indexed by particle: b*[j] for j in [g.first, g.span_end).
      float *bxx = S.xx.data() - o, *bxy = S.xy.data() - o;
      float *byx = S.yx.data() - o, *byy = S.yy.data() - o;
      for (std::size_t i = g.first; i < g.last; ++i) {
        if (kind[i] != kFluid) continue;
        const std::uint32_t* nb = g.index.data() + g.start[i - o];
        const std::size_t count = g.start[i - o + 1] - g.start[i - o];
        const double xi = x[i], yi = y[i];
        const float ui = u[i], vi = v[i], vol_i = vol[i];
        float gxx = 0.0f, gxy = 0.0f, gyx = 0.0f, gyy = 0.0f;  // d u/dx, du/dy, dv/dx, dv/dy
        const std::size_t lanes = padded(count);
#pragma omp simd reduction(+ : gxx, gxy, gyx, gyy)
        for (std::size_t t = 0; t < lanes; ++t) {
          const std::uint32_t entry = nb[t];
          const std::uint32_t j = entry & kIndex;
          const auto dx = static_cast<float>(xi - x[j]), dy = static_cast<float>(yi - y[j]);
          const float r2 = dx * dx + dy * dy;
          const float Fk = kernel.F(std::sqrt(r2));
          const bool in = (t < count) & (r2 < support2) & ((entry & kNotFluid) == 0);
          const float F = in ? Fk : 0.0f;  // 1/m^4
          const float du = (u[j] - ui) * F, dv = (v[j] - vi) * F;
          const float vol_j = vol[j];
          gxx += vol_j * du * dx, gxy += vol_j * du * dy;
          gyx += vol_j * dv * dx, gyy += vol_j * dv * dy;
          jxx[t] = vol_i * du * dx, jxy[t] = vol_i * du * dy;
          jyx[t] = vol_i * dv * dx, jyy[t] = vol_i * dv * dy;
        }
        scatter(nb, count, Into{jxx, bxx}, Into{jxy, bxy}, Into{jyx, byx}, Into{jyy, byy});
        bxx[i] += gxx, bxy[i] += gxy, byx[i] += gyx, byy[i] += gyy;
      }
    }
  }

  // Each particle's gradient, summed over the buffers that cover it in segment order, and its
  // stress (zero at wall particles: their pairs are not in the sums).
  const std::size_t ahead = look_ahead(segments);
  float nu_max = 0.0f;
#pragma omp parallel for schedule(dynamic, 1) reduction(max : nu_max)
  for (std::size_t s = 0; s < nseg; ++s) {
    const NeighbourList::Segment& g = segments[s];
    const std::size_t s0 = first_reaching(segments, s, ahead);
    for (std::size_t i = g.first; i < g.last; ++i) {
      float gxx = 0.0f, gxy = 0.0f, gyx = 0.0f, gyy = 0.0f;
      for (std::size_t r = s0; r <= s; ++r) {
        const NeighbourList::Segment& h = segments[r];
        if (i >= h.span_end) continue;
        gxx += sums[r].xx[i - h.first], gxy += sums[r].xy[i - h.first];
        gyx += sums[r].yx[i - h.first], gyy += sums[r].yy[i - h.first];
      }
      f.dudx[i] = gxx, f.dudy[i] = gxy, f.dvdx[i] = gyx, f.dvdy[i] = gyy;
      if (kind[i] == kFluid) {
        const terms::SpsStress t = terms::sps_stress(gxx, gxy, gyx, gyy, k);
        const float one_rho = 1.0f / rho[i];  // tau / rho^2 = (tau / rho) / rho
        f.nu_t[i] = t.nu_t, f.xx[i] = t.xx * one_rho, f.xy[i] = t.xy * one_rho;
        f.yy[i] = t.yy * one_rho;
        nu_max = std::max(nu_max, t.nu_t);
      } else {
        f.nu_t[i] = f.xx[i] = f.xy[i] = f.yy[i] = 0.0f;
      }
    }
  }
  return nu_max;
}

template <class Shape, class Viscosity, class Diffusion, class Wall>
Interaction::Fn pick_shift(bool shifting) {
  if constexpr (Wall::wall_as_fluid) {
    if (shifting) return &pair_loop<Shape, Viscosity, Diffusion, Wall, true>;
  }
  return &pair_loop<Shape, Viscosity, Diffusion, Wall, false>;
}

template <class Shape, class Viscosity, class Diffusion>
Interaction::Fn pick_wall(const Numerics& nm, std::string& d) {
  const bool shifting = nm.shifting != ShiftingType::None;
  if (nm.boundary == BoundaryType::MonaghanKos) {
    d += std::string("; walls ") + boundaries::MonaghanKos::name;
    return pick_shift<Shape, Viscosity, Diffusion, boundaries::MonaghanKos>(shifting);
  }
  if (nm.boundary == BoundaryType::MDBC) {
    d += std::string("; walls ") + boundaries::ModifiedDynamicBoundary::name;
    return pick_shift<Shape, Viscosity, Diffusion, boundaries::ModifiedDynamicBoundary>(shifting);
  }
  d += std::string("; walls ") + boundaries::DynamicBoundary::name;
  return pick_shift<Shape, Viscosity, Diffusion, boundaries::DynamicBoundary>(shifting);
}

template <class Shape, class Viscosity>
Interaction::Fn pick_diffusion(const Numerics& nm, std::string& d) {
  switch (nm.density_diffusion) {
    case DensityDiffusionType::None:
      d += std::string("; density diffusion ") + terms::NoDiffusion::name;
      return pick_wall<Shape, Viscosity, terms::NoDiffusion>(nm, d);
    case DensityDiffusionType::MolteniColagrossi:
      d += std::string("; density diffusion ") + terms::MolteniColagrossi::name;
      return pick_wall<Shape, Viscosity, terms::MolteniColagrossi>(nm, d);
    case DensityDiffusionType::Fourtakas:
      break;
  }
  d += std::string("; density diffusion ") + terms::Fourtakas::name;
  return pick_wall<Shape, Viscosity, terms::Fourtakas>(nm, d);
}

template <class Shape>
Interaction::Fn pick_viscosity(const Numerics& nm, std::string& d) {
  if (nm.viscosity == ViscosityType::LaminarSPS) {
    d += std::string("; viscosity ") + terms::LaminarSps::name + ", Cs " + fmt(nm.sps_cs) +
         ", C_I " + fmt(nm.sps_ci);
    return pick_diffusion<Shape, terms::LaminarSps>(nm, d);
  }
  if (nm.viscosity == ViscosityType::Laminar) {
    d += std::string("; viscosity ") + terms::LaminarViscosity::name;
    return pick_diffusion<Shape, terms::LaminarViscosity>(nm, d);
  }
  d += std::string("; viscosity ") + terms::ArtificialViscosity::name;
  return pick_diffusion<Shape, terms::ArtificialViscosity>(nm, d);
}

}  // namespace

Interaction::Interaction(const Numerics& numerics, double h, const terms::Constants& constants)
    : h_(h), support_(kernels::support_factor(numerics.kernel) * h), k_(constants) {
  description_ = "continuity (Monaghan 1992); momentum: symmetric pressure (Monaghan 1992)";
  const auto pick = [&](const Numerics& nm, std::string& d) {
    return kernels::with_kernel(nm.kernel, h, [&](auto kernel) {
      using Shape = typename decltype(kernel)::shape;
      d += std::string("; kernel ") + Shape::name + " (" + Shape::reference + ")";
      return pick_viscosity<Shape>(nm, d);
    });
  };
  if (numerics.shifting == ShiftingType::None) {
    fn_ = pick(numerics, description_);
  } else {
    // The same loop with and without the shifting sums: only a step's first evaluation needs them.
    shift_fn_ = pick(numerics, description_);
    Numerics plain = numerics;
    plain.shifting = ShiftingType::None;
    std::string same;
    fn_ = pick(plain, same);
  }
  if (numerics.viscosity == ViscosityType::LaminarSPS) {
    sps_fn_ = kernels::with_kernel(numerics.kernel, h, [](auto kernel) -> SpsFn {
      return &sps_pass<typename decltype(kernel)::shape>;
    });
  }
  pairs_ = NeighbourList::Pairs::WithFluid;
  if (shift_fn_ && numerics.boundary == BoundaryType::MonaghanKos)
    throw std::invalid_argument(
        "numerics.shifting needs walls of particles in the kernel sums (dbc or mdbc)");
}

void Interaction::build_list(const Particles& P, const CellList& cells) {
  const bool fresh = !(have_list_ && list_stamp_ == cells.stamp() && list_.size() == P.size());
  // The list reaches a little beyond the support, so that the float distance test of the pair
  // loop never meets a pair the list's double test left out.
  const double exact = support_ * (1.0 + 1e-5);
  if (fresh) {  // just binned: the skin is the room the cells leave beyond the support
    list_.build(cells, P.x, P.y, P.kind, exact + std::max(0.0, cells.cell_size() - exact), pairs_);
    list_stamp_ = cells.stamp();
    have_list_ = true;
    drift_ = 0.0;
    growth_previous_ = std::max(growth_previous_, growth_), growth_ = 0.0, moved_ = 0.0;
  } else {
    // Rebuilt from the same cells after a particle moved more than half the skin: as many
    // cells around as the displacement since the binning requires (exact, and rare).
    drift_ += moved_;
    const double skin = std::max(list_.radius() - exact, 4.0 * moved_);
    const int reach =
        static_cast<int>(std::ceil((exact + skin + 2.0 * drift_) / cells.cell_size()));
    list_.build(cells, P.x, P.y, P.kind, exact + skin, pairs_, std::max(1, reach));
    moved_ = 0.0;
  }
  ++lists_built_;
}

bool Interaction::wants_binning(const Particles& P, const CellList& cells) const {
  if (!have_list_ || list_stamp_ != cells.stamp() || list_.size() != P.size() || drift_ > 0.0)
    return true;
  // Keep the list for another step if, at the pace seen between evaluations, no particle will
  // have moved half the skin by the end of it (3 evaluations ahead: a margin; the pair loop
  // checks every evaluation anyway, and rebuilds exactly when one has).
  const double skin = list_.radius() - support_ * (1.0 + 1e-5);
  return 2.0 * (moved_ + 3.0 * std::max(growth_, growth_previous_)) > skin;
}

InteractionStats Interaction::compute(Particles& P, const CellList& cells, bool shift_sums) {
  if (!(have_list_ && list_stamp_ == cells.stamp() && list_.size() == P.size()))
    build_list(P, cells);
  const std::size_t n = P.size();
  prho2_.resize(n);
  // p / rho^2 per particle, so the pair loop does no division for the pressure term.
  float* pr = prho2_.data();
  const float* p = P.p.data();
  const float* rho = P.rho.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) pr[i] = p[i] / (rho[i] * rho[i]);
  // laminar+sps: the velocity-gradient pass first (its stresses feed the pair loop).
  const SpsWork sps_work{&list_, h_, k_, &sps_, &grad_sums_, &grad_scratch_};
  const bool with_shift = shift_sums && shift_fn_;
  auto evaluate = [&] {
    ++evaluations_;
    float nu_t = 0.0f;
    if (sps_fn_) nu_t = sps_fn_(P, sps_work);
    const Work work{&list_,
                    prho2_.data(),
                    sps_fn_ ? sps_.xx.data() : nullptr,
                    sps_fn_ ? sps_.xy.data() : nullptr,
                    sps_fn_ ? sps_.yy.data() : nullptr,
                    h_,
                    k_,
                    &sums_,
                    &scratch_,
                    with_shift ? &shift_ : nullptr};
    Result r = with_shift ? shift_fn_(P, work) : fn_(P, work);
    r.stats.max_nu_t = nu_t;
    return r;
  };
  Result r = evaluate();
  // Valid if no particle moved more than half the skin since the list was built: then every
  // pair now inside the support was inside support + skin. Otherwise rebuild and redo.
  const double moved = std::sqrt(r.moved2), skin = list_.radius() - support_ * (1.0 + 1e-5);
  if (2.0 * moved > skin) {
    moved_ = moved;
    build_list(P, cells);
    r = evaluate();
  } else {
    growth_ = std::max(growth_, moved - moved_);
    moved_ = moved;
  }
  return r.stats;
}

}  // namespace overtop
