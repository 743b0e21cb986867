#include "integrators/integrators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtop {

namespace {

constexpr std::int8_t kFluid = static_cast<std::int8_t>(Kind::Fluid);

/// rho = base + f * drho; dynamic wall particles never fall below rho0.
inline float new_density(float base, float f, float drho, bool fluid, float rho0) {
  const float r = base + f * drho;
  return fluid ? r : std::max(r, rho0);
}

// Each step is one pass over the particles per stage (saving the start, moving, updating the
// density together), so that the arrays are read once and the threads meet once per stage.

class Symplectic final : public Integrator {
 public:
  explicit Symplectic(double rho0) : rho0_(static_cast<float>(rho0)) {}
  const char* name() const override { return "symplectic (Leimkuhler et al. 1996)"; }
  void advance(Particles& P, double t, double dt, const Derivatives& derivatives,
               const WallMotion& walls) override {
    const std::size_t n = P.size();
    const float hdt = static_cast<float>(0.5 * dt), fdt = static_cast<float>(dt), r0 = rho0_;
    double *x = P.x.data(), *y = P.y.data(), *x0 = P.x0.data(), *y0 = P.y0.data();
    float *u = P.u.data(), *v = P.v.data(), *rho = P.rho.data();
    float *u0 = P.u0.data(), *v0 = P.v0.data(), *rho_0 = P.rho0.data();
    const float *ax = P.ax.data(), *ay = P.ay.data(), *drho = P.drho.data();
    const std::int8_t* kind = P.kind.data();
    // Save the start; predictor to t + dt/2.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      x0[i] = x[i], y0[i] = y[i], u0[i] = u[i], v0[i] = v[i], rho_0[i] = rho[i];
      const bool fluid = kind[i] == kFluid;
      if (fluid) {
        x[i] += hdt * u[i];
        y[i] += hdt * v[i];
        u[i] += hdt * ax[i];
        v[i] += hdt * ay[i];
      }
      rho[i] = new_density(rho_0[i], hdt, drho[i], fluid, r0);
    }
    walls(P, t + 0.5 * dt);
    derivatives();
    // Corrector to t + dt.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const bool fluid = kind[i] == kFluid;
      if (fluid) {
        u[i] = u0[i] + fdt * ax[i];
        v[i] = v0[i] + fdt * ay[i];
        x[i] = x0[i] + 0.5 * dt * (static_cast<double>(u0[i]) + u[i]);
        y[i] = y0[i] + 0.5 * dt * (static_cast<double>(v0[i]) + v[i]);
      }
      rho[i] = new_density(rho_0[i], fdt, drho[i], fluid, r0);
    }
    walls(P, t + dt);
  }

 private:
  float rho0_;
};

class Verlet final : public Integrator {
 public:
  Verlet(double rho0, int euler_every) : rho0_(static_cast<float>(rho0)), every_(euler_every) {}
  const char* name() const override { return "verlet (Verlet 1967)"; }
  void advance(Particles& P, double t, double dt, const Derivatives&,
               const WallMotion& walls) override {
    // P.u0, P.v0, P.rho0 hold the state at t - dt (the leap-frog partner).
    const bool euler = (step_++ % every_) == 0;
    const std::size_t n = P.size();
    const float fdt = static_cast<float>(dt), f = euler ? fdt : 2.0f * fdt, r0 = rho0_;
    double *x = P.x.data(), *y = P.y.data(), *x0 = P.x0.data(), *y0 = P.y0.data();
    float *u = P.u.data(), *v = P.v.data(), *rho = P.rho.data();
    float *u0 = P.u0.data(), *v0 = P.v0.data(), *rho_0 = P.rho0.data();
    const float *ax = P.ax.data(), *ay = P.ay.data(), *drho = P.drho.data();
    const std::int8_t* kind = P.kind.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      x0[i] = x[i], y0[i] = y[i];
      const bool fluid = kind[i] == kFluid;
      if (fluid) {
        const float ui = u[i], vi = v[i];
        x[i] += dt * ui + 0.5 * dt * dt * ax[i];
        y[i] += dt * vi + 0.5 * dt * dt * ay[i];
        u[i] = (euler ? ui : u0[i]) + f * ax[i];
        v[i] = (euler ? vi : v0[i]) + f * ay[i];
        u0[i] = ui, v0[i] = vi;
      }
      const float base = euler ? rho[i] : rho_0[i];
      rho_0[i] = rho[i];
      rho[i] = new_density(base, f, drho[i], fluid, r0);
    }
    walls(P, t + dt);
  }

 private:
  float rho0_;
  int every_;
  long long step_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_symplectic(double rho0) {
  return std::make_unique<Symplectic>(rho0);
}

std::unique_ptr<Integrator> make_verlet(double rho0, int euler_every) {
  return std::make_unique<Verlet>(rho0, euler_every);
}

std::unique_ptr<Integrator> make_integrator(const Numerics& n, double rho0) {
  if (n.integrator == IntegratorType::Verlet) return make_verlet(rho0, n.verlet_steps);
  return make_symplectic(rho0);
}

double time_step(const InteractionStats& s, double h, double c_max, double cfl, double nu) {
  const double inf = std::numeric_limits<double>::infinity();
  const double dt_force = s.max_accel > 0.0f ? std::sqrt(h / s.max_accel) : inf;
  const double dt_cv = h / (c_max + h * s.max_visc);
  const double dt_visc = nu > 0.0 ? 0.125 * h * h / nu : inf;
  return cfl * std::min({dt_force, dt_cv, dt_visc});
}

}  // namespace overtop
