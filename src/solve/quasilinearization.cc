#include "solve/quasilinearization.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "core/constants.h"
#include "core/error.h"
#include "solve/propagator.h"

namespace rotoraero {

// The case layer validates the case keys that set these (io/case_schema.cc) before any
// work; a value out of range here is a bug of the caller.
void QuasilinearizationOptions::Validate() const {
  ode.Validate();
  if (samples != 0 && !(samples >= 8 && samples <= 4096))
    throw UsageError(fmt::format(
        "QuasilinearizationOptions::samples must be 0 or in [8, 4096], got {}", samples));
  if (!(response_samples >= 8 && response_samples <= 4096))
    throw UsageError(
        fmt::format("QuasilinearizationOptions::response_samples must be in [8, 4096], got {}",
                    response_samples));
  if (jump_samples != 0 && !(jump_samples >= 8 && jump_samples <= 4096))
    throw UsageError(fmt::format(
        "QuasilinearizationOptions::jump_samples must be 0 or in [8, 4096], got {}", jump_samples));
  // With jumps the response is stored at jump_samples.
  const int stored = samples > 0 ? samples : response_samples;
  const int jump_stored = samples > 0 && jump_samples > samples ? jump_samples : stored;
  if (intervals < 0 || (intervals > 0 && (intervals % stored != 0 || intervals % jump_stored != 0)))
    throw UsageError(
        fmt::format("QuasilinearizationOptions::intervals must be 0 or a multiple of the "
                    "response samples ({} and {}), got {}",
                    stored, jump_stored, intervals));
  if (!(plain_start >= 0.0 && plain_start < 1.0))
    throw UsageError(fmt::format("QuasilinearizationOptions::plain_start must be in [0, 1), got {}",
                                 plain_start));
  if (!(propagator_accuracy > 0.0))
    throw UsageError(fmt::format(
        "QuasilinearizationOptions::propagator_accuracy must be > 0, got {}", propagator_accuracy));
  if (!(tolerance > 0.0)) {
    throw UsageError(
        fmt::format("QuasilinearizationOptions::tolerance must be > 0, got {}", tolerance));
  }
  if (max_iterations < 1) {
    throw UsageError(fmt::format("QuasilinearizationOptions::max_iterations must be >= 1, got {}",
                                 max_iterations));
  }
}

namespace {

thread_local IterationObserver t_observer;

}  // namespace

ScopedIterationObserver::ScopedIterationObserver(IterationObserver observer)
    : previous_(std::move(t_observer)) {
  t_observer = std::move(observer);
}

ScopedIterationObserver::~ScopedIterationObserver() { t_observer = std::move(previous_); }

namespace {

// Largest number of propagator intervals the step doubling tries.
constexpr int kMaxPropagatorIntervals = 16384;

// The state map of the Newton step at a jump of F at psi that moves with q (Eq. P8):
// q(psi+) = q(psi-) + rate * gradient . (q(psi-) - about), about = q^k(psi); none if
// `gradient` is empty.
struct Saltation {
  double psi = 0.0;
  Eigen::VectorXd rate, gradient, about;
};

// The linear system of iteration k, Eq. (6): q' = B^k(psi) q + f^k(psi), built from F
// and its Jacobians about q^k(psi), q^k'(psi) (zero if `about` is empty); with
// `samples` > 0 tabulated at equally spaced azimuths and interpolated.
class Linearization {
 public:
  // `search`: the equally spaced azimuths between which the switching functions' sign
  // changes are looked for (0: the model's jumps are not located).
  // `max_jumps` > 0: more sign changes than that leave the linearization unresolved
  // (nothing tabulated, unresolved() true).
  Linearization(const PeriodicSystem& system, const PeriodicInterpolant& about, int samples,
                int search, int max_jumps = 0)
      : system_(system), about_(about), n_(system.size()) {
    q_.setZero(n_);
    qdot_.setZero(n_);
    if (search > 0 && system.num_switches() > 0) LocateJumps(search, max_jumps);
    if (samples > 0 && !unresolved_) {
      Eigen::MatrixXd table(n_ * n_ + n_, samples);
      Eigen::MatrixXd B(n_, n_);
      Eigen::VectorXd f(n_);
      const auto psi = PeriodicInterpolant::Azimuths(samples);
      // q^k and q^k' at the samples at once (the numbers of about_.Evaluate).
      Eigen::MatrixXd q_at, qdot_at;
      if (!about_.empty()) about_.EvaluateAt(psi, &q_at, &qdot_at);
      for (int j = 0; j < samples; ++j) {
        if (!about_.empty()) {
          q_ = q_at.col(j);
          qdot_ = qdot_at.col(j);
        }
        DirectAbout(psi[j], &B, &f);
        table.col(j).head(n_ * n_) = Eigen::Map<const Eigen::VectorXd>(B.data(), n_ * n_);
        table.col(j).tail(n_) = f;
      }
      // The jumps of [vec(B); f] and of its psi-derivative at each psi_c, from two
      // evaluations on either side (one-sided differences over kSlopeStep; Eq. P6).
      const auto c_count = static_cast<Eigen::Index>(jumps_.size());
      Eigen::MatrixXd jumps(n_ * n_ + n_, c_count), slope_jumps(n_ * n_ + n_, c_count);
      Eigen::MatrixXd before(n_ * n_ + n_, c_count);  // [vec(B); f] at psi_c-
      Eigen::VectorXd near(n_ * n_ + n_), far(n_ * n_ + n_);
      auto entries_at = [&](double at, Eigen::VectorXd* e) {
        Direct(at, &B, &f);
        e->head(n_ * n_) = Eigen::Map<const Eigen::VectorXd>(B.data(), n_ * n_);
        e->tail(n_) = f;
      };
      std::vector<bool> resolved(jumps_.size(), true);
      for (Eigen::Index c = 0; c < c_count; ++c) {
        jumps.col(c).setZero();
        slope_jumps.col(c).setZero();
        // q^k's own kink from the last iteration's jump nearby (Eq. P7): the one-sided
        // evaluations start beyond both, so none straddles it.
        double lo = jumps_[c], hi = jumps_[c];
        for (double kink : about_.jump_azimuths()) {
          double d = kink - jumps_[c];
          d -= 2.0 * kPi * std::round(d / (2.0 * kPi));
          if (std::abs(d) < kKinkMatch) {
            lo = std::min(lo, jumps_[c] + d);
            hi = std::max(hi, jumps_[c] + d);
          }
        }
        for (int side : {1, -1}) {
          // The slope's step stays on this side of the neighbouring jump.
          const double gap = Gap(jumps_, static_cast<std::size_t>(c), side);
          const double step = std::min(kSlopeStep, 0.25 * gap);
          const double from = (side > 0 ? hi : lo) + side * kJumpSide;
          entries_at(from, &near);
          entries_at(from + side * step, &far);
          jumps.col(c) += side * near;
          if (side < 0) before.col(c) = near;
          slope_jumps.col(c) += (far - near) / step;
          // A jump that is not one on the scale of the samples (a load that turns sharply
          // but continuously within the step, as the table model's angle of attack through
          // +-90 deg) shows as a one-sided slope far above the secant to the nearest sample
          // on that side: such a jump is left to the plain interpolant.
          const double h = 2.0 * kPi / samples;
          const double to = side > 0 ? std::ceil(from / h) * h : std::floor(from / h) * h;
          if (std::abs(to - from) < gap && std::abs(to - from) > 10.0 * step) {
            const int j = static_cast<int>(std::lround(to / h)) % samples;
            const double secant =
                ((table.col((j + samples) % samples) - near) / (to - from)).cwiseAbs().maxCoeff();
            const double slope = ((far - near) / step).cwiseAbs().maxCoeff();
            if (slope > kMaxSlopeRatio * secant + 1e-12) resolved[c] = false;
          }
        }
      }
      // Only the resolved jumps are kept (Eq. P6).
      std::vector<double> kept;
      std::vector<int> kept_switches;
      std::vector<Eigen::Index> columns;
      for (Eigen::Index c = 0; c < c_count; ++c)
        if (resolved[c]) {
          kept.push_back(jumps_[c]);
          kept_switches.push_back(switch_of_[c]);
          columns.push_back(c);
        }
      if (static_cast<Eigen::Index>(kept.size()) != c_count) {
        jumps_ = std::move(kept);
        switch_of_ = std::move(kept_switches);
        jumps = jumps(Eigen::all, columns).eval();
        slope_jumps = slope_jumps(Eigen::all, columns).eval();
        before = before(Eigen::all, columns).eval();
      }
      table_ = PeriodicInterpolant(table, jumps_, jumps, slope_jumps);
      jump_values_ = jumps;
      slope_values_ = slope_jumps;
      before_values_ = std::move(before);
    }
  }

