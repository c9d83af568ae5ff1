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
// zero): columns 2 i and 2 i + 1 of *w for cos and sin of k = k0 + i.
void FourierWeights(int n, int k0, int width, Eigen::MatrixXd* w) {
  const SampleAngles& angles = SampleAnglesOf(n);
  const int k_max = n / 2;
  w->resize(n, 2 * width);
  for (int i = 0; i < width; ++i) {
    const int k = k0 + i;
    const bool half = k == 0 || (n % 2 == 0 && k == k_max);
    const double scale = (half ? 1.0 : 2.0) / n;
    for (int j = 0; j < n; ++j) {
      const int m = static_cast<int>(static_cast<long>(k) * j % n);
      (*w)(j, 2 * i) = scale * angles.cos[m];
      (*w)(j, 2 * i + 1) = half ? 0.0 : scale * angles.sin[m];
    }
  }
}

// Harmonics per product in Fit (bounded work memory for large N).
constexpr int kFitBlock = 64;
// Up to this many samples the weights of every block are kept per thread.
constexpr int kMaxCachedWeights = 512;

// The weight blocks of n samples (n <= kMaxCachedWeights), computed once per thread.
const std::vector<Eigen::MatrixXd>& CachedWeights(int n) {
  thread_local std::map<int, std::vector<Eigen::MatrixXd>> cache;
  std::vector<Eigen::MatrixXd>& blocks = cache[n];
  if (blocks.empty()) {
    const int k_max = n / 2;
    for (int k0 = 0; k0 <= k_max; k0 += kFitBlock)
      FourierWeights(n, k0, std::min(kFitBlock, k_max + 1 - k0), &blocks.emplace_back());
  }
  return blocks;
}

// The trailing harmonics of a row whose coefficients sum in absolute value to at most
// this fraction of the row's (2^-47, 32 units of round-off) are dropped: the samples'
// round-off alone puts coefficients of a few units of round-off at every harmonic, and a
// low trigonometric polynomial (the rigid flap's B and f) then needs a few harmonics
// instead of N / 2. The values change by at most that fraction of the row's size.
constexpr double kTailTolerance = 0x1p-47;

// The highest harmonic any row of `c` (interleaved cos, sin columns) keeps.
int KeptHarmonics(const Eigen::MatrixXd& c) {
  const int k_max = static_cast<int>(c.cols()) / 2 - 1;
  int kept = 0;
  for (Eigen::Index r = 0; r < c.rows() && kept < k_max; ++r) {
    const double limit = kTailTolerance * c.row(r).cwiseAbs().sum();
    double tail = 0.0;
    int k = k_max;
    for (; k > kept; --k) {
      tail += std::abs(c(r, 2 * k)) + std::abs(c(r, 2 * k + 1));
      if (!(tail <= limit)) break;
    }
    kept = std::max(kept, k);
  }
  return kept;
}

}  // namespace

void PeriodicInterpolant::Fit(const Eigen::MatrixXd& samples) {
  const int d = static_cast<int>(samples.rows());
  const int k_max = n_ / 2;
  // All harmonics into a work matrix (per thread), then the kept ones.
  thread_local Eigen::MatrixXd all;
  all.resize(d, 2 * (k_max + 1));
  // The discrete Fourier sums as products with the weights of kFitBlock harmonics at a time.
  const std::vector<Eigen::MatrixXd>* cached =
      n_ <= kMaxCachedWeights ? &CachedWeights(n_) : nullptr;
  Eigen::MatrixXd work;
  for (int k0 = 0, b = 0; k0 <= k_max; k0 += kFitBlock, ++b) {
    const int width = std::min(kFitBlock, k_max + 1 - k0);
    if (!cached) FourierWeights(n_, k0, width, &work);
    all.middleCols(2 * k0, 2 * width).noalias() = samples * (cached ? (*cached)[b] : work);
  }
  coefficients_ = all.leftCols(2 * (KeptHarmonics(all) + 1));
  if (d <= kMaxRowMajorRows) row_major_ = coefficients_;
}

