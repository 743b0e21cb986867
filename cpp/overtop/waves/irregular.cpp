#include "waves/irregular.hpp"

#include <cmath>

#include "common/numbers.hpp"

namespace overtop::waves {

namespace {

constexpr double kB = 1.25;  // the 5/4 of exp(-5/4 x^-4)

/// Integral of the x^-5 exp(-b x^-4) tail from a to infinity: (1 - exp(-b a^-4)) / (4 b).
double pm_tail(double a) { return -std::expm1(-kB / (a * a * a * a)) / (4.0 * kB); }

/// A(gamma): Simpson over x in [0.3, 6] where the peak factor lives (below 0.3 the shape is
/// below e^-150), the exact Pierson-Moskowitz tail beyond 6 (the peak factor is 1 there).
double jonswap_area(double gamma) {
  if (gamma == 1.0) return 0.2;
  constexpr double a = 0.3, b = 6.0;
  constexpr int n = 8000;
  const double h = (b - a) / n;
  double s = jonswap_shape(a, gamma) + jonswap_shape(b, gamma);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * jonswap_shape(a + i * h, gamma);
  return s * h / 3.0 + pm_tail(b);
}

}  // namespace

double jonswap_shape(double x, double gamma) {
  if (!(x > 0.0)) return 0.0;
  const double sigma = x <= 1.0 ? 0.07 : 0.09;
  const double x4 = x * x * x * x;
  const double peak = std::pow(gamma, std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma)));
  return std::exp(-kB / x4) / (x4 * x) * peak;
}

JonswapSpectrum::JonswapSpectrum(double hm0, double tp, double gamma)
    : hm0_(hm0), fp_(1.0 / tp), gamma_(gamma), area_(jonswap_area(gamma)) {}

double JonswapSpectrum::density(double f) const {
  return hm0_ * hm0_ / 16.0 / (fp_ * area_) * jonswap_shape(f / fp_, gamma_);
}

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::vector<WaveComponent> irregular_components(const JonswapSpectrum& spectrum, int count,
                                                double band_min, double band_max,
                                                std::uint64_t seed) {
  const double fp = spectrum.peak_frequency();
  const double f_lo = band_min * fp, df = (band_max - band_min) * fp / count;
  SplitMix64 random(seed);
  std::vector<WaveComponent> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double f = f_lo + (i + 0.5) * df;
    out.push_back(
        {std::sqrt(2.0 * spectrum.density(f) * df), 2.0 * kPi * f, 2.0 * kPi * random.uniform()});
  }
  return out;
}

}  // namespace overtop::waves