  // Where F may jump along q^k: the sign changes of the model's switching functions.
  const std::vector<double>& jumps() const { return jumps_; }
  // More sign changes than `max_jumps`: nothing located or tabulated.
  bool unresolved() const { return unresolved_; }
  long sign_changes() const { return sign_changes_; }

  // The solution q of q' = B q + f from its equally spaced samples, interpolated with the
  // jumps of its rate where B and f jump, [q'] = [B] q(psi_c) + [f] (Eq. P7); q(psi_c)
  // from the interpolant, refined once. Without tabulated jumps: the plain interpolant.
  // `kinks`: where the response's rate jumps (default: at the jumps of the table; the
  // moved jumps of Eq. P8).
  PeriodicInterpolant Response(const Eigen::MatrixXd& samples,
                               const std::vector<double>* kinks = nullptr) const {
    PeriodicInterpolant q(samples);
    const auto c_count = static_cast<Eigen::Index>(jumps_.size());
    if (c_count == 0 || jump_values_.cols() != c_count) return q;
    const std::vector<double>& at_psi = kinks ? *kinks : jumps_;
    ROTORAERO_ASSERT(static_cast<Eigen::Index>(at_psi.size()) == c_count);
    Eigen::MatrixXd rate_jumps(n_, c_count);
    Eigen::VectorXd at;
    for (int pass = 0; pass < 2; ++pass) {
      for (Eigen::Index c = 0; c < c_count; ++c) {
        q.Evaluate(at_psi[c], &at, nullptr);
        rate_jumps.col(c) = RateJump(c, at);
      }
      q = PeriodicInterpolant(samples, at_psi, Eigen::MatrixXd::Zero(n_, c_count), rate_jumps);
    }
    return q;
  }

