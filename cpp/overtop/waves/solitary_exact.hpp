// The exact solitary wave of the Euler equations (irrotational, inviscid, flat bed), computed as
// Clamond & Dutykh (2013, Computers & Fluids 84, 35-38) do: the fluid is mapped conformally onto
// a strip, where the surface elevation eta(xi) obeys Babenko's equation
//   F^2 C(eta) - eta = C(eta^2) / 2 + eta C(eta),   C = k coth(k) in Fourier space (d = 1),
// solved by Petviashvili's iteration on a periodic grid long enough for the wave's tails to vanish.
// The map z(zeta) = x + i y of zeta = xi + i beta (-1 <= beta <= 0) and its derivative follow from
// eta's Fourier coefficients; in the frame where the water at rest is still, the complex velocity
// is u - i w = c (1 - 1/z'(zeta)) and Bernoulli's law gives the pressure,
//   p / rho = c u - (u^2 + w^2) / 2 - g y    (y above still water).
// Accurate to about 1e-12 of d for H/d up to 0.78.
#pragma once

#include <complex>
#include <vector>

#include "waves/solitary.hpp"

namespace overtop::waves {

class ExactSolitaryWave final : public SolitaryProfile {
 public:
  /// Throws std::invalid_argument for H/d outside (0, 0.78).
  ExactSolitaryWave(double height, double depth, double gravity);
  double c() const override { return froude_ * std::sqrt(g_ * d_); }
  double height() const override { return H_; }
  double depth() const override { return d_; }
  double eta(double xi) const override;
  Kinematics kinematics(double xi, double z) const override;
  double half_length(double fraction) const override;
  /// Volume above still water per unit width (m3/m).
  double volume() const { return mass_ * d_ * d_; }
  /// c / sqrt(g d).
  double froude() const { return froude_; }

 private:
  using Complex = std::complex<double>;
  /// z(zeta) and z'(zeta) in units of d (zeta in units of d too).
  void map(Complex zeta, Complex& z, Complex& dz) const;
  /// The surface point over X (units of d): xi on the real line with Re z(xi) = X.
  double surface_xi(double X) const;

  double H_, d_, g_;
  double froude_ = 1.0, mass_ = 0.0;
  double half_period_ = 0.0;               // L, the grid's half-length (units of d)
  double dk_ = 0.0;                        // pi / L
  double mean_ = 0.0;                      // mean of eta over the grid (units of d)
  std::vector<Complex> b_plus_, b_minus_;  // coefficients of e^{+i m dk zeta}, e^{-i m dk zeta}
};

}  // namespace overtop::waves
