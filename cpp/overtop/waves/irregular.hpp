// Irregular waves: a variance spectrum cut into equal frequency bins, one linear component per
// bin with a random phase.
//
//   JONSWAP (Hasselmann et al. 1973), with x = f / fp:
//     S(f) = (Hm0^2 / 16) / (fp A(gamma)) x^-5 exp(-5/4 x^-4) gamma^exp(-(x - 1)^2 / (2 sigma^2)),
//     sigma = 0.07 for x <= 1, 0.09 above; A(gamma) = integral of the shape over x, so that
//     m0 = integral of S df = Hm0^2 / 16 exactly; A(1) = 1/5 (Pierson & Moskowitz 1964).
//   Components (random-phase method): f_i = f_lo + (i + 1/2) df over [f_lo, f_hi] = fp [band_min,
//     band_max], a_i = sqrt(2 S(f_i) df), phase_i = 2 pi u_i with u_i uniform in [0, 1) from
//     SplitMix64 (Steele, Lea & Flood 2014) seeded with `seed`: the same seed gives the same
//     wave train on every platform (python/overtop/waves/irregular.py draws the same numbers).
#pragma once

#include <cstdint>
#include <vector>

namespace overtop::waves {

class JonswapSpectrum {
 public:
  /// hm0 (m), tp (s), gamma >= 1 (1 = Pierson-Moskowitz).
  JonswapSpectrum(double hm0, double tp, double gamma);
  /// One-sided variance density S(f) (m^2/Hz) at f (Hz).
  double density(double f) const;
  /// A(gamma): the integral of the unscaled shape over x = f / fp.
  double shape_area() const { return area_; }
  double peak_frequency() const { return fp_; }  // Hz

 private:
  double hm0_, fp_, gamma_, area_;
};

/// The unscaled JONSWAP shape x^-5 exp(-5/4 x^-4) gamma^exp(-(x - 1)^2 / (2 sigma^2)).
double jonswap_shape(double x, double gamma);

/// SplitMix64: a tiny generator whose output is fixed by its definition.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)

 private:
  std::uint64_t state_;
};

/// One linear component of the sea surface: eta_i = a cos(omega t + phase) at the paddle
/// (extrapolated from the far field, where eta_i = a cos(omega t + phase - k x)).
struct WaveComponent {
  double amplitude;  // a, m
  double omega;      // rad/s
  double phase;      // rad
};

/// The components of an irregular sea: `count` bins over fp [band_min, band_max].
std::vector<WaveComponent> irregular_components(const JonswapSpectrum& spectrum, int count,
                                                double band_min, double band_max,
                                                std::uint64_t seed);

}  // namespace overtop::waves