  // The state maps of Eq. (P8) at the tabulated jumps, where F's jump moves with q: the
  // rate jump r = [B] q^k + [f] and g = (ds/dq + B^T ds/dq') / (ds/dpsi) of the switching
  // function, ds/dpsi along the flow before the jump, by differences; one per jump,
  // empty (no map) at a grazing crossing (ds/dpsi ~ 0).
  std::vector<Saltation> Saltations() {
    std::vector<Saltation> out;
    const auto c_count = static_cast<Eigen::Index>(jumps_.size());
    if (c_count == 0 || jump_values_.cols() != c_count) return out;
    Eigen::VectorXd q(n_), qd(n_), s0, s1;
    for (Eigen::Index c = 0; c < c_count; ++c) {
      const double psi = jumps_[c];
      const int i = switch_of_[c];
      if (!about_.empty()) {
        about_.Evaluate(psi, &q, &qd);
      } else {
        q.setZero();
        qd.setZero();
      }
      system_.Switches(psi, q, qd, &s0);
      const double scale = std::max(1.0, std::abs(s0(i)));
      out.emplace_back().psi = psi;
      Eigen::VectorXd ds_dq(n_), ds_dqd = Eigen::VectorXd::Zero(n_);
      for (int j = 0; j < n_; ++j) {
        const double eq = kGradientStep * std::max(1.0, std::abs(q(j)));
        q(j) += eq;
        system_.Switches(psi, q, qd, &s1);
        q(j) -= eq;
        ds_dq(j) = (s1(i) - s0(i)) / eq;
      }
      // ds/dq' one by one only if a step in all of q' at once moves s (the blade's u_T
      // does not depend on q').
      const Eigen::VectorXd probe =
          kGradientStep *
          (Eigen::VectorXd::LinSpaced(n_, 1.0, 2.0).array() * qd.cwiseAbs().cwiseMax(1.0).array())
              .matrix();
      system_.Switches(psi, q, qd + probe, &s1);
      const bool on_rates = s1(i) != s0(i);
      for (int j = 0; j < n_ && on_rates; ++j) {
        const double ed = kGradientStep * std::max(1.0, std::abs(qd(j)));
        qd(j) += ed;
        system_.Switches(psi, q, qd, &s1);
        qd(j) -= ed;
        ds_dqd(j) = (s1(i) - s0(i)) / ed;
      }
      // ds/dpsi along the incoming flow q' = B- q + f- (the crossing's time is that of
      // the side the trajectory comes from).
      system_.Switches(psi + kRateStep, q, qd, &s1);
      const double s_ahead = s1(i);
      system_.Switches(psi - kRateStep, q, qd, &s1);
      const Eigen::Map<const Eigen::MatrixXd> B(before_values_.col(c).data(), n_, n_);
      const double sdot =
          (s_ahead - s1(i)) / (2.0 * kRateStep) + ds_dq.dot(B * q + before_values_.col(c).tail(n_));
      if (!std::isfinite(sdot) || std::abs(sdot) < kGrazing * scale) continue;
      Eigen::VectorXd rate = RateJump(c, q);
      Eigen::VectorXd gradient = (ds_dq + B.transpose() * ds_dqd) / sdot;
      if (!rate.allFinite() || !gradient.allFinite()) continue;
      out.back().about = q;
      out.back().rate = std::move(rate);
      out.back().gradient = std::move(gradient);
    }
    return out;
  }

  void Evaluate(double psi, Eigen::MatrixXd* B, Eigen::VectorXd* f) {
    if (table_.empty()) return Direct(psi, B, f);
    table_.Evaluate(psi, &entries_, nullptr);
    *B = Eigen::Map<const Eigen::MatrixXd>(entries_.data(), n_, n_);
    *f = entries_.tail(n_);
  }

  // Column j of *entries is [vec(B); f] at psi[j]: from the table in one product.
  void EvaluateMany(const std::vector<double>& psi, Eigen::MatrixXd* entries) {
    if (!table_.empty()) return table_.EvaluateMany(psi, entries);
    entries->resize(n_ * n_ + n_, static_cast<Eigen::Index>(psi.size()));
    for (std::size_t j = 0; j < psi.size(); ++j) {
      Direct(psi[j], &B_, &f_);
      entries->col(j).head(n_ * n_) = Eigen::Map<const Eigen::VectorXd>(B_.data(), n_ * n_);
      entries->col(j).tail(n_) = f_;
    }
  }

  long evaluations() const { return evaluations_; }

  // B at equally spaced azimuths: the table, or `samples` direct evaluations.
  PeriodicInterpolant Table(int samples) {
    if (!table_.empty()) {
      const int b = n_ * n_;
      if (jumps_.empty()) return table_.TopRows(b);
      return PeriodicInterpolant(table_.sample_matrix().topRows(b), jumps_, jump_values_.topRows(b),
                                 slope_values_.topRows(b));
    }
    Eigen::MatrixXd table(n_ * n_, samples);
    Eigen::MatrixXd B(n_, n_);
    Eigen::VectorXd f(n_);
    const auto psi = PeriodicInterpolant::Azimuths(samples);
    for (int j = 0; j < samples; ++j) {
      Direct(psi[j], &B, &f);
      table.col(j) = Eigen::Map<const Eigen::VectorXd>(B.data(), n_ * n_);
    }
    return PeriodicInterpolant(table);
  }

 private:
  // Eqs. (7)-(8): B = [I - dF/dq']^{-1} dF/dq, f = [I - dF/dq']^{-1}
  // (F - dF/dq q^k - dF/dq' q^k').
  void Direct(double psi, Eigen::MatrixXd* B, Eigen::VectorXd* f) {
    if (!about_.empty()) about_.Evaluate(psi, &q_, &qdot_);
    DirectAbout(psi, B, f);
  }

  // Direct with q^k(psi), q^k'(psi) in q_, qdot_.
  void DirectAbout(double psi, Eigen::MatrixXd* B, Eigen::VectorXd* f) {
    system_.Evaluate(psi, q_, qdot_, &F_, &dFdq_, &dFdqdot_);
    ++evaluations_;
    ROTORAERO_ASSERT(F_.size() == n_ && dFdq_.rows() == n_ && dFdq_.cols() == n_);
    rhs_ = F_ - dFdq_ * q_;
    if (dFdqdot_.size() == 0 || dFdqdot_.isZero(0.0)) {
      *B = dFdq_;
      *f = rhs_;
      return;
    }
    ROTORAERO_ASSERT(dFdqdot_.rows() == n_ && dFdqdot_.cols() == n_);
    rhs_ -= dFdqdot_ * qdot_;
    lu_.compute(Eigen::MatrixXd::Identity(n_, n_) - dFdqdot_);
    *B = lu_.solve(dFdq_);
    *f = lu_.solve(rhs_);
  }

