// Solitary waves: surface, velocity and piston trajectory.
//
//   eta(x, t) = H sech^2[k (x - x0 - c t)],   c = sqrt(g (d + H)),
//   k = sqrt(3H / (4 d^3))        first-order Boussinesq (Goring 1978),
//   k = sqrt(3H / (4 d^2 (d+H)))  Rayleigh (1876) / Serre-Green-Naghdi,
//   depth-averaged velocity u = c eta / (d + eta) (mass conservation in the wave frame),
//   vertical velocity from continuity with depth-uniform u: w = -(z - z_bed) du/dx.
// Piston (Goring 1978): the paddle moves with the depth-averaged velocity at its own position,
//   X(t) = (H / (k d)) tanh[k (c t - X)],  stroke S = 2H/(kd) (= sqrt(16 H d / 3) for Boussinesq).
#pragma once

#include <memory>

#include "case/case.hpp"

namespace overtop::waves {

/// The fluid's motion under a solitary wave at one point.
struct Kinematics {
  double u = 0.0, w = 0.0;  // m/s
  /// The pressure beyond the hydrostatic rho g (d + eta - z) under the local surface, per unit
  /// density (m2/s2): zero in the long-wave shapes, which assume hydrostatic pressure.
  double p_excess = 0.0;
};

/// A solitary wave as the initial condition needs it; xi = x - x_crest (m), z above the bed (m).
class SolitaryProfile {
 public:
  virtual ~SolitaryProfile() = default;
  virtual double c() const = 0;       // m/s
  virtual double height() const = 0;  // m
  virtual double depth() const = 0;   // m
  /// Surface elevation above still water (m).
  virtual double eta(double xi) const = 0;
  virtual Kinematics kinematics(double xi, double z) const = 0;
  /// Distance from the crest where eta falls to `fraction` of H (m).
  virtual double half_length(double fraction) const = 0;
};

/// The wave of `theory`: the sech^2 shapes below, or the exact wave (waves/solitary_exact.hpp).
std::unique_ptr<SolitaryProfile> make_solitary(double height, double depth, double gravity,
                                               WaveSpec::Theory theory);

/// The sech^2 long-wave shapes (Boussinesq, Rayleigh) and Goring's piston trajectory.
class SolitaryWave final : public SolitaryProfile {
 public:
  /// theory: Rayleigh or Boussinesq.
  SolitaryWave(double height, double depth, double gravity, WaveSpec::Theory theory);
  double k() const { return k_; }                // 1/m
  double c() const override { return c_; }       // m/s
  double height() const override { return H_; }  // m
  double depth() const override { return d_; }   // m
  double eta(double xi) const override;
  /// u = c eta / (d + eta), w = -z du/dx, hydrostatic.
  Kinematics kinematics(double xi, double z) const override;
  /// Depth-averaged horizontal velocity (m/s) and its x-derivative (1/s) at xi.
  double u(double xi) const;
  double dudx(double xi) const;
  double half_length(double fraction) const override;

  /// Piston displacement from its rest position (m) and velocity (m/s) at time t (s) after the
  /// start; the motion runs from theta = -3.8 to +3.8 (eta = 0.2 % of H), duration() seconds.
  double piston_x(double t) const;
  double piston_u(double t) const;
  double stroke() const { return 2.0 * H_ / (k_ * d_); }  // m
  double duration() const;                                // s

 private:
  double mid_stroke_x(double tc) const;
  double H_, d_, g_, k_, c_;
};

}  // namespace overtop::waves