namespace {

// cos(k psi), sin(k psi), k = 0..k_max, interleaved into t (2 (k_max + 1) entries) by
// angle addition: serially up to kChains, then kChains independent recurrences from
// (cos, sin) of kChains psi (no latency-bound chain through all k).
void Harmonics(double psi, int k_max, double* t) {
  const double c1 = std::cos(psi), s1 = std::sin(psi);
  constexpr int kChains = 8;
  double ck = 1.0, sk = 0.0;
  t[0] = ck;
  t[1] = sk;
  for (int k = 1; k <= std::min(k_max, kChains); ++k) {
    const double next = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = next;
    t[2 * k] = ck;
    t[2 * k + 1] = sk;
  }
  for (int k = kChains + 1; k <= k_max; ++k) {
    const double* p = t + 2 * (k - kChains);
    t[2 * k] = p[0] * ck - p[1] * sk;
    t[2 * k + 1] = p[1] * ck + p[0] * sk;
  }
}

// Column j: Harmonics(psi[j], k_max). The propagators ask for the same Gauss points at
// every iteration and every point of a sweep, so up to kHarmonicTables tables of at most
// kMaxHarmonicTable entries are kept per thread (replaced in turn), each at the highest
// k_max asked for its azimuths (the first rows serve any lower k_max).
constexpr int kHarmonicTables = 32;
constexpr Eigen::Index kMaxHarmonicTable = 16384;

struct HarmonicTable {
  int k_max = -1;
  std::vector<double> psi;
  Eigen::MatrixXd t;   // column j: Harmonics(psi[j], k_max)
  Eigen::MatrixXd tt;  // t^T, made when first asked for (TransposedAt)
};

HarmonicTable& TableAt(const std::vector<double>& psi, int k_max) {
  thread_local std::vector<HarmonicTable> tables;
  thread_local std::size_t next = 0;
  thread_local HarmonicTable work;
  if (tables.capacity() == 0) tables.reserve(kHarmonicTables);  // references stay valid
  const auto rows = static_cast<Eigen::Index>(2 * (k_max + 1));
  const auto cols = static_cast<Eigen::Index>(psi.size());
  const bool keep = rows * cols <= kMaxHarmonicTable;
  HarmonicTable* table = &work;
  if (keep) {
    auto same = std::find_if(tables.begin(), tables.end(),
                             [&](const HarmonicTable& t) { return t.psi == psi; });
    if (same != tables.end() && same->k_max >= k_max) return *same;
    if (same != tables.end()) {
      table = &*same;
    } else if (tables.size() < kHarmonicTables) {
      table = &tables.emplace_back();
    } else {
      table = &tables[next];
      next = (next + 1) % kHarmonicTables;
    }
  }
  table->k_max = k_max;
  table->psi = psi;
  table->t.resize(rows, cols);
  table->tt.resize(0, 0);
  for (Eigen::Index j = 0; j < cols; ++j) Harmonics(psi[j], k_max, table->t.col(j).data());
  return *table;
}

Eigen::Ref<const Eigen::MatrixXd> HarmonicsAt(const std::vector<double>& psi, int k_max) {
  return TableAt(psi, k_max).t.topRows(2 * (k_max + 1));
}

// The transpose of HarmonicsAt (a row per azimuth).
Eigen::Ref<const Eigen::MatrixXd> TransposedAt(const std::vector<double>& psi, int k_max) {
  HarmonicTable& table = TableAt(psi, k_max);
  if (table.tt.size() == 0) table.tt = table.t.transpose();
  return table.tt.leftCols(2 * (k_max + 1));
}

}  // namespace

void PeriodicInterpolant::Evaluate(double psi, Eigen::VectorXd* x, Eigen::VectorXd* xdot) const {
  ROTORAERO_ASSERT(n_ > 0);
  const int k_max = static_cast<int>(coefficients_.cols()) / 2 - 1;
  // Work vector kept per thread: Evaluate is called at every Gauss point.
  thread_local Eigen::VectorXd t;  // cos(k psi), sin(k psi) interleaved
  t.resize(2 * (k_max + 1));
  Harmonics(psi, k_max, t.data());
  EvaluateWith(psi, t, x, xdot);
}

