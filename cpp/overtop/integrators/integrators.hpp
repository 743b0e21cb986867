// Time integration and time-step control.
#pragma once

#include <functional>
#include <memory>

#include "case/case.hpp"
#include "particles/particles.hpp"
#include "physics/interactions.hpp"

namespace overtop {

/// Recomputes the derivatives (P.ax, P.ay, P.drho) of the current state.
using Derivatives = std::function<InteractionStats()>;
/// Places prescribed-motion wall particles at time t (positions and velocities).
using WallMotion = std::function<void(Particles&, double)>;

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Advances the particles from t to t + dt. On entry P holds the derivatives of the state at t;
  /// on exit P.x0, P.y0 hold the positions at t (for crossing counts).
  virtual void advance(Particles& P, double t, double dt, const Derivatives& derivatives,
                       const WallMotion& walls) = 0;
  virtual const char* name() const = 0;
};

/// Symplectic position-Verlet (Leimkuhler, Reich & Skeel 1996), as in DualSPHysics:
/// half-step predictor with the derivatives at t, corrector with those at t + dt/2.
std::unique_ptr<Integrator> make_symplectic(double rho0);
/// Verlet (Verlet 1967) with an Euler step every `euler_every` steps to decouple the
/// leap-frog solutions (Monaghan 1989 practice, DualSPHysics' VerletSteps).
std::unique_ptr<Integrator> make_verlet(double rho0, int euler_every);
std::unique_ptr<Integrator> make_integrator(const Numerics& n, double rho0);

/// Variable time step (Monaghan & Kos 1999): dt = CFL min( sqrt(h / max|a|),
/// h / (c_max + h max|dv.dx|/(r^2+eta2)) ), and 0.125 h^2 / nu for laminar viscosity.
double time_step(const InteractionStats& s, double h, double c_max, double cfl, double nu);

}  // namespace overtop
