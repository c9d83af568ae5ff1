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

namespace {

// The weights of the discrete Fourier sums of n samples for the harmonics k0..k0+width-1
// (the mean and Nyquist terms carry half the weight of the others, and their sines are
// zero): column i of *wc, *ws for k = k0 + i.
void FourierWeights(int n, int k0, int width, Eigen::MatrixXd* wc, Eigen::MatrixXd* ws) {
  const SampleAngles& angles = SampleAnglesOf(n);
  const int k_max = n / 2;
  wc->resize(n, width);
  ws->resize(n, width);
  for (int i = 0; i < width; ++i) {
    const int k = k0 + i;
    const bool half = k == 0 || (n % 2 == 0 && k == k_max);
    const double scale = (half ? 1.0 : 2.0) / n;
    for (int j = 0; j < n; ++j) {
      const int m = static_cast<int>(static_cast<long>(k) * j % n);
      (*wc)(j, i) = scale * angles.cos[m];
      (*ws)(j, i) = half ? 0.0 : scale * angles.sin[m];
    }
  }
}

// Harmonics per product in Fit (bounded work memory for large N).
constexpr int kFitBlock = 64;
// Up to this many samples the weights of every block are kept per thread.
constexpr int kMaxCachedWeights = 512;

struct WeightBlock {
  Eigen::MatrixXd wc, ws;
};

// The weight blocks of n samples (n <= kMaxCachedWeights), computed once per thread.
const std::vector<WeightBlock>& CachedWeights(int n) {
  thread_local std::map<int, std::vector<WeightBlock>> cache;
  std::vector<WeightBlock>& blocks = cache[n];
  if (blocks.empty()) {
    const int k_max = n / 2;
    for (int k0 = 0; k0 <= k_max; k0 += kFitBlock) {
      WeightBlock& b = blocks.emplace_back();
      FourierWeights(n, k0, std::min(kFitBlock, k_max + 1 - k0), &b.wc, &b.ws);
    }
  }
  return blocks;
}

}  // namespace

void PeriodicInterpolant::Fit(const Eigen::MatrixXd& samples) {
  const int d = static_cast<int>(samples.rows());
  const int k_max = n_ / 2;
  coefficients_.resize(d, 2 * (k_max + 1));
  // The discrete Fourier sums as products with the weights of kFitBlock harmonics at a time.
  const std::vector<WeightBlock>* cached = n_ <= kMaxCachedWeights ? &CachedWeights(n_) : nullptr;
  WeightBlock work;
  for (int k0 = 0, b = 0; k0 <= k_max; k0 += kFitBlock, ++b) {
    const int width = std::min(kFitBlock, k_max + 1 - k0);
    if (!cached) FourierWeights(n_, k0, width, &work.wc, &work.ws);
    const WeightBlock& w = cached ? (*cached)[b] : work;
    coefficients_.middleCols(k0, width).noalias() = samples * w.wc;
    coefficients_.middleCols(k_max + 1 + k0, width).noalias() = samples * w.ws;
  }
  if (d <= kMaxRowMajorRows) row_major_ = coefficients_;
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

// Column j: Harmonics(psi[j], k_max). The propagators ask for the same Gauss points at
// every iteration and every point of a sweep, so up to kHarmonicTables tables of at most
// kMaxHarmonicTable entries are kept per thread (replaced in turn).
constexpr int kHarmonicTables = 32;
constexpr Eigen::Index kMaxHarmonicTable = 16384;

const Eigen::MatrixXd& HarmonicsAt(const std::vector<double>& psi, int k_max) {
  struct Table {
    int k_max = -1;
    std::vector<double> psi;
    Eigen::MatrixXd t;
  };
  thread_local std::vector<Table> tables;
  thread_local std::size_t next = 0;
  thread_local Table work;
  if (tables.capacity() == 0) tables.reserve(kHarmonicTables);  // references stay valid
  const auto rows = static_cast<Eigen::Index>(2 * (k_max + 1));
  const auto cols = static_cast<Eigen::Index>(psi.size());
  const bool keep = rows * cols <= kMaxHarmonicTable;
  if (keep) {
    for (const Table& t : tables)
      if (t.k_max == k_max && t.psi == psi) return t.t;
  }
  Table* table = &work;
  if (keep) {
    if (tables.size() < kHarmonicTables) {
      table = &tables.emplace_back();
    } else {
      table = &tables[next];
      next = (next + 1) % kHarmonicTables;
    }
  }
  table->k_max = k_max;
  table->psi = psi;
  table->t.resize(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) Harmonics(psi[j], k_max, table->t.col(j).data());
  return table->t;
}

}  // namespace

void PeriodicInterpolant::Evaluate(double psi, Eigen::VectorXd* x, Eigen::VectorXd* xdot) const {
  ROTORAERO_ASSERT(n_ > 0);
  const int k_max = static_cast<int>(coefficients_.cols()) / 2 - 1;
  // Work vectors kept per thread: Evaluate is called at every Gauss point.
  thread_local Eigen::VectorXd t, dt;  // [cos(k psi); sin(k psi)], its derivative
  t.resize(2 * (k_max + 1));
  Harmonics(psi, k_max, t.data());
  // A few rows: each a contiguous dot product (Eigen's column-major product with fewer
  // rows than a packet is scalar).
  const bool rows = row_major_.size() > 0;
  if (x && rows) x->noalias() = row_major_ * t;
  if (x && !rows) x->noalias() = coefficients_ * t;
  if (x && !jump_psi_.empty()) *x += JumpTerms({psi});
  if (xdot) {
    dt.resize(t.size());
    for (int k = 0; k <= k_max; ++k) {
      dt(k) = -k * t(k_max + 1 + k);
      dt(k_max + 1 + k) = k * t(k);
    }
    if (rows)
      xdot->noalias() = row_major_ * dt;
    else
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
  const Eigen::MatrixXd& t = HarmonicsAt(psi, k_max);
  x->resize(coefficients_.rows(), t.cols());
  x->noalias() = coefficients_ * t;
  if (!jump_psi_.empty()) *x += JumpTerms(psi);
}

}  // namespace rotoraero
