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

#include "case/case.hpp"

namespace overtop::waves {

class SolitaryWave {
 public:
  SolitaryWave(double height, double depth, double gravity, WaveSpec::Theory theory);
  double k() const { return k_; }       // 1/m
  double c() const { return c_; }       // m/s
  double height() const { return H_; }  // m
  double depth() const { return d_; }   // m
  /// Surface elevation above still water at distance xi = x - x_crest from the crest (m).
  double eta(double xi) const;
  /// Depth-averaged horizontal velocity (m/s) and its x-derivative (1/s) at xi.
  double u(double xi) const;
  double dudx(double xi) const;
  /// Distance from the crest where eta falls to `fraction` of H (m).
  double half_length(double fraction) const;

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
