#include "physics/interactions.hpp"

#include <cmath>
#include <string>

#include "boundaries/wall_models.hpp"
#include "kernels/kernels.hpp"

namespace overtop {

namespace {

/// The pair loop, instantiated once per combination of terms.
template <class Shape, class Viscosity, class Diffusion, class Wall>
InteractionStats pair_loop(Particles& P, const CellList& cells, double h,
                           const terms::Constants& k) {
  const kernels::Kernel<Shape> kernel(h);
  const std::size_t n = P.size();
  const double* x = P.x.data();
  const double* y = P.y.data();
  const float* u = P.u.data();
  const float* v = P.v.data();
  const float* rho = P.rho.data();
  const std::int8_t* kind = P.kind.data();
  const float* wnx = P.nx.data();
  const float* wny = P.ny.data();
  // p / rho^2 per particle, so the pair loop does no division for the pressure term.
  std::vector<float> prho2(n);
  for (std::size_t i = 0; i < n; ++i) prho2[i] = P.p[i] / (rho[i] * rho[i]);
  const float* pr = prho2.data();
  constexpr std::int8_t kFluid = static_cast<std::int8_t>(Kind::Fluid);

  float max_accel2 = 0.0f, max_visc = 0.0f;
#pragma omp parallel for schedule(static) reduction(max : max_accel2, max_visc)
  for (std::size_t i = 0; i < n; ++i) {
    const bool fluid_i = kind[i] == kFluid;
    float ax = 0.0f, ay = 0.0f, dr = 0.0f;
    if (fluid_i || Wall::wall_as_fluid) {
      const double xi = x[i], yi = y[i];
      const float ui = u[i], vi = v[i], rhoi = rho[i], pri = pr[i];
      cells.for_each_range(xi, yi, [&](std::size_t b, std::size_t e) {
        for (std::size_t j = b; j < e; ++j) {
          terms::Pair q;
          q.dx = static_cast<float>(xi - x[j]);
          q.dy = static_cast<float>(yi - y[j]);
          q.r2 = q.dx * q.dx + q.dy * q.dy;
          if (q.r2 >= kernel.support2 || j == i) continue;
          const bool fluid_j = kind[j] == kFluid;
          if (!fluid_i && !fluid_j) continue;  // wall-wall pairs do nothing
          q.F = kernel.F(std::sqrt(q.r2));
          q.dvx = ui - u[j];
          q.dvy = vi - v[j];
          if (!fluid_i) {  // a dynamic wall particle: continuity from the fluid only
            dr += k.m * (q.dvx * q.dx + q.dvy * q.dy) * q.F;
            continue;
          }
          if (!fluid_j && !Wall::wall_as_fluid) {
            Wall::wall_force(q, wnx[j], wny[j], k, ax, ay);
            continue;
          }
          q.rho_i = rhoi;
          q.rho_j = rho[j];
          q.y_diff = q.dy;
          dr += k.m * (q.dvx * q.dx + q.dvy * q.dy) * q.F;
          const float fp = -k.m * (pri + pr[j]) * q.F;
          ax += fp * q.dx;
          ay += fp * q.dy;
          Viscosity::apply(q, k, ax, ay);
          if (fluid_j) dr += Diffusion::apply(q, k);
          const float vr = std::fabs(q.dvx * q.dx + q.dvy * q.dy) / (q.r2 + k.eta2);
          max_visc = vr > max_visc ? vr : max_visc;
        }
      });
    }
    if (fluid_i) {
      ay -= k.gravity;
      const float a2 = ax * ax + ay * ay;
      max_accel2 = a2 > max_accel2 ? a2 : max_accel2;
    }
    P.ax[i] = ax;
    P.ay[i] = ay;
    P.drho[i] = dr;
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
    : h_(h), k_(constants) {
  description_ = "continuity (Monaghan 1992); momentum: symmetric pressure (Monaghan 1992)";
  fn_ = kernels::with_kernel(numerics.kernel, h, [&](auto kernel) {
    using Shape = typename decltype(kernel)::shape;
    description_ += std::string("; kernel ") + Shape::name + " (" + Shape::reference + ")";
    return pick_viscosity<Shape>(numerics, description_);
  });
}

InteractionStats Interaction::compute(Particles& P, const CellList& cells) const {
  return fn_(P, cells, h_, k_);
}

}  // namespace overtop