  // The sign changes of the switching functions along q^k(psi) (s < 0 against s >= 0,
  // as the models branch), between `search` equally spaced azimuths, each to kJumpTolerance
  // by the Illinois variant of regula falsi. Two sign changes of one function between
  // neighbouring azimuths are not seen (a station touching u_T = 0).
  void LocateJumps(int search, int max_jumps) {
    const auto psi = PeriodicInterpolant::Azimuths(search);
    Eigen::MatrixXd s(system_.num_switches(), search);
    Eigen::VectorXd si;
    for (int j = 0; j < search; ++j) {
      SwitchesAt(psi[j], &si);
      s.col(j) = si;
    }
    const auto negative = [](double v) { return v < 0.0; };
    if (max_jumps > 0) {
      for (Eigen::Index i = 0; i < s.rows(); ++i)
        for (int j = 0; j < search; ++j)
          sign_changes_ += negative(s(i, j)) != negative(s(i, (j + 1) % search));
      if (sign_changes_ > max_jumps) {
        unresolved_ = true;
        return;
      }
    }
    std::vector<std::pair<double, int>> located;  // (psi_c, switching function)
    for (Eigen::Index i = 0; i < s.rows(); ++i)
      for (int j = 0; j < search; ++j) {
        const int next = (j + 1) % search;
        if (negative(s(i, j)) == negative(s(i, next))) continue;
        double a = psi[j], b = psi[j] + 2.0 * kPi / search, fa = s(i, j), fb = s(i, next);
        int side = 0;
        for (int it = 0; it < 60 && b - a > kJumpTolerance; ++it) {
          const double m = (fa == fb) ? 0.5 * (a + b) : b - fb * (b - a) / (fb - fa);
          const double c = std::clamp(m, a + 0.01 * (b - a), b - 0.01 * (b - a));
          SwitchesAt(c, &si);
          const double fc = si(i);
          if (negative(fc) == negative(fb)) {
            b = c;
            fb = fc;
            if (side == 1) fa *= 0.5;
            side = 1;
          } else {
            a = c;
            fa = fc;
            if (side == -1) fb *= 0.5;
            side = -1;
          }
        }
        located.emplace_back(0.5 * (a + b), static_cast<int>(i));
      }
    std::sort(located.begin(), located.end());
    for (const auto& [psi_c, i] : located) {
      jumps_.push_back(psi_c);
      switch_of_.push_back(i);
    }
    // Two jumps closer than kMinJumpGap (a station dipping into reversed flow for an
    // instant) are left out: a pulse that short changes no integral that matters, and
    // their one-sided evaluations would straddle each other.
    const std::size_t m = jumps_.size();
    std::vector<double> kept;
    std::vector<int> kept_switches;
    for (std::size_t c = 0; c < m && m >= 2; ++c) {
      if (Gap(jumps_, c, 1) >= kMinJumpGap && Gap(jumps_, c, -1) >= kMinJumpGap) {
        kept.push_back(jumps_[c]);
        kept_switches.push_back(switch_of_[c]);
      }
    }
    if (m >= 2) {
      jumps_ = std::move(kept);
      switch_of_ = std::move(kept_switches);
    }
  }

  // The jump of the rate q' = B q + f at the tabulated jump c, [B] q + [f] (Eq. P7).
  Eigen::VectorXd RateJump(Eigen::Index c, const Eigen::VectorXd& q) const {
    const Eigen::Map<const Eigen::MatrixXd> dB(jump_values_.col(c).data(), n_, n_);
    return dB * q + jump_values_.col(c).tail(n_);
  }

  // The distance from jump c to the next one on `side` (+1 after, -1 before), cyclic.
  static double Gap(const std::vector<double>& psi, std::size_t c, int side) {
    const std::size_t m = psi.size();
    if (m < 2) return 2.0 * kPi;
    const std::size_t other = side > 0 ? (c + 1) % m : (c + m - 1) % m;
    const double d = side * (psi[other] - psi[c]);
    return d > 0.0 ? d : d + 2.0 * kPi;
  }

  void SwitchesAt(double psi, Eigen::VectorXd* s) {
    if (!about_.empty()) about_.Evaluate(psi, &q_, &qdot_);
    system_.Switches(psi, q_, qdot_, s);
  }

  // One-sided evaluations of a jump at psi_c are at psi_c +- kJumpSide and, for the slopes,
  // kSlopeStep further; the jump is located to kJumpTolerance.
  static constexpr double kJumpSide = 1e-8, kSlopeStep = 1e-5, kJumpTolerance = 1e-12,
                          kMinJumpGap = 1e-6, kKinkMatch = 1e-3, kMaxSlopeRatio = 100.0;
  // Eq. (P8): the steps of the differences for ds/dpsi and ds/dq, ds/dq', and the
  // smallest |ds/dpsi| (relative) of a crossing that gets a state map.
  static constexpr double kRateStep = 1e-6, kGradientStep = 1e-7, kGrazing = 1e-6;

