#include "solve/periodic_interpolant.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/constants.h"
#include "core/error.h"

namespace rotoraero {

const SampleAngles& SampleAnglesOf(int n) {
  thread_local std::map<int, SampleAngles> cache;
  SampleAngles& a = cache[n];
  if (a.cos.empty()) {
    a.cos.resize(n);
    a.sin.resize(n);
    for (int m = 0; m < n; ++m) {
      a.cos[m] = std::cos(2.0 * kPi * m / n);
      a.sin[m] = std::sin(2.0 * kPi * m / n);
    }
  }
  return a;
}

std::vector<double> PeriodicInterpolant::Azimuths(int n) {
  std::vector<double> psi(n);
  for (int j = 0; j < n; ++j) psi[j] = 2.0 * kPi * j / n;
  return psi;
}

namespace {

// t mod 2 pi in [0, 2 pi).
double Reduced(double t) {
  const double tau = t - 2.0 * kPi * std::floor(t / (2.0 * kPi));
  return tau >= 2.0 * kPi ? 0.0 : tau;
}

}  // namespace

double PeriodicInterpolant::Sawtooth(double t) { return 0.5 - Reduced(t) / (2.0 * kPi); }

double PeriodicInterpolant::SawtoothIntegral(double t) {
  const double tau = Reduced(t);
  return 0.5 * tau - tau * tau / (4.0 * kPi);
}

PeriodicInterpolant::PeriodicInterpolant(const Eigen::MatrixXd& samples)
    : n_(static_cast<int>(samples.cols())), samples_(samples) {
  ROTORAERO_ASSERT(n_ >= 2);
  Fit(samples);
}

PeriodicInterpolant::PeriodicInterpolant(const Eigen::MatrixXd& samples,
                                         std::vector<double> jump_azimuths,
                                         const Eigen::MatrixXd& jumps,
                                         const Eigen::MatrixXd& slope_jumps)
    : n_(static_cast<int>(samples.cols())), samples_(samples) {
  const auto c = static_cast<Eigen::Index>(jump_azimuths.size());
  ROTORAERO_ASSERT(n_ >= 2 && jumps.rows() == samples.rows() && jumps.cols() == c);
  ROTORAERO_ASSERT(slope_jumps.size() == 0 ||
                   (slope_jumps.rows() == samples.rows() && slope_jumps.cols() == c));
  if (c == 0) {
    Fit(samples);
    return;
  }
  for (double& psi : jump_azimuths) psi = Reduced(psi);
  jump_psi_ = std::move(jump_azimuths);
  jumps_ = jumps;
  slope_jumps_ = slope_jumps;
  // The smoother remainder at the samples (Eq. P6).
  Fit(samples - JumpTerms(Azimuths(n_)));
}

Eigen::MatrixXd PeriodicInterpolant::JumpTerms(const std::vector<double>& psi) const {
  const auto c = static_cast<Eigen::Index>(jump_psi_.size());
  const auto m = static_cast<Eigen::Index>(psi.size());
  Eigen::MatrixXd h(c, m);
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = 0; i < c; ++i) h(i, j) = Sawtooth(psi[j] - jump_psi_[i]);
  Eigen::MatrixXd terms = jumps_ * h;
  if (slope_jumps_.size() > 0) {
    for (Eigen::Index j = 0; j < m; ++j)
      for (Eigen::Index i = 0; i < c; ++i) h(i, j) = SawtoothIntegral(psi[j] - jump_psi_[i]);
    terms.noalias() += slope_jumps_ * h;
  }
  return terms;
}

