#include "waves/solitary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "waves/solitary_exact.hpp"

namespace overtop::waves {

std::unique_ptr<SolitaryProfile> make_solitary(double height, double depth, double gravity,
                                               WaveSpec::Theory theory) {
  if (theory == WaveSpec::Theory::Exact)
    return std::make_unique<ExactSolitaryWave>(height, depth, gravity);
  return std::make_unique<SolitaryWave>(height, depth, gravity, theory);
}

SolitaryWave::SolitaryWave(double height, double depth, double gravity, WaveSpec::Theory theory)
    : H_(height), d_(depth), g_(gravity) {
  if (theory == WaveSpec::Theory::Exact)
    throw std::invalid_argument("SolitaryWave: the exact wave is ExactSolitaryWave");
  k_ = theory == WaveSpec::Theory::Boussinesq ? std::sqrt(3.0 * H_ / (4.0 * d_ * d_ * d_))
                                              : std::sqrt(3.0 * H_ / (4.0 * d_ * d_ * (d_ + H_)));
  c_ = std::sqrt(g_ * (d_ + H_));
}

double SolitaryWave::eta(double xi) const {
  const double s = 1.0 / std::cosh(k_ * xi);
  return H_ * s * s;
}

double SolitaryWave::u(double xi) const {
  const double e = eta(xi);
  return c_ * e / (d_ + e);
}

double SolitaryWave::dudx(double xi) const {
  const double e = eta(xi);
  const double deta = -2.0 * k_ * e * std::tanh(k_ * xi);
  return c_ * d_ * deta / ((d_ + e) * (d_ + e));
}

Kinematics SolitaryWave::kinematics(double xi, double z) const {
  return {u(xi), -z * dudx(xi), 0.0};
}

double SolitaryWave::half_length(double fraction) const {
  return std::acosh(1.0 / std::sqrt(fraction)) / k_;
}

double SolitaryWave::duration() const { return 2.0 / (k_ * c_) * (3.8 + H_ / d_); }

double SolitaryWave::mid_stroke_x(double tc) const {
  // Goring's implicit form X = (H/kd) tanh[k(c tc - X)], X from mid-stroke, tc from the crest
  // passing the paddle; Newton from the explicit first guess converges in a few iterations.
  const double a = H_ / (k_ * d_);
  double X = a * std::tanh(k_ * c_ * tc);
  for (int it = 0; it < 30; ++it) {
    const double th = std::tanh(k_ * (c_ * tc - X));
    const double dX = (X - a * th) / (1.0 + a * k_ * (1.0 - th * th));
    X -= dX;
    if (std::fabs(dX) < 1e-14 * (1.0 + std::fabs(X))) break;
  }
  return X;
}

double SolitaryWave::piston_x(double t) const {
  const double T = duration();
  const double tc = std::clamp(t, 0.0, T) - 0.5 * T;
  return mid_stroke_x(tc) - mid_stroke_x(-0.5 * T);
}

double SolitaryWave::piston_u(double t) const {
  const double T = duration();
  if (t <= 0.0 || t >= T) return 0.0;
  const double tc = t - 0.5 * T;
  const double ch = std::cosh(k_ * (c_ * tc - mid_stroke_x(tc)));
  return c_ * H_ / (d_ * ch * ch + H_);
}

}  // namespace overtop::waves