  const PeriodicSystem& system_;
  const PeriodicInterpolant& about_;
  int n_;
  std::vector<double> jumps_;
  std::vector<int> switch_of_;  // the switching function that changes sign at each jump
  bool unresolved_ = false;
  long sign_changes_ = 0;  // counted with max_jumps > 0
  long evaluations_ = 0;
  Eigen::VectorXd q_, qdot_, F_, rhs_;
  Eigen::MatrixXd dFdq_, dFdqdot_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  PeriodicInterpolant table_;
  Eigen::MatrixXd jump_values_;    // the jumps of [vec(B); f] at jumps_ (samples > 0)
  Eigen::MatrixXd slope_values_;   // and of their psi-derivatives
  Eigen::MatrixXd before_values_;  // [vec(B); f] just before each jump
  Eigen::VectorXd entries_;
  Eigen::MatrixXd B_;  // work of EvaluateMany with samples = 0
  Eigen::VectorXd f_;
};

// max_psi |a - b|_inf / (max_psi |a|_inf + floor), over a's samples (b = 0 if empty).
double RelativeChange(const PeriodicInterpolant& a, const PeriodicInterpolant& b, double floor) {
  double diff = 0.0, size = 0.0;
  const Eigen::MatrixXd& x = a.sample_matrix();
  Eigen::MatrixXd xb;  // b at a's sample azimuths, in one product
  if (!b.empty()) b.EvaluateMany(PeriodicInterpolant::Azimuths(a.samples()), &xb);
  for (int i = 0; i < a.samples(); ++i) {
    size = std::max(size, x.col(i).lpNorm<Eigen::Infinity>());
    diff = std::max(diff, b.empty() ? x.col(i).lpNorm<Eigen::Infinity>()
                                    : (x.col(i) - xb.col(i)).lpNorm<Eigen::Infinity>());
  }
  return diff / (size + floor);
}

// The largest change of the trusted exponents of `fine` against their nearest in
// `coarse` (branch-free distance, as ExponentChange).
double TrustedExponentChange(const std::vector<FloquetExponent>& fine,
                             const std::vector<FloquetExponent>& coarse) {
  double worst = 0.0;
  for (const FloquetExponent& a : fine) {
    if (!a.trusted) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const FloquetExponent& b : coarse)
      if (a.multiplier != 0.0 && b.multiplier != 0.0)
        nearest = std::min(nearest, std::abs(std::log(a.multiplier / b.multiplier)) / (2.0 * kPi));
    worst = std::max(worst, nearest);
  }
  return worst;
}

// Eq. (16) determines q(0) unless a multiplier of Phi(2 pi) is 1 (docs/solvers.md,
// "Is I - Phi singular?"). Judged on the multipliers: exponents known to `accuracy` per
// rev place each multiplier within 2 pi |Lambda| accuracy, so one within 100 times that
// of 1 (at most 1e-2) is 1 as far as Phi can tell. Not on the smallest singular value of
// I - Phi: a change of the coordinates' scales (Phi -> D^-1 Phi D, D diagonal) keeps the
// multipliers and moves it at will; in nodal coordinates (slopes beside the rates of
// 800/rev modes) it is 6e-6 with every multiplier 0.1 or more from 1. Returns a failure
// with the multiplier nearest 1, or nothing.
std::optional<SolverSummary> SingularityOfEq16(const FloquetResult& floquet, double accuracy,
                                               const char* accuracy_name) {
  const double floor = std::min(100.0 * 2.0 * kPi * accuracy, 1e-2);
  const FloquetExponent* nearest = nullptr;
  for (const FloquetExponent& e : floquet.exponents)
    if (!nearest || std::abs(1.0 - e.multiplier) < std::abs(1.0 - nearest->multiplier))
      nearest = &e;
  if (nearest && std::abs(1.0 - nearest->multiplier) > floor) return std::nullopt;
  const int n = static_cast<int>(floquet.transition.rows());
  const double sigma_min =
      Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd::Identity(n, n) - floquet.transition)
          .singularValues()(n - 1);
  SolverSummary singular;
  singular.SetFailed(
      TerminationReason::kSingularMatrix,
      fmt::format(
          "I - Phi(2 pi) is singular: the multiplier {:.6g}{:+.6g}i (exponent {:.3g}{:+.3g}i "
          "per rev) is within {:.3g} of 1, <= {:.3g} (100 x 2 pi x the {} {:.3g}); "
          "smallest singular value of I - Phi {:.3g}: the linearized system has no "
          "isolated periodic solution",
          nearest ? nearest->multiplier.real() : 1.0, nearest ? nearest->multiplier.imag() : 0.0,
          nearest ? nearest->zeta : 0.0, nearest ? nearest->omega : 0.0,
          nearest ? std::abs(1.0 - nearest->multiplier) : 0.0, floor, accuracy_name, accuracy,
          sigma_min));
  return singular;
}

// One linear periodic problem q' = B q + f solved from K propagators: Phi(2 pi) and its
// exponents, q(0) from Eq. (16) and q at the K + 1 interval ends.
struct PropagatorSolution {
  SolverSummary status;  // converged: q computed
  FloquetResult floquet;
  Eigen::MatrixXd q;          // column k: q(2 pi k / K), k = 0..K
  std::vector<double> kinks;  // where each saltation's jump has moved q's kink (Eq. P8)
};

// The largest move of a kink by Eq. (P8) taken as it is (rad); a larger one stays put.
constexpr double kMaxKinkMove = 0.05;

