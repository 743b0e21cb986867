#include "physics/interactions.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

#include "boundaries/wall_models.hpp"
#include "kernels/kernels.hpp"
#include "neighbours/neighbour_list.hpp"

namespace overtop {

namespace {

/// Whether a viscosity term has its own form for fluid-wall pairs (apply_wall).
template <class V, class = void>
struct has_apply_wall : std::false_type {};
template <class V>
struct has_apply_wall<V, std::void_t<decltype(&V::apply_wall)>> : std::true_type {};

/// The pair seen from j: separation and velocity difference reversed, densities swapped.
/// (Field by field: a copy of the whole struct would keep the loops from vectorising.)
inline terms::Pair reversed(const terms::Pair& q) {
  terms::Pair r;
  r.dx = -q.dx, r.dy = -q.dy, r.r2 = q.r2, r.F = q.F, r.dvx = -q.dvx, r.dvy = -q.dvy;
  r.rho_i = q.rho_j, r.rho_j = q.rho_i, r.y_diff = -q.y_diff;
  return r;
}

/// Adds the j-side terms of one particle's pairs (computed by a vectorised loop into jx, jy, jd)
/// to the segment's sums, indexed by particle (the j of a list are distinct).
inline void scatter(const std::uint32_t* nb, std::size_t count, const float* jx, const float* jy,
                    const float* jd, float* bx, float* by, float* bd) {
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t j = nb[t] & NeighbourList::kIndex;
    bx[j] += jx[t];
    by[j] += jy[t];
    bd[j] += jd[t];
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
template <class Shape, class Viscosity, class Diffusion, class Wall>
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
  const double* x_ref = w.list->x_ref();
  const double* y_ref = w.list->y_ref();
  constexpr std::int8_t kFluid = static_cast<std::int8_t>(Kind::Fluid);
  constexpr std::uint32_t kIndex = NeighbourList::kIndex, kNotFluid = NeighbourList::kNotFluid;
  const auto& segments = w.list->segments();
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
    for (std::size_t s = 0; s < nseg; ++s) {
      const NeighbourList::Segment& g = segments[s];
      const float support2 = kernel.support2;
      Interaction::Sums& S = sums[s];
      std::size_t longest = 0;
      for (std::size_t i = g.first; i < g.last; ++i)
        longest = std::max<std::size_t>(longest, g.start[i - g.first + 1] - g.start[i - g.first]);
      if (J.ax.size() < longest) J.ax.resize(longest), J.ay.resize(longest), J.dr.resize(longest);
      float* const jx = J.ax.data();
      float* const jy = J.ay.data();
      float* const jd = J.dr.data();
      const std::size_t span = g.span_end - g.first;
      S.ax.assign(span, 0.0f), S.ay.assign(span, 0.0f), S.dr.assign(span, 0.0f);
      // Indexed by particle: b*[j] for j in [g.first, g.span_end).
      float* const bx = S.ax.data();
      float* const by = S.ay.data();
      float* const bd = S.dr.data();
      const std::size_t o = g.first;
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
        if (kind[i] == kFluid) {
#pragma omp simd reduction(+ : ax, ay, dr) reduction(max : vmax)
          for (std::size_t t = 0; t < count; ++t) {
            const std::uint32_t entry = nb[t];
            const std::uint32_t j = entry & kIndex;
            const bool fluid_j = (entry & kNotFluid) == 0;
            terms::Pair q;
            q.dx = static_cast<float>(xi - x[j]);
            q.dy = static_cast<float>(yi - y[j]);
            q.r2 = q.dx * q.dx + q.dy * q.dy;
            // In the sums: inside the support, and not a wall that acts by its own force below.
            const bool sph = (q.r2 < support2) & (fluid_j | Wall::wall_as_fluid);
            const float Fk = kernel.F(std::sqrt(q.r2));
            q.F = sph ? Fk : 0.0f;
            q.dvx = ui - u[j];
            q.dvy = vi - v[j];
            q.rho_i = rhoi;
            q.rho_j = rho[j];
            q.y_diff = q.dy;
            const terms::Pair qj = reversed(q);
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
          }
          scatter(nb, count, jx, jy, jd, bx - o, by - o, bd - o);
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
#pragma omp simd reduction(+ : dr) reduction(max : vmax)
          for (std::size_t t = 0; t < count; ++t) {
            const std::uint32_t j = nb[t] & kIndex;
            terms::Pair q;
            q.dx = static_cast<float>(xi - x[j]);
            q.dy = static_cast<float>(yi - y[j]);
            q.r2 = q.dx * q.dx + q.dy * q.dy;
            const bool sph = q.r2 < support2;
            const float Fk = kernel.F(std::sqrt(q.r2));
            q.F = sph ? Fk : 0.0f;
            q.dvx = ui - u[j];
            q.dvy = vi - v[j];
            q.rho_i = rhoi;
            q.rho_j = rho[j];
            q.y_diff = q.dy;
            const terms::Pair qj = reversed(q);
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
          }
          scatter(nb, count, jx, jy, jd, bx - o, by - o, bd - o);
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
  std::size_t ahead = 0;  // the furthest a segment looks past its end
  for (const auto& g : segments) ahead = std::max(ahead, g.span_end - g.last);
  float max_accel2 = 0.0f;
#pragma omp parallel for schedule(dynamic, 1) reduction(max : max_accel2)
  for (std::size_t s = 0; s < nseg; ++s) {
    const NeighbourList::Segment& g = segments[s];
    std::size_t s0 = s;  // the first segment whose buffer reaches into this one
    while (s0 > 0 && segments[s0 - 1].last + ahead > g.first) --s0;
    for (std::size_t i = g.first; i < g.last; ++i) {
      float ax = 0.0f, ay = 0.0f, dr = 0.0f;
      for (std::size_t r = s0; r <= s; ++r) {
        const NeighbourList::Segment& h = segments[r];
        if (i >= h.span_end) continue;
        ax += sums[r].ax[i - h.first];
        ay += sums[r].ay[i - h.first];
        dr += sums[r].dr[i - h.first];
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

template <class Shape, class Viscosity, class Diffusion>
Interaction::Fn pick_wall(BoundaryType b, std::string& d) {
  if (b == BoundaryType::MonaghanKos) {
    d += std::string("; walls ") + boundaries::MonaghanKos::name;
    return &pair_loop<Shape, Viscosity, Diffusion, boundaries::MonaghanKos>;
  }
  if (b == BoundaryType::MDBC) {
    d += std::string("; walls ") + boundaries::ModifiedDynamicBoundary::name;
    return &pair_loop<Shape, Viscosity, Diffusion, boundaries::ModifiedDynamicBoundary>;
  }
  d += std::string("; walls ") + boundaries::DynamicBoundary::name;
  return &pair_loop<Shape, Viscosity, Diffusion, boundaries::DynamicBoundary>;
}

template <class Shape, class Viscosity>
Interaction::Fn pick_diffusion(const Numerics& nm, std::string& d) {
  switch (nm.density_diffusion) {
    case DensityDiffusionType::None:
      d += std::string("; density diffusion ") + terms::NoDiffusion::name;
      return pick_wall<Shape, Viscosity, terms::NoDiffusion>(nm.boundary, d);
    case DensityDiffusionType::MolteniColagrossi:
      d += std::string("; density diffusion ") + terms::MolteniColagrossi::name;
      return pick_wall<Shape, Viscosity, terms::MolteniColagrossi>(nm.boundary, d);
    case DensityDiffusionType::Fourtakas:
      break;
  }
  d += std::string("; density diffusion ") + terms::Fourtakas::name;
  return pick_wall<Shape, Viscosity, terms::Fourtakas>(nm.boundary, d);
}

template <class Shape>
Interaction::Fn pick_viscosity(const Numerics& nm, std::string& d) {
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
  fn_ = kernels::with_kernel(numerics.kernel, h, [&](auto kernel) {
    using Shape = typename decltype(kernel)::shape;
    description_ += std::string("; kernel ") + Shape::name + " (" + Shape::reference + ")";
    return pick_viscosity<Shape>(numerics, description_);
  });
  pairs_ = NeighbourList::Pairs::WithFluid;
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

InteractionStats Interaction::compute(Particles& P, const CellList& cells) {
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
  ++evaluations_;
  const Work work{&list_, prho2_.data(), h_, k_, &sums_, &scratch_};
  Result r = fn_(P, work);
  // Valid if no particle moved more than half the skin since the list was built: then every
  // pair now inside the support was inside support + skin. Otherwise rebuild and redo.
  const double moved = std::sqrt(r.moved2), skin = list_.radius() - support_ * (1.0 + 1e-5);
  if (2.0 * moved > skin) {
    moved_ = moved;
    build_list(P, cells);
    ++evaluations_;
    r = fn_(P, work);
  } else {
    growth_ = std::max(growth_, moved - moved_);
    moved_ = moved;
  }
  return r.stats;
}

}  // namespace overtop