void PeriodicInterpolant::EvaluateAt(const std::vector<double>& psi, Eigen::MatrixXd* x,
                                     Eigen::MatrixXd* xdot) const {
  ROTORAERO_ASSERT(n_ > 0);
  const int k_max = static_cast<int>(coefficients_.cols()) / 2 - 1;
  const Eigen::Ref<const Eigen::MatrixXd> t = HarmonicsAt(psi, k_max);
  const auto m = static_cast<Eigen::Index>(psi.size());
  if (x) x->resize(dimension(), m);
  if (xdot) xdot->resize(dimension(), m);
  thread_local Eigen::VectorXd v, vdot;
  for (Eigen::Index j = 0; j < m; ++j) {
    EvaluateWith(psi[j], t.col(j), x ? &v : nullptr, xdot ? &vdot : nullptr);
    if (x) x->col(j) = v;
    if (xdot) xdot->col(j) = vdot;
  }
}

void PeriodicInterpolant::EvaluateWith(double psi, const Eigen::Ref<const Eigen::VectorXd>& t,
                                       Eigen::VectorXd* x, Eigen::VectorXd* xdot) const {
  const int k_max = static_cast<int>(coefficients_.cols()) / 2 - 1;
  thread_local Eigen::VectorXd dt;  // the derivative of the harmonics
  // A few rows: each a contiguous dot product (Eigen's column-major product with fewer
  // rows than a packet is scalar); up to kInlineRows rows without the call of a
  // matrix-vector kernel.
  const bool rows = row_major_.size() > 0;
  constexpr Eigen::Index kInlineRows = 4;
  auto product = [&](const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::VectorXd* out) {
    if (!rows) {
      out->noalias() = coefficients_ * v;
    } else if (row_major_.rows() <= kInlineRows) {
      out->resize(row_major_.rows());
      for (Eigen::Index r = 0; r < row_major_.rows(); ++r) (*out)(r) = row_major_.row(r).dot(v);
    } else {
      out->noalias() = row_major_ * v;
    }
  };
  if (x) product(t, x);
  if (x && !jump_psi_.empty()) *x += JumpTerms({psi});
  if (xdot) {
    dt.resize(t.size());
    for (int k = 0; k <= k_max; ++k) {
      dt(2 * k) = -k * t(2 * k + 1);
      dt(2 * k + 1) = k * t(2 * k);
    }
    product(dt, xdot);
    if (!jump_psi_.empty()) {
      *xdot -= jumps_.rowwise().sum() / (2.0 * kPi);  // H' = -1 / (2 pi), G' = H
      for (std::size_t c = 0; c < jump_psi_.size() && slope_jumps_.size() > 0; ++c)
        *xdot += Sawtooth(psi - jump_psi_[c]) * slope_jumps_.col(static_cast<Eigen::Index>(c));
    }
  }
}

PeriodicInterpolant PeriodicInterpolant::TopRows(int rows) const {
  ROTORAERO_ASSERT(jump_psi_.empty() && rows > 0 && rows <= dimension());
  PeriodicInterpolant p;
  p.n_ = n_;
  p.samples_ = samples_.topRows(rows);
  p.coefficients_ = coefficients_.topRows(rows);
  if (rows <= kMaxRowMajorRows) p.row_major_ = p.coefficients_;
  return p;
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
  const Eigen::Index d = coefficients_.rows(), depth = coefficients_.cols();
  // A few rows or harmonics (a low trigonometric polynomial, see Fit): the coefficient-based
  // product, without the packing of the matrix product's kernel; a few rows as x^T = t^T
  // c^T, vectorized along the azimuths.
  constexpr Eigen::Index kFewRows = 8, kLazyDepth = 16;
  if (d <= kFewRows) {
    thread_local Eigen::MatrixXd xt;
    xt.noalias() = TransposedAt(psi, k_max).lazyProduct(coefficients_.transpose());
    *x = xt.transpose();
  } else {
    const Eigen::Ref<const Eigen::MatrixXd> t = HarmonicsAt(psi, k_max);
    x->resize(d, t.cols());
    if (depth <= kLazyDepth)
      x->noalias() = coefficients_.lazyProduct(t);
    else
      x->noalias() = coefficients_ * t;
  }
  if (!jump_psi_.empty()) *x += JumpTerms(psi);
}

}  // namespace rotoraero