// On K equal intervals, each split at the azimuths `breaks`, with the state maps
// `saltations` (Eq. P8) in the response's march; q is returned at the K + 1 equal ends.
PropagatorSolution SolveByPropagators(const LinearSamples& Bf, int n, int intervals,
                                      const std::vector<double>& breaks, double accuracy,
                                      const std::vector<Saltation>& saltations) {
  PropagatorSolution out;
  const std::vector<double> ends = IntervalEnds(intervals, breaks);
  Propagators p = ComputePropagators(Bf, n, ends, true);
  out.floquet.rhs_evaluations = 2L * p.intervals();
  out.floquet.steps = p.intervals();
  out.floquet.transition = p.Monodromy();
  if (!out.floquet.transition.allFinite()) {
    out.floquet.SetFailed(TerminationReason::kNonFinite,
                          "Floquet (propagators): the transition matrix is not finite");
    out.status = out.floquet;
    return out;
  }
  out.floquet.exponents = CharacteristicExponents(out.floquet.transition);
  if (static_cast<int>(out.floquet.exponents.size()) != n) {
    out.floquet.SetFailed(
        TerminationReason::kEigensolverFailure,
        "Floquet (propagators): the eigen-decomposition of the transition matrix failed");
    out.status = out.floquet;
    return out;
  }
  out.floquet.SetConverged("");
  // The exponents are those of B^k; the response's Newton step also moves F's jumps with
  // q (Eq. P8): each state map follows the interval that ends at its jump.
  std::vector<std::size_t> mapped;  // the end of each saltation
  for (const Saltation& m : saltations) {
    if (m.gradient.size() == 0) {
      mapped.push_back(0);
      continue;
    }
    const double at = m.psi - 2.0 * kPi * std::floor(m.psi / (2.0 * kPi));
    auto it = std::lower_bound(ends.begin(), ends.end(), at);
    std::size_t e = static_cast<std::size_t>(it - ends.begin());
    if (e > 0 && (e == ends.size() || at - ends[e - 1] < ends[e] - at)) --e;
    if (e == 0) e = ends.size() - 1;  // psi = 0 is the end of the period
    const Eigen::MatrixXd S = Eigen::MatrixXd::Identity(n, n) + m.rate * m.gradient.transpose();
    p.E[e - 1] = (S * p.E[e - 1]).eval();
    p.g[e - 1] = S * p.g[e - 1] - m.rate * m.gradient.dot(m.about);
    mapped.push_back(e);
  }
  // qbar(2 pi) from qbar(0) = 0 (Eq. P4), then Eq. (16).
  const Eigen::VectorXd qbar = p.March(Eigen::VectorXd::Zero(n)).rightCols<1>();
  if (auto singular = SingularityOfEq16(out.floquet, accuracy, "propagator accuracy")) {
    out.status = *singular;
    return out;
  }
  const Eigen::MatrixXd I_minus_phi =
      Eigen::MatrixXd::Identity(n, n) -
      (saltations.empty() ? out.floquet.transition : p.Monodromy());  // cheap to redo
  Eigen::MatrixXd q = p.March(Eigen::PartialPivLU<Eigen::MatrixXd>(I_minus_phi).solve(qbar));
  // q's kink moves by -gradient . (q(psi-) - about), from q(psi+) (Eq. P8).
  for (std::size_t c = 0; c < saltations.size(); ++c) {
    const Saltation& m = saltations[c];
    if (m.gradient.size() == 0) {
      out.kinks.push_back(m.psi);
      continue;
    }
    const double a = m.gradient.dot(q.col(static_cast<Eigen::Index>(mapped[c])) - m.about) /
                     (1.0 + m.gradient.dot(m.rate));
    out.kinks.push_back(std::isfinite(a) && std::abs(a) < kMaxKinkMove ? m.psi - a : m.psi);
  }
  // The equal ends among `ends` (IntervalEnds keeps their values exactly).
  if (static_cast<int>(ends.size()) == intervals + 1) {
    out.q = std::move(q);
  } else {
    out.q.resize(n, intervals + 1);
    std::size_t i = 0;
    for (int k = 0; k <= intervals; ++k) {
      const double node = k == intervals ? 2.0 * kPi : 2.0 * kPi * k / intervals;
      while (i < ends.size() && ends[i] != node) ++i;
      ROTORAERO_ASSERT(i < ends.size());
      out.q.col(k) = q.col(static_cast<Eigen::Index>(i));
    }
  }
  out.status.SetConverged("");
  return out;
}

}  // namespace

