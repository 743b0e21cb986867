#include "waves/solitary_exact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/FFT>

#include "common/numbers.hpp"

namespace overtop::waves {

namespace {

constexpr int kGrid = 8192;           // Fourier modes of the Babenko solve (even)
constexpr double kTolerance = 1e-13;  // Petviashvili: largest change of eta / d to stop at
constexpr int kMaxIterations = 5000;
constexpr double kKeepCoefficient = 1e-15;  // modes kept: |eta_m| above this times the largest
constexpr double kLimit = 0.78;             // H/d of the highest solitary wave (about 0.7967)

/// The tails' decay rate kappa d of a solitary wave of Froude number squared F2, from linear
/// theory: F2 = tan(kappa d) / (kappa d), solved on (0, 1.5) by bisection.
double tail_decay(double F2) {
  double lo = 1e-9, hi = 1.5;
  const auto f = [F2](double x) { return std::sin(x) / x - F2 * std::cos(x); };
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

ExactSolitaryWave::ExactSolitaryWave(double height, double depth, double gravity)
    : H_(height), d_(depth), g_(gravity) {
  const double eps = H_ / d_;
  if (!(eps > 0.0 && eps < kLimit))
    throw std::invalid_argument("exact solitary wave: H/d = " + std::to_string(eps) +
                                " must be in (0, " + std::to_string(kLimit) + ")");
  // First guess: Grimshaw's (1971) third-order Froude number, the KdV shape of its tail's decay.
  double F2 = 1.0 + eps - 0.05 * eps * eps - 3.0 / 70.0 * eps * eps * eps;
  const double kappa = tail_decay(F2);
  half_period_ = 17.0 * std::log(10.0) / kappa;  // eta ~ 1e-17 H at the grid's ends
  const int N = kGrid;
  const double dxi = 2.0 * half_period_ / N;
  dk_ = kPi / half_period_;
  std::vector<double> xi(N), k(N), C(N);
  for (int j = 0; j < N; ++j) {
    xi[j] = (j - N / 2 + 1) * dxi;  // xi = 0 (the crest) is a grid point
    const int m = j < N / 2 ? j : j - N;
    k[j] = m * dk_;
    C[j] = m == 0 ? 1.0 : k[j] / std::tanh(k[j]);
  }

  Eigen::FFT<double> fft;
  std::vector<double> eta(N), eta1(N), Ceta(N), work(N);
  std::vector<Complex> eta_hat, spec(N), nl_hat, tmp_hat;
  for (int j = 0; j < N; ++j) {
    const double s = 1.0 / std::cosh(0.5 * kappa * xi[j]);
    eta[j] = eps * s * s;
  }
  double change = 1.0;
  int it = 0;
  for (; it < kMaxIterations && change > kTolerance; ++it) {
    fft.fwd(eta_hat, eta);
    for (int j = 0; j < N; ++j) spec[j] = C[j] * eta_hat[j];
    fft.inv(Ceta, spec);
    double M0 = 0.0, P0 = 0.0;
    for (int j = 0; j < N; ++j) {
      M0 += eta[j] * (1.0 + Ceta[j]);
      P0 += 0.5 * (1.0 + Ceta[j]) * eta[j] * eta[j];
    }
    F2 = 1.0 + 3.0 * P0 / M0;  // the Froude number that this eta's energy balance gives
    // Nonlinear part C(eta^2)/2 + eta C(eta), and Petviashvili's stabilising factor.
    for (int j = 0; j < N; ++j) work[j] = eta[j] * eta[j];
    fft.fwd(nl_hat, work);
    for (int j = 0; j < N; ++j) work[j] = eta[j] * Ceta[j];
    fft.fwd(tmp_hat, work);
    double S1 = 0.0, S2 = 0.0;
    for (int j = 0; j < N; ++j) {
      nl_hat[j] = 0.5 * C[j] * nl_hat[j] + tmp_hat[j];
      const double Lop = F2 * C[j] - 1.0;
      S1 += std::norm(eta_hat[j]) * Lop;
      S2 += (std::conj(eta_hat[j]) * nl_hat[j]).real();
      spec[j] = nl_hat[j] / Lop;
    }
    const double S = (S1 / S2) * (S1 / S2);
    for (auto& v : spec) v *= S;
    fft.inv(eta1, spec);
    const double top = *std::max_element(eta1.begin(), eta1.end());
    change = 0.0;
    for (int j = 0; j < N; ++j) {
      eta1[j] *= eps / top;  // renormalised to the crest height
      change = std::max(change, std::fabs(eta1[j] - eta[j]));
    }
    eta.swap(eta1);
  }
  if (change > kTolerance)
    throw std::runtime_error(
        "exact solitary wave: Petviashvili's iteration did not converge for "
        "H/d = " +
        std::to_string(eps));
  froude_ = std::sqrt(F2);
  fft.fwd(eta_hat, eta);
  for (int j = 0; j < N; ++j) spec[j] = C[j] * eta_hat[j];
  fft.inv(Ceta, spec);
  mass_ = 0.0;
  for (int j = 0; j < N; ++j) mass_ += eta[j] * (1.0 + Ceta[j]) * dxi;

  // Fourier coefficients about xi = 0, eta(xi) = sum_m c_m e^{i m dk xi}, and those of the map
  //   z(zeta) = (1 + c_0) zeta + i c_0 + sum_{m != 0} b_m e^{i k_m zeta},
  //   b_m = -i (coth k_m - 1) c_m,
  // holomorphic in the strip, with Im z = eta on beta = 0 and Im z = -1 on the bed, beta = -1.
  std::vector<Complex> coef(N);
  double largest = 0.0;
  for (int j = 0; j < N; ++j) {
    coef[j] = eta_hat[j] * std::polar(1.0 / N, -k[j] * xi[0]);
    largest = std::max(largest, std::abs(coef[j]));
  }
  mean_ = coef[0].real();
  int M = 1;
  for (int m = 1; m < N / 2; ++m)
    if (std::abs(coef[m]) > kKeepCoefficient * largest ||
        std::abs(coef[N - m]) > kKeepCoefficient * largest)
      M = m;
  b_plus_.resize(M);
  b_minus_.resize(M);
  const Complex I(0.0, 1.0);
  for (int m = 1; m <= M; ++m) {
    const double km = m * dk_, coth = 1.0 / std::tanh(km);
    b_plus_[m - 1] = -I * (coth - 1.0) * coef[m];
    b_minus_[m - 1] = -I * (-coth - 1.0) * coef[N - m];
  }
}

void ExactSolitaryWave::map(Complex zeta, Complex& z, Complex& dz) const {
  const Complex I(0.0, 1.0);
  const Complex q = std::exp(I * dk_ * zeta), q_inv = 1.0 / q;
  Complex qp = 1.0, qm = 1.0, sum_z = 0.0, sum_dz = 0.0;
  for (std::size_t m = 1; m <= b_plus_.size(); ++m) {
    qp *= q;
    qm *= q_inv;
    const double km = static_cast<double>(m) * dk_;
    const Complex a = b_plus_[m - 1] * qp, b = b_minus_[m - 1] * qm;
    sum_z += a + b;
    sum_dz += I * km * (a - b);
  }
  z = (1.0 + mean_) * zeta + I * mean_ + sum_z;
  dz = (1.0 + mean_) + sum_dz;
}

double ExactSolitaryWave::surface_xi(double X) const {
  double xi = X / (1.0 + mean_);
  Complex z, dz;
  for (int it = 0; it < 60; ++it) {
    map(xi, z, dz);
    const double step = (z.real() - X) / dz.real();
    xi -= step;
    if (std::fabs(step) < 1e-13 * (1.0 + std::fabs(xi))) break;
  }
  return xi;
}

double ExactSolitaryWave::eta(double xi) const {
  const double X = xi / d_;
  if (std::fabs(X) >= half_period_) return 0.0;
  Complex z, dz;
  map(surface_xi(X), z, dz);
  return z.imag() * d_;
}

Kinematics ExactSolitaryWave::kinematics(double xi, double zb) const {
  const double X = xi / d_, Y = zb / d_ - 1.0;  // Y above still water
  if (std::fabs(X) >= half_period_) return {};
  Complex z, dz;
  const double xs = surface_xi(X);
  map(xs, z, dz);
  const double eta_s = z.imag();
  // Newton for zeta with z(zeta) = X + i Y, from the point at the same fraction of the depth.
  Complex zeta(xs, std::clamp((Y - eta_s) / (1.0 + eta_s), -1.0, 0.0));
  const Complex target(X, Y);
  for (int it = 0; it < 60; ++it) {
    map(zeta, z, dz);
    const Complex step = (z - target) / dz;
    zeta -= step;
    zeta.imag(std::clamp(zeta.imag(), -1.0, 0.0));
    if (std::abs(step) < 1e-12) break;
  }
  map(zeta, z, dz);
  const Complex W = froude_ * (1.0 - 1.0 / dz);  // (u - i w) / sqrt(g d)
  const double u = W.real(), w = -W.imag(), scale = std::sqrt(g_ * d_);
  const double p = froude_ * u - 0.5 * (u * u + w * w) - Y;  // p / (rho g d), Bernoulli
  return {u * scale, w * scale, g_ * d_ * (p - (eta_s - Y))};
}

double ExactSolitaryWave::half_length(double fraction) const {
  // eta falls monotonically from the crest: bisection on the surface's xi.
  double lo = 0.0, hi = half_period_;
  Complex z, dz;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * half_period_; ++it) {
    const double mid = 0.5 * (lo + hi);
    map(mid, z, dz);
    (z.imag() > fraction * H_ / d_ ? lo : hi) = mid;
  }
  map(0.5 * (lo + hi), z, dz);
  return z.real() * d_;
}

}  // namespace overtop::waves
