#include "integrators/integrators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtop {

namespace {

constexpr std::int8_t kFluid = static_cast<std::int8_t>(Kind::Fluid);

/// rho = base + f * drho for every particle; dynamic wall particles never fall below rho0.
void update_density(Particles& P, const std::vector<float>& base, float f, float rho0) {
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const float r = base[i] + f * P.drho[i];
    P.rho[i] = (P.kind[i] == kFluid) ? r : std::max(r, rho0);
  }
}

class Symplectic final : public Integrator {
 public:
  explicit Symplectic(double rho0) : rho0_(static_cast<float>(rho0)) {}
  const char* name() const override { return "symplectic (Leimkuhler et al. 1996)"; }
  void advance(Particles& P, double t, double dt, const Derivatives& derivatives,
               const WallMotion& walls) override {
    P.save_start();
    const std::size_t n = P.size();
    const float hdt = static_cast<float>(0.5 * dt);
    // Predictor to t + dt/2.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (P.kind[i] != kFluid) continue;
      P.x[i] += hdt * P.u[i];
      P.y[i] += hdt * P.v[i];
      P.u[i] += hdt * P.ax[i];
      P.v[i] += hdt * P.ay[i];
    }
    update_density(P, P.rho0, hdt, rho0_);
    walls(P, t + 0.5 * dt);
    derivatives();
    // Corrector to t + dt.
    const float fdt = static_cast<float>(dt);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (P.kind[i] != kFluid) continue;
      P.u[i] = P.u0[i] + fdt * P.ax[i];
      P.v[i] = P.v0[i] + fdt * P.ay[i];
      P.x[i] = P.x0[i] + 0.5 * dt * (static_cast<double>(P.u0[i]) + P.u[i]);
      P.y[i] = P.y0[i] + 0.5 * dt * (static_cast<double>(P.v0[i]) + P.v[i]);
    }
    update_density(P, P.rho0, fdt, rho0_);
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
    const float fdt = static_cast<float>(dt), f = euler ? fdt : 2.0f * fdt;
    std::vector<float> rho_prev = euler ? P.rho : P.rho0;
    P.x0 = P.x, P.y0 = P.y;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (P.kind[i] != kFluid) continue;
      const float u = P.u[i], v = P.v[i];
      P.x[i] += dt * u + 0.5 * dt * dt * P.ax[i];
      P.y[i] += dt * v + 0.5 * dt * dt * P.ay[i];
      P.u[i] = (euler ? u : P.u0[i]) + f * P.ax[i];
      P.v[i] = (euler ? v : P.v0[i]) + f * P.ay[i];
      P.u0[i] = u, P.v0[i] = v;
    }
    P.rho0 = P.rho;
    update_density(P, rho_prev, f, rho0_);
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