QuasilinearizationReport SolvePeriodicResponse(const PeriodicSystem& system,
                                               const QuasilinearizationOptions& options,
                                               const PeriodicInterpolant* initial) {
  options.Validate();
  const int n = system.size();
  ROTORAERO_ASSERT(n > 0);
  QuasilinearizationReport report;
  PeriodicInterpolant current;  // q^k; empty means q^0 = 0 (rigid blade)
  if (initial && !initial->empty()) {
    if (initial->dimension() != n) {
      throw UsageError(
          fmt::format("SolvePeriodicResponse: the initial response must have {} states", n));
    }
    current = *initial;
  }
  OdeOptions ode = options.ode;
  ode.record_trajectory = false;
  int table_samples = options.samples;  // N, raised to jump_samples at the first iteration
  int stored = table_samples > 0 ? table_samples : options.response_samples;
  std::vector<double> output_psi = PeriodicInterpolant::Azimuths(stored);
  FloquetOptions floquet_options;
  floquet_options.ode = ode;
  floquet_options.algorithm = options.floquet;
  const double period = 2.0 * kPi;
  int intervals = options.intervals;  // propagator method; 0: chosen at the first iteration
  bool plain = false;                 // this iteration on the plain table (plain_start)
  int plain_iterations = 0, full_iterations = 0;
  std::string start_note;  // why a plain-table start was abandoned, for the message

  for (int k = 0; k < options.max_iterations; ++k) {
    const auto start = std::chrono::steady_clock::now();
    QuasilinearizationIteration it;
    it.iteration = k;
    it.response_change = std::numeric_limits<double>::quiet_NaN();
    it.exponent_change = std::numeric_limits<double>::infinity();
    // The jumps are located for the propagators only: CVODE would step through them by
    // rejected steps (docs/solvers.md Eq. P6).
    const bool jumps = options.locate_jumps && options.method == SolutionMethod::kPropagator;
    if (k == 0 && jumps && table_samples > 0 &&
        !Linearization(system, current, 0, stored).jumps().empty()) {
      plain = options.plain_start > 0.0 && current.empty();
      if (options.jump_samples > table_samples) {
        table_samples = stored = options.jump_samples;
        output_psi = PeriodicInterpolant::Azimuths(stored);
      }
    }
    it.plain_start = plain;
    const int table = plain ? options.samples : table_samples, kept = plain ? table : stored;
    Linearization linear(system, current, table, jumps && !plain ? kept : 0,
                         options.unresolved_jumps_fail && table > 0 ? kept : 0);
    // Ends the iteration; `failed`, if given, ends the solve with its reason.
    auto finish = [&](const SolverSummary* failed = nullptr, const std::string& context = "") {
      it.model_evaluations = linear.evaluations();
      it.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      report.history.push_back(it);
      if (t_observer) t_observer(report.history.back());
      if (failed) {
        report.SetFrom(*failed, fmt::format("iteration {}: {}", k, context));
        report.message += start_note;
      }
    };
    if (linear.unresolved()) {  // never on the plain table: it locates no jumps
      SolverSummary diverged;
      diverged.SetFailed(
          TerminationReason::kDiverged,
          fmt::format("the switching functions change sign {} times along q^k, more than the "
                      "{} table samples: the iteration diverges",
                      linear.sign_changes(), kept));
      finish(&diverged);
      return report;
    }

    FloquetResult floquet;
    Eigen::MatrixXd samples(n, kept);
    std::vector<double> kinks;  // Eq. (P8): where the response's kinks moved
    if (options.method == SolutionMethod::kPropagator) {
      const LinearSamples Bf = [&](const std::vector<double>& psi, Eigen::MatrixXd* entries) {
        linear.EvaluateMany(psi, entries);
      };
      const std::vector<Saltation> saltations =
          options.move_jumps ? linear.Saltations() : std::vector<Saltation>{};
      auto solve = [&](int K) {
        PropagatorSolution s =
            SolveByPropagators(Bf, n, K, linear.jumps(), options.propagator_accuracy, saltations);
        it.steps += s.floquet.steps;
        it.function_evaluations += s.floquet.rhs_evaluations;
        return s;
      };
      PropagatorSolution solution;
      if (plain) {
        solution = solve(kept);
        it.intervals = kept;
      } else if (intervals > 0) {
        solution = solve(intervals);
      } else {
        // Step doubling at the first iteration (docs/solvers.md, "Number of intervals"):
        // fourth order, so the error of the finer solution is about 1/15 of the change.
        int K = stored;
        // At kMaxPropagatorIntervals the finest solution is used as it is.
        solution = solve(K);
        while (solution.status.converged() && K < kMaxPropagatorIntervals) {
          const PropagatorSolution coarse = std::move(solution);
          solution = solve(2 * K);
          K *= 2;
          if (!solution.status.converged()) break;
          const double dq = (solution.q.col(0) - coarse.q.col(0)).lpNorm<Eigen::Infinity>() /
                            (solution.q.col(0).lpNorm<Eigen::Infinity>() + options.ode.tolerance);
          const double de =
              TrustedExponentChange(solution.floquet.exponents, coarse.floquet.exponents);
          if (std::max(dq, de) / 15.0 <= options.propagator_accuracy) break;
        }
        intervals = K;
      }
      if (!plain) it.intervals = intervals;
      floquet = std::move(solution.floquet);
      if (!solution.status.converged() && plain) {
        // A failed plain-table iteration abandons the start: the solve begins again from
        // the rigid blade on the full table (the failed iteration stays in the history).
        start_note = fmt::format(
            "; the plain-table start failed at iteration {} ({}), so the solve began again "
            "from the rigid blade",
            k, solution.status.message);
        finish();
        plain = false;
        current = PeriodicInterpolant();
        continue;
      }
      if (!solution.status.converged()) {
        finish(&solution.status);
        return report;
      }
      it.exponents = floquet.exponents;
      const int every = it.intervals / kept;
      for (int j = 0; j < kept; ++j) samples.col(j) = solution.q.col(j * every);
      kinks = std::move(solution.kinks);
    } else {
      // Phi^k(2 pi) of Eq. (9), Eqs. (10)-(14).
      Eigen::VectorXd f_unused;
      floquet = ComputeFloquet(
          [&](double psi, Eigen::MatrixXd* B) { linear.Evaluate(psi, B, &f_unused); }, n,
          floquet_options);
      it.function_evaluations += floquet.rhs_evaluations;
      it.steps += floquet.steps;
      if (!floquet.converged()) {
        finish(&floquet);
        return report;
      }
      it.exponents = floquet.exponents;

      // Eq. (6): q' = B^k q + f^k.
      Eigen::MatrixXd B(n, n);
      Eigen::VectorXd f(n);
      OdeRhs rhs = [&](double psi, const Eigen::Ref<const Eigen::VectorXd>& q,
                       Eigen::Ref<Eigen::VectorXd> qdot) {
        linear.Evaluate(psi, &B, &f);
        qdot.noalias() = B * q;
        qdot += f;
      };
      // qbar^k: Eq. (6) from qbar(0) = 0.
      const OdeResult qbar = Integrate(rhs, 0.0, period, Eigen::VectorXd::Zero(n), {}, ode);
      it.function_evaluations += qbar.summary.rhs_evaluations;
      it.steps += qbar.summary.steps;
      if (!qbar.summary.converged()) {
        finish(&qbar.summary, "particular solution: ");
        return report;
      }
      // Eq. (16): [I - Phi^k(2 pi)] q^{k+1}(0) = qbar^k(2 pi). Phi carries an integration
      // error of ~10-100 e_R: a multiplier that near 1 leaves q^{k+1}(0) undetermined.
      if (auto singular =
              SingularityOfEq16(floquet, options.ode.tolerance, "integration tolerance")) {
        finish(&*singular);
        return report;
      }
      const Eigen::MatrixXd I_minus_phi = Eigen::MatrixXd::Identity(n, n) - floquet.transition;
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(I_minus_phi);
      const Eigen::VectorXd q0 = lu.solve(qbar.x_final);
      // q^{k+1}(psi): Eq. (6) from q^{k+1}(0), stored (dense output at equally spaced
      // azimuths) for the next linearization.
      OdeResult next = Integrate(rhs, 0.0, period, q0, output_psi, ode);
      it.function_evaluations += next.summary.rhs_evaluations;
      it.steps += next.summary.steps;
      if (!next.summary.converged()) {
        finish(&next.summary, "periodic response: ");
        return report;
      }

      for (int j = 0; j < stored; ++j) samples.col(j) = next.x[j];
    }
    PeriodicInterpolant response = linear.Response(samples, kinks.empty() ? nullptr : &kinks);
    it.response_change = RelativeChange(response, current, options.ode.tolerance);
    if (!report.history.empty()) {
      it.exponent_change = ExponentChange(floquet.exponents, report.history.back().exponents);
    }
    report.floquet = std::move(floquet);
    report.response = std::move(response);
    if (!plain) ++full_iterations;
    bool converged =
        !plain && it.response_change < options.tolerance &&
        (options.response_only || (full_iterations >= 2 && it.exponent_change < options.tolerance));
    // Predictive stop (docs/solvers.md, "Stopping test"): skip the confirming iteration
    // when the next changes predicted from the quadratic convergence are far below the
    // tolerance.
    std::string predicted;
    if (!converged && options.predictive_stop && full_iterations >= 3) {
      const QuasilinearizationIteration& prev = report.history.back();
      const double d = it.response_change, d_prev = prev.response_change;
      // Newton: d_{k+1} ~ d_k^2 / d_{k-1}; the exponents of the next linearization move
      // with the response: e_{k+1} ~ (e_k / d_{k-1}) d_k.
      const double next_d = d * d / d_prev;
      const double next_e = it.exponent_change / d_prev * d;
      const double margin = 0.1 * options.tolerance;
      if (d < options.tolerance && d < d_prev && std::isfinite(it.exponent_change) &&
          next_d < margin && next_e < margin) {
        converged = true;
        predicted = fmt::format(", predicted next changes {:.2g} and {:.2g}", next_d, next_e);
      }
    }
    // The B the last Floquet analysis saw, about q^k (samples = 0: kLinearizationSamples
    // more model evaluations, counted in this iteration); `linear` refers to `current`, so
    // this comes before `current` moves on to q^{k+1}.
    if (converged || k + 1 == options.max_iterations)
      report.linearization = linear.Table(QuasilinearizationReport::kLinearizationSamples);
    current = report.response;
    if (plain && (it.response_change < options.plain_start ||
                  ++plain_iterations >= QuasilinearizationOptions::kMaxPlainStartIterations))
      plain = false;
    finish();
    if (converged) {
      report.SetConverged(fmt::format(
          "converged in {} iterations: response change {:.3g}, exponent change {:.3g}{} "
          "(tolerance {:.3g}){}",
          k + 1, it.response_change, it.exponent_change, predicted, options.tolerance, start_note));
      return report;
    }
  }
  const auto& last = report.history.back();
  std::string text = fmt::format(
      "not converged in {} iterations: response change {:.3g}, exponent change {:.3g} "
      "(tolerance {:.3g})",
      options.max_iterations, last.response_change, last.exponent_change, options.tolerance);
  text += start_note;
  if (options.max_iterations > 1 && last.response_change < 100.0 * options.ode.tolerance &&
      last.exponent_change < 100.0 * options.ode.tolerance) {
    text += fmt::format(
        "; the changes are near the integration tolerance e_R = {:.3g}: tighten "
        "solution.tolerance or loosen solution.ql_tolerance",
        options.ode.tolerance);
  }
  report.SetNotConverged(TerminationReason::kIterationLimit, std::move(text));
  return report;
}

