#include "physics/interactions.hpp"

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

constexpr double kMinSkin = 0.005;  // smallest neighbour-list skin, fraction of the support

/// The pair loop, instantiated once per combination of terms.
///
/// The inner loops over a particle's neighbour list are written to vectorise (omp simd): no
/// branches (a pair beyond the support, in the list's skin, gets F = 0, so every term it feeds
/// adds an exact zero; a term that applies to some pairs only is selected, not branched to), the
/// wall flag comes with the index, and the constants are private copies. Each particle's sums
/// are its own (a gather), so the result does not depend on the number of threads.
template <class Shape, class Viscosity, class Diffusion, class Wall>
InteractionStats pair_loop(Particles& P, const Interaction::Work& w) {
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
  float* out_ax = P.ax.data();
  float* out_ay = P.ay.data();
  float* out_dr = P.drho.data();
  constexpr std::int8_t kFluid = static_cast<std::int8_t>(Kind::Fluid);
  constexpr std::uint32_t kIndex = NeighbourList::kIndex, kNotFluid = NeighbourList::kNotFluid;
  const auto& segments = w.list->segments();
  const std::size_t nseg = segments.size();

  float max_accel2 = 0.0f, max_visc = 0.0f;
#pragma omp parallel for schedule(dynamic, 1) firstprivate(kernel, k) \
    reduction(max                                                     \
              : max_accel2, max_visc)
  for (std::size_t s = 0; s < nseg; ++s) {
    const NeighbourList::Segment& g = segments[s];
    const float support2 = kernel.support2;
    for (std::size_t i = g.first; i < g.last; ++i) {
      const std::uint32_t* nb = g.index.data() + g.start[i - g.first];
      const std::size_t count = g.start[i - g.first + 1] - g.start[i - g.first];
      const double xi = x[i], yi = y[i];
      const float ui = u[i], vi = v[i];
      float ax = 0.0f, ay = 0.0f, dr = 0.0f;
      if (kind[i] == kFluid) {
        const float rhoi = rho[i], pri = pr[i];
        float vmax = 0.0f;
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
          const float vr = q.dvx * q.dx + q.dvy * q.dy;
          dr += k.m * vr * q.F;
          const float fp = -k.m * (pri + pr[j]) * q.F;
          ax += fp * q.dx;
          ay += fp * q.dy;
          // Viscosity, fluid-fluid or (a term's apply_wall, where it has one) fluid-wall.
          float vfx = 0.0f, vfy = 0.0f, vwx = 0.0f, vwy = 0.0f;
          Viscosity::apply(q, k, vfx, vfy);
          if constexpr (has_apply_wall<Viscosity>::value) {
            Viscosity::apply_wall(q, k, vwx, vwy);
          } else {
            vwx = vfx, vwy = vfy;
          }
          ax += fluid_j ? vfx : vwx;
          ay += fluid_j ? vfy : vwy;
          const float diffusion = Diffusion::apply(q, k);
          dr += fluid_j ? diffusion : 0.0f;
          const float visc = std::fabs(vr) / (q.r2 + k.eta2);
          vmax = std::max(vmax, sph ? visc : 0.0f);
        }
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
        ay -= k.gravity;
        const float a2 = ax * ax + ay * ay;
        max_accel2 = a2 > max_accel2 ? a2 : max_accel2;
        max_visc = vmax > max_visc ? vmax : max_visc;
      } else if constexpr (Wall::wall_as_fluid) {
        // A dynamic wall particle: continuity from the fluid only (its list holds only fluid).
#pragma omp simd reduction(+ : dr)
        for (std::size_t t = 0; t < count; ++t) {
          const std::uint32_t j = nb[t] & kIndex;
          const float dx = static_cast<float>(xi - x[j]);
          const float dy = static_cast<float>(yi - y[j]);
          const float r2 = dx * dx + dy * dy;
          const float Fk = kernel.F(std::sqrt(r2));
          const float F = r2 < support2 ? Fk : 0.0f;
          dr += k.m * ((ui - u[j]) * dx + (vi - v[j]) * dy) * F;
        }
      }
      out_ax[i] = ax;
      out_ay[i] = ay;
      out_dr[i] = dr;
    }
  }
  return {std::sqrt(max_accel2), max_visc};
}

template <class Shape, class Viscosity, class Diffusion>
Interaction::Fn pick_wall(BoundaryType b, std::string& d) {
  if (b == BoundaryType::MonaghanKos) {
    d += std::string("; walls ") + boundaries::MonaghanKos::name;
    return &pair_loop<Shape, Viscosity, Diffusion, boundaries::MonaghanKos>;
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
  pairs_ = numerics.boundary == BoundaryType::MonaghanKos ? NeighbourList::Pairs::FluidRows
                                                          : NeighbourList::Pairs::WithFluid;
}

void Interaction::update_list(const Particles& P, const CellList& cells) {
  // The list reaches a little beyond the support, so that the float distance test of the pair
  // loop never meets a pair the list's double test left out.
  const double exact = support_ * (1.0 + 1e-5);
  if (have_list_ && list_stamp_ == cells.stamp() && list_.size() == P.size()) {
    ++evaluations_since_bin_;
    // Same binning: still valid if no particle moved more than half the skin since the build
    // (then every pair now inside the support was inside support + skin).
    const double moved = std::sqrt(list_.max_displacement2(P.x, P.y));
    max_moved_ = std::max(max_moved_, moved);
    if (2.0 * moved <= list_.radius() - exact) return;
    // Moved too far: rebuild from the same cells, searching as many cells around as the
    // displacement since the binning requires (exact, and rare).
    drift_ += moved;
    const double skin = std::max(list_.radius() - exact, 4.0 * moved);
    const int reach = static_cast<int>(std::ceil((exact + skin + drift_) / cells.cell_size()));
    list_.build(cells, P.x, P.y, P.kind, exact + skin, pairs_, std::max(1, reach));
    ++lists_built_;
    return;
  }
  // Freshly binned. A skin is worth its extra pairs only if the list serves more than one
  // evaluation (the symplectic corrector); it is sized from the largest displacement seen at a
  // reuse (x 4: two particles approaching each other, and a margin of 2), within the room the
  // cells leave beyond the support.
  const bool reused = !have_list_ || evaluations_since_bin_ > 1;
  const double room = std::max(0.0, cells.cell_size() - exact);
  const double wanted = have_list_ ? std::max(4.0 * max_moved_, kMinSkin * support_) : room;
  const double skin = reused ? std::min(room, wanted) : 0.0;
  list_.build(cells, P.x, P.y, P.kind, exact + skin, pairs_);
  list_stamp_ = cells.stamp();
  have_list_ = true;
  ++lists_built_;
  evaluations_since_bin_ = 1;
  drift_ = 0.0;
  max_moved_ = 0.0;
}

InteractionStats Interaction::compute(Particles& P, const CellList& cells) {
  update_list(P, cells);
  const std::size_t n = P.size();
  prho2_.resize(n);
  // p / rho^2 per particle, so the pair loop does no division for the pressure term.
  for (std::size_t i = 0; i < n; ++i) prho2_[i] = P.p[i] / (P.rho[i] * P.rho[i]);
  ++evaluations_;
  return fn_(P, Work{&list_, prho2_.data(), h_, k_});
}

}  // namespace overtop