void PeriodicInterpolant::Fit(const Eigen::MatrixXd& samples) {
  const SampleAngles& angles = SampleAnglesOf(n_);
  const int d = static_cast<int>(samples.rows());
  const int k_max = n_ / 2;
  coefficients_.resize(d, 2 * (k_max + 1));
  // The discrete Fourier sums as products with the weights of kBlock harmonics at a time
  // (bounded work memory for large N): the mean and Nyquist terms carry half the weight of
  // the others, and their sines are zero.
  constexpr int kBlock = 64;
  Eigen::MatrixXd wc(n_, std::min(kBlock, k_max + 1)), ws(n_, wc.cols());
  for (int k0 = 0; k0 <= k_max; k0 += kBlock) {
    const int width = std::min(kBlock, k_max + 1 - k0);
    for (int i = 0; i < width; ++i) {
      const int k = k0 + i;
      const bool half = k == 0 || (n_ % 2 == 0 && k == k_max);
      const double scale = (half ? 1.0 : 2.0) / n_;
      for (int j = 0; j < n_; ++j) {
        const int m = static_cast<int>(static_cast<long>(k) * j % n_);
        wc(j, i) = scale * angles.cos[m];
        ws(j, i) = half ? 0.0 : scale * angles.sin[m];
      }
    }
    coefficients_.middleCols(k0, width).noalias() = samples * wc.leftCols(width);
    coefficients_.middleCols(k_max + 1 + k0, width).noalias() = samples * ws.leftCols(width);
  }
}

namespace {

// [cos(k psi); sin(k psi)], k = 0..k_max, into t (2 (k_max + 1) entries) by angle
// addition: serially up to kChains, then kChains independent recurrences from (cos, sin)
// of kChains psi (no latency-bound chain through all k).
void Harmonics(double psi, int k_max, double* t) {
  double* c = t;
  double* s = t + k_max + 1;
  const double c1 = std::cos(psi), s1 = std::sin(psi);
  constexpr int kChains = 8;
  double ck = 1.0, sk = 0.0;
  c[0] = ck;
  s[0] = sk;
  for (int k = 1; k <= std::min(k_max, kChains); ++k) {
    const double next = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = next;
    c[k] = ck;
    s[k] = sk;
  }
  for (int k = kChains + 1; k <= k_max; ++k) {
    c[k] = c[k - kChains] * ck - s[k - kChains] * sk;
    s[k] = s[k - kChains] * ck + c[k - kChains] * sk;
  }
}

}  // namespace

void PeriodicInterpolant::Evaluate(double psi, Eigen::VectorXd* x, Eigen::VectorXd* xdot) const {
  ROTORAERO_ASSERT(n_ > 0);
  const int k_max = static_cast<int>(coefficients_.cols()) / 2 - 1;
  // Work vectors kept per thread: Evaluate is called at every Gauss point.
  thread_local Eigen::VectorXd t, dt;  // [cos(k psi); sin(k psi)], its derivative
  t.resize(2 * (k_max + 1));
  Harmonics(psi, k_max, t.data());
  if (x) x->noalias() = coefficients_ * t;
  if (x && !jump_psi_.empty()) *x += JumpTerms({psi});
  if (xdot) {
    dt.resize(t.size());
    for (int k = 0; k <= k_max; ++k) {
      dt(k) = -k * t(k_max + 1 + k);
      dt(k_max + 1 + k) = k * t(k);
    }
    xdot->noalias() = coefficients_ * dt;
    if (!jump_psi_.empty()) {
      *xdot -= jumps_.rowwise().sum() / (2.0 * kPi);  // H' = -1 / (2 pi), G' = H
      for (std::size_t c = 0; c < jump_psi_.size() && slope_jumps_.size() > 0; ++c)
        *xdot += Sawtooth(psi - jump_psi_[c]) * slope_jumps_.col(static_cast<Eigen::Index>(c));
    }
  }
}

Eigen::VectorXd PeriodicInterpolant::Mean() const {
  ROTORAERO_ASSERT(n_ > 0);
  Eigen::VectorXd mean = coefficients_.col(0);
  if (slope_jumps_.size() > 0) mean += slope_jumps_.rowwise().sum() * (kPi / 6.0);
  return mean;
}

void PeriodicInterpolant::EvaluateMany(const std::vector<double>& psi, Eigen::MatrixXd* x) const {
  ROTORAERO_ASSERT(n_ > 0);
  const int k_max = static_cast<int>(coefficients_.cols()) / 2 - 1;
  thread_local Eigen::MatrixXd t;
  t.resize(2 * (k_max + 1), static_cast<Eigen::Index>(psi.size()));
  for (std::size_t j = 0; j < psi.size(); ++j) Harmonics(psi[j], k_max, t.col(j).data());
  x->resize(coefficients_.rows(), t.cols());
  x->noalias() = coefficients_ * t;
  if (!jump_psi_.empty()) *x += JumpTerms(psi);
}

}  // namespace rotoraero