Eigen::VectorXd QuasilinearizationReport::q(double psi) const {
  if (response.empty()) return {};
  Eigen::VectorXd x;
  response.Evaluate(psi, &x, nullptr);
  return x;
}

Eigen::VectorXd QuasilinearizationReport::qdot(double psi) const {
  if (response.empty()) return {};
  Eigen::VectorXd xdot;
  response.Evaluate(psi, nullptr, &xdot);
  return xdot;
}

long QuasilinearizationReport::function_evaluations() const {
  long total = 0;
  for (const auto& it : history) total += it.function_evaluations;
  return total;
}

long QuasilinearizationReport::model_evaluations() const {
  long total = 0;
  for (const auto& it : history) total += it.model_evaluations;
  return total;
}

std::string QuasilinearizationReport::FullReport() const {
  std::string s =
      fmt::format("{:>4} {:>12} {:>12} {:>10} {:>10} {:>9} {:>12}\n", "iter", "d response",
                  "d exponent", "f evals", "model", "seconds", "max zeta");
  for (const auto& it : history) {
    double max_zeta = -std::numeric_limits<double>::infinity();
    for (const auto& e : it.exponents) max_zeta = std::max(max_zeta, e.zeta);
    s += fmt::format("{:>4} {:>12.4e} {:>12.4e} {:>10} {:>10} {:>9.4f} {:>12.6f}\n", it.iteration,
                     it.response_change, it.exponent_change, it.function_evaluations,
                     it.model_evaluations, it.seconds, max_zeta);
  }
  return s + BriefReport() + "\n";
}

}  // namespace rotoraero
