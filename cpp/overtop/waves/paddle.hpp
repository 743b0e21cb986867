// The piston wavemaker: a wall moved rigidly along x by a prescribed signal X(t), U = dX/dt.
//
//   solitary:  Goring (1978), waves/solitary.hpp;
//   regular:   X = r(t) [(S/2) sin(omega t) + X2 sin(2 omega t)], S = H / (H/S)(kh) (Biesel 1951,
//              waves/linear.hpp), X2 Madsen's (1971) second-order term when order = 2;
//   irregular: X = r(t) sum_i (a_i / (H/S)(k_i h)) sin(omega_i t + phase_i), the components of
//              waves/irregular.hpp, each through the Biesel transfer function;
//   r(t): a half-cosine ramp up over ramp_time, and down over the last ramp_time of `duration`,
//         r = (1 - cos(pi t / T_ramp)) / 2; U = r X' + r' X, so the paddle starts and stops at
//         rest.
// The signal is chosen once per run (make_paddle); the driver's move_walls only evaluates it.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "case/case.hpp"

namespace overtop::waves {

class Paddle {
 public:
  virtual ~Paddle() = default;
  virtual double x(double t) const = 0;  // displacement from rest, m
  virtual double u(double t) const = 0;  // velocity, m/s
  /// The signal and its sources, one line (for the physics description of a run).
  virtual std::string description() const = 0;
  /// Smallest and largest displacement over [0, t_end] (m).
  virtual std::pair<double, double> excursion(double t_end) const = 0;
};

/// X(t) = r(t) sum_i X_i sin(omega_i t + phase_i), ramped (see above).
class HarmonicPaddle final : public Paddle {
 public:
  struct Harmonic {
    double amplitude;  // X_i, m
    double omega;      // rad/s
    double phase;      // rad
  };
  /// `duration` 0: the paddle never stops.
  HarmonicPaddle(std::vector<Harmonic> harmonics, double ramp_time, double duration,
                 std::string description);
  double x(double t) const override;
  double u(double t) const override;
  std::string description() const override { return description_; }
  std::pair<double, double> excursion(double t_end) const override;
  const std::vector<Harmonic>& harmonics() const { return harmonics_; }

 private:
  double ramp(double t) const;   // r(t)
  double dramp(double t) const;  // r'(t), 1/s
  std::vector<Harmonic> harmonics_;
  double ramp_time_, stop_;
  std::string description_;
};

/// Regular waves of height H and period T in depth d (Biesel, and Madsen when order = 2).
std::unique_ptr<HarmonicPaddle> regular_paddle(const WaveSpec& w, double depth, double gravity);
/// Irregular waves from the spectrum of `w`, each component through the Biesel transfer.
std::unique_ptr<HarmonicPaddle> irregular_paddle(const WaveSpec& w, double depth, double gravity);
/// The paddle of `w` (solitary, regular or irregular), with the ramp resolved.
std::unique_ptr<Paddle> make_paddle(const WaveSpec& w, double depth, double gravity);

/// The ramp time a case asks for: wave.ramp_time, or 2 periods when it is 0 (s).
double resolved_ramp_time(const WaveSpec& w);

}  // namespace overtop::waves
