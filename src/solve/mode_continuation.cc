#include "solve/mode_continuation.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <tuple>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/constants.h"
#include "solve/propagator.h"

namespace rotoraero {

namespace {

using Complex = std::complex<double>;

constexpr double kMacWeight = 0.1;       // eigenvector term of the matching cost
constexpr double kLongStepMargin = 0.8;  // of the limits, for the retry of a long step

// One eigenvalue followed along the homotopy.
struct Track {
  Complex eta;    // exponent with its branch (per rev), continuous along the path
  Complex value;  // current eigenvalue: eta in step 2, the multiplier in step 3
  Eigen::VectorXcd vector;
  int label = -1;     // reference index, -1: unlabelled
  std::string close;  // a close approach to a track of another label, if any
};

struct Spectrum {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;
};

template <class M>
Spectrum DecomposeAs(const Eigen::MatrixXd& A) {
  Eigen::EigenSolver<M> solver(A, true);
  Spectrum e{solver.eigenvalues(), solver.eigenvectors()};
  for (int j = 0; j < e.vectors.cols(); ++j) e.vectors.col(j).normalize();
  return e;
}

// Two states (the rigid flap) with a fixed-size solver: no allocation in it.
Spectrum Decompose(const Eigen::MatrixXd& A) {
  return A.rows() == 2 ? DecomposeAs<Eigen::Matrix2d>(A) : DecomposeAs<Eigen::MatrixXd>(A);
}

// Distance of two eigenvalues: plain (step 2) or of their logarithms (multipliers).
double Distance(Complex a, Complex b, bool multiplier) {
  if (!multiplier) return std::abs(a - b);
  if (a == 0.0 || b == 0.0) return std::numeric_limits<double>::infinity();
  return std::abs(std::log(b / a)) / (2.0 * kPi);
}

// Greedy matching of tracks (rows) to new eigenvalues (columns) by cost; `ratio` is the
// largest cost / nearest rival cost over the matches, the rivals being the tracks and
// columns of another label (a conjugate or locked partner is no rival).
struct Matching {
  std::vector<int> column;  // of each track
  double ratio = 0.0;
  double motion = 0.0;         // largest distance of a track to its match
  int worst = -1, rival = -1;  // tracks of the worst ratio
};

Matching Match(const std::vector<Track>& tracks, const Spectrum& next, bool multiplier) {
  const int n = static_cast<int>(tracks.size());
  Eigen::MatrixXd cost(n, n);
  std::vector<std::tuple<double, int, int>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      cost(i, j) = Distance(tracks[i].value, next.values[j], multiplier) +
                   kMacWeight * (1.0 - Mac(tracks[i].vector, next.vectors.col(j)));
      // A NaN would break the strict weak ordering of the sort below.
      if (!std::isfinite(cost(i, j))) cost(i, j) = std::numeric_limits<double>::infinity();
      pairs.emplace_back(cost(i, j), i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  Matching m;
  m.column.assign(n, -1);
  std::vector<bool> taken(n, false);
  for (const auto& [c, i, j] : pairs) {
    if (m.column[i] >= 0 || taken[j]) continue;
    m.column[i] = j;
    taken[j] = true;
  }
  std::vector<int> owner(n);
  for (int i = 0; i < n; ++i) {
    owner[m.column[i]] = i;
    m.motion = std::max(m.motion, Distance(tracks[i].value, next.values[m.column[i]], multiplier));
  }
  for (int i = 0; i < n; ++i) {
    const int j = m.column[i];
    for (int k = 0; k < n; ++k) {
      if (k == j || tracks[owner[k]].label == tracks[i].label) continue;
      // Track i could take column k, or track owner[k] could take column j.
      for (const auto& [rival, c] :
           {std::pair{owner[k], cost(i, k)}, std::pair{owner[k], cost(owner[k], j)}}) {
        const double r = c > 0.0 ? cost(i, j) / c : std::numeric_limits<double>::infinity();
        if (r > m.ratio) {
          m.ratio = r;
          m.worst = i;
          m.rival = rival;
        }
      }
    }
  }
  return m;
}

// Follows the eigenvalues of matrix(t), t: 0 -> 1, from `tracks` (those of matrix(0)),
// with steps up to max_step (ContinuationOptions); counts accepted steps and tries.
template <class MatrixAt>
void Continue(const MatrixAt& matrix, bool multiplier, const char* path,
              const ModeReference& reference, const ContinuationOptions& o, double max_step,
              std::vector<Track>* tracks, int* steps, int* tries) {
  double t = 0.0, dt = max_step;
  while (t < 1.0) {
    const double t1 = std::min(1.0, t + dt);
    const Spectrum next = Decompose(matrix(t1));
    ++*tries;
    const Matching m = Match(*tracks, next, multiplier);
    const bool long_step = t1 - t > o.initial_step * (1.0 + 1e-12);
    if (long_step && (m.ratio > o.separation || m.motion > o.max_motion)) {
      // Halve until both would pass with a margin if they scaled with the step, but not
      // below initial_step (one monodromy per try: fewer wasted tries).
      const double excess =
          std::max(m.ratio / o.separation, m.motion / o.max_motion) / kLongStepMargin;
      double h = t1 - t;
      do h *= 0.5;
      while (h > o.initial_step * (1.0 + 1e-12) && excess * h / (t1 - t) > 1.0);
      dt = h;
      continue;
    }
    if (m.ratio > o.separation && dt > o.min_step) {
      dt *= 0.5;
      continue;
    }
    if (m.ratio > o.separation && m.worst >= 0) {
      Track& a = (*tracks)[m.worst];
      Track& b = (*tracks)[m.rival];
      auto name = [&](int l) {
        return l >= 0 ? "'" + reference.labels[l] + "'" : "an unlabelled exponent";
      };
      const std::string where = fmt::format("{} at {:.3f}", path, t1);
      if (a.close.empty()) a.close = fmt::format("passes close to {} ({})", name(b.label), where);
      if (b.close.empty()) b.close = fmt::format("passes close to {} ({})", name(a.label), where);
    }
    for (size_t i = 0; i < tracks->size(); ++i) {
      Track& tr = (*tracks)[i];
      const Complex v = next.values[m.column[i]];
      tr.eta = multiplier ? tr.eta + std::log(v / tr.value) / (2.0 * kPi) : v;
      tr.value = v;
      tr.vector = next.vectors.col(m.column[i]);
    }
    t = t1;
    ++*steps;
    if (m.ratio < 0.25 * o.separation) dt = std::min(2.0 * dt, max_step);
  }
}

// The labelled tracks of A0: labels by participation x subspace share (greedy: the
// start modes are clean, participations near 0 or 1), conjugates share them.
std::vector<Track> StartTracks(const Eigen::MatrixXd& A0, const ModeReference& reference,
                               const ContinuationOptions& o) {
  const Spectrum e = Decompose(A0);
  const int n = static_cast<int>(e.values.size());
  const int m = static_cast<int>(reference.projection.cols());
  const int refs = static_cast<int>(reference.labels.size());
  std::vector<Track> tracks(n);
  ModeIdentificationOptions mo;
  mo.use_velocity = false;
  std::vector<std::tuple<double, int, int>> pairs;  // (-score, track, reference)
  for (int i = 0; i < n; ++i) {
    tracks[i] = {e.values[i], e.values[i], e.vectors.col(i), -1, ""};
    if (e.values[i].imag() < 0.0) continue;
    const Eigen::VectorXcd y = e.vectors.col(i).head(m);
    double share = 1.0;
    if (reference.shapes.size() > 0 && y.squaredNorm() > 0.0) {
      const Eigen::VectorXcd a = reference.projection.cast<Complex>() * y;
      share = std::min(1.0, (reference.shapes.cast<Complex>() * a).squaredNorm() / y.squaredNorm());
    }
    const Eigen::VectorXd p = Participations(e.vectors.col(i), reference, mo);
    for (int r = 0; r < refs && p.size() == refs; ++r)
      if (p[r] * share >= o.label_threshold) pairs.emplace_back(-p[r] * share, i, r);
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used(refs, false);
  for (const auto& [s, i, r] : pairs) {
    if (tracks[i].label >= 0 || used[r]) continue;
    tracks[i].label = r;
    used[r] = true;
  }
  for (int i = 0; i < n; ++i) {  // the conjugate takes its partner's label
    if (e.values[i].imag() >= 0.0) continue;
    int best = -1;
    for (int j = 0; j < n; ++j)
      if (e.values[j].imag() >= 0.0 &&
          (best < 0 || std::abs(e.values[j] - std::conj(e.values[i])) <
                           std::abs(e.values[best] - std::conj(e.values[i]))))
        best = j;
    if (best >= 0) tracks[i].label = tracks[best].label;
  }
  return tracks;
}

// Step 3's propagators: fourth-order Magnus on K intervals with two Gauss points each
// (solve/propagator.h, docs/solvers.md Eq. P1), for B0 + s (B(psi) - B0).
class Monodromy {
 public:
  Monodromy(const PeriodicInterpolant& B, const Eigen::MatrixXd& B0, int n, int* computed)
      : n_(n), k_(B.samples()), h_(2.0 * kPi / k_), computed_(computed) {
    std::vector<double> psi(2 * k_);
    for (int k = 0; k < k_; ++k) GaussPoints(k, k_, &psi[2 * k], &psi[2 * k + 1]);
    B.EvaluateMany(psi, &d_);
    b0_ = Eigen::Map<const Eigen::VectorXd>(B0.data(), n_ * n_);
    d_.colwise() -= b0_;
  }
  int intervals() const { return k_; }
  // exp(Omega_k) at s, k = 0..K-1 (those of s = 1 are kept: the continuation ends there,
  // and the periodic eigenvectors need them again).
  const rotoraero::Propagators& Propagators(double s) const {
    rotoraero::Propagators& e = s == 1.0 ? one_ : e_;
    if (e.E.empty() || (s != 1.0 && s != s_)) {
      a_ = s * d_;
      a_.colwise() += b0_;
      MagnusPropagators(a_, n_, h_, &e);
      if (s != 1.0) s_ = s;
      ++*computed_;
    }
    return e;
  }
  Eigen::MatrixXd operator()(double s) const { return Propagators(s).Monodromy(); }

 private:
  int n_, k_;
  double h_;
  Eigen::VectorXd b0_;  // vec(B0)
  Eigen::MatrixXd d_;   // column j: vec(B(psi_j) - B0) at the Gauss points
  int* computed_;       // sets of propagators computed
  mutable double s_ = 0.0;
  mutable Eigen::MatrixXd a_;  // work: vec(B0 + s (B - B0))
  mutable rotoraero::Propagators e_, one_;
};

// Two pairs that lock at the same j/2 per rev give four real multipliers, and the two
// that unlock again may have been followed from different pairs: a complex pair whose
// members carry labels A and B, and real multipliers labelled A and B. The complex pair
// keeps the label A of its reported member, the real multipliers of that lock are B's,
// and all are flagged.
void ExchangeThroughLocks(const std::vector<FloquetExponent>& exponents,
                          const std::vector<Track>& tracks, const std::vector<int>& track_of,
                          const ModeReference& reference, std::vector<IdentifiedMode>* modes) {
  const int n = static_cast<int>(exponents.size());
  for (IdentifiedMode& c : *modes) {
    if (c.is_real || c.reference < 0) continue;
    const Complex conj = std::conj(exponents[c.exponent].multiplier);
    int jc = -1;
    for (int j = 0; j < n; ++j)
      if (exponents[j].multiplier.imag() < 0.0 &&
          (jc < 0 ||
           std::abs(exponents[j].multiplier - conj) < std::abs(exponents[jc].multiplier - conj)))
        jc = j;
    if (jc < 0) continue;
    const int other = tracks[track_of[jc]].label;
    if (other < 0 || other == c.reference) continue;
    const std::string a = reference.labels[c.reference], b = reference.labels[other];
    const std::string why =
        fmt::format("two pairs ('{}', '{}') lock at the same frequency and exchange members", a, b);
    for (IdentifiedMode& r : *modes) {
      if (!r.is_real || r.reference != c.reference) continue;
      r.reference = other;
      r.label = b;
      r.type = reference.types.empty() ? "" : reference.types[other];
      r.participation = r.participations.size() ? r.participations[other] : 0.0;
    }
    for (IdentifiedMode& r : *modes) {
      if (&r != &c && !(r.is_real && r.reference == other)) continue;
      r.ambiguous = true;
      r.note += (r.note.empty() ? "" : "; ") + why + fmt::format(": the complex pair is '{}'", a);
    }
  }
}

}  // namespace

Eigen::MatrixXd ContinuationStart(const ModeReference& reference, int n) {
  if (reference.start.rows() == n && reference.start.cols() == n) return reference.start;
  const int refs = static_cast<int>(reference.labels.size());
  const int m = static_cast<int>(reference.projection.cols());
  if (refs == 0 || refs != m || n != 2 * m || reference.projection.rows() != m) return {};
  // Modal coordinates, a = P y: undamped oscillators a'' = -w_r^2 a_r.
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(reference.projection);
  if (!lu.isInvertible()) return {};
  Eigen::VectorXd w2(m);
  for (int r = 0; r < m; ++r) w2[r] = reference.frequencies[r] * reference.frequencies[r];
  Eigen::MatrixXd A0 = Eigen::MatrixXd::Zero(n, n);
  A0.topRightCorner(m, m).setIdentity();
  A0.bottomLeftCorner(m, m) = -lu.solve(w2.asDiagonal() * reference.projection);
  return A0;
}

Eigen::VectorXd HarmonicEnergy(const Eigen::MatrixXcd& p, double omega_principal, bool is_real) {
  const int K = static_cast<int>(p.cols());
  const int lo = -K / 2 + 1;
  // c_k = 1/K sum_j exp(-2 pi i k j / K) p_j for all k at once: C = p W (W per thread,
  // for the last K).
  // A few rows (the rigid flap: 2): C^T = W^T p^T a matrix-vector product per row, which
  // does not pack W as the matrix product does.
  thread_local Eigen::MatrixXcd W, Wt;
  if (W.rows() != K) {
    const SampleAngles& angles = SampleAnglesOf(K);
    W.resize(K, K);
    for (int idx = 0; idx < K; ++idx)
      for (int j = 0; j < K; ++j) {
        const int m = static_cast<int>(((static_cast<long>(lo + idx) * j) % K + K) % K);
        W(j, idx) = Complex(angles.cos[m] / K, -angles.sin[m] / K);
      }
    Wt = W.transpose();
  }
  constexpr Eigen::Index kFewRows = 4;
  Eigen::VectorXd energy(K);
  if (p.rows() <= kFewRows) {
    energy.setZero();
    for (Eigen::Index r = 0; r < p.rows(); ++r)
      energy.noalias() += (Wt * p.row(r).transpose()).cwiseAbs2();
  } else {
    energy.noalias() = (p * W).colwise().squaredNorm().transpose();
  }
  if (is_real) {
    const int mirror_shift = static_cast<int>(std::lround(2.0 * omega_principal));
    Eigen::VectorXd merged = Eigen::VectorXd::Zero(K);
    for (int idx = 0; idx < K; ++idx) {
      const int k = lo + idx;
      const int km = -k - mirror_shift;
      // One entry per frequency |omega + k|: the one with omega + k >= 0.
      if (omega_principal + k < 0.0) continue;
      merged[idx] = energy[idx];
      const int im = km - lo;
      if (km != k && im >= 0 && im < K) merged[idx] += energy[im];
    }
    energy = merged;
  }
  const double total = energy.sum();
  if (total > 0.0) energy /= total;
  return energy;
}

std::vector<IdentifiedMode> LabelByContinuation(const std::vector<FloquetExponent>& exponents,
                                                const PeriodicInterpolant& linearization,
                                                const ModeReference& reference,
                                                const ContinuationOptions& o,
                                                ContinuationCounts* counts) {
  ContinuationCounts local;
  ContinuationCounts& count = counts ? *counts : local;
  count = {};
  const int n = static_cast<int>(exponents.size());
  const int m = static_cast<int>(reference.projection.cols());
  const Eigen::MatrixXd A0 = ContinuationStart(reference, n);
  const bool finite = !linearization.empty() && linearization.sample_matrix().allFinite();
  if (A0.size() == 0 || !finite || linearization.dimension() != n * n) {
    ModeIdentificationOptions mo;
    mo.use_velocity = false;
    std::vector<IdentifiedMode> modes = IdentifyModes(exponents, reference, mo);
    const char* why = A0.size() == 0 || linearization.empty()
                          ? "no start for the continuation: labelled by participation"
                          : "non-finite linearization: labelled by participation";
    for (IdentifiedMode& mode : modes)
      if (mode.note.empty()) mode.note = why;
    return modes;
  }

  // Step 2: A0 -> B0, the azimuthal mean (the mean of the samples is that of the
  // trigonometric interpolant).
  const Eigen::VectorXd mean = linearization.sample_matrix().rowwise().mean();
  const Eigen::MatrixXd B0 = Eigen::Map<const Eigen::MatrixXd>(mean.data(), n, n);
  std::vector<Track> tracks = StartTracks(A0, reference, o);
  Continue([&](double t) -> Eigen::MatrixXd { return A0 + t * (B0 - A0); }, false,
           "vacuum to mean system, t", reference, o, o.initial_step, &tracks, &count.t_steps,
           &count.t_tries);

  double variation = 0.0;
  for (int j = 0; j < linearization.samples(); ++j)
    variation = std::max(variation, (linearization.Sample(j) - mean).lpNorm<Eigen::Infinity>());
  const bool constant =
      variation <= o.constant_tolerance * std::max(1.0, mean.lpNorm<Eigen::Infinity>());

  // Step 3: B0 -> B(psi), multipliers of the Magnus monodromy.
  for (Track& t : tracks) t.value = std::exp(2.0 * kPi * t.eta);
  Propagators propagators;
  if (!constant) {
    const Monodromy monodromy(linearization, B0, n, &count.monodromies);
    const bool one_label = std::all_of(tracks.begin(), tracks.end(),
                                       [&](const Track& t) { return t.label == tracks[0].label; });
    const double max_step = one_label ? o.max_step_one_label : o.max_step;
    Continue(monodromy, true, "mean to periodic system, s", reference, o,
             std::max(max_step, o.initial_step), &tracks, &count.s_steps, &count.s_tries);
    propagators = monodromy.Propagators(1.0);
  }

  // Match the tracks with the given (accurate) exponents.
  Spectrum given;
  given.values.resize(n);
  given.vectors.resize(n, n);
  for (int j = 0; j < n; ++j) {
    given.values[j] = exponents[j].multiplier;
    given.vectors.col(j) = exponents[j].eigenvector;
  }
  const Matching match = Match(tracks, given, true);
  std::vector<int> track_of(n, -1);
  for (int i = 0; i < n; ++i) track_of[match.column[i]] = i;

  ModeIdentificationOptions mo;
  mo.use_velocity = false;
  std::vector<IdentifiedMode> modes;
  for (int j = 0; j < n; ++j) {
    const FloquetExponent& e = exponents[j];
    if (e.multiplier.imag() < 0.0) continue;
    const Track& tr = tracks[track_of[j]];
    IdentifiedMode mode;
    mode.exponent = j;
    mode.zeta = e.zeta;
    mode.is_real = e.is_real();
    mode.omega_principal = std::abs(e.omega);
    mode.eigenvector = e.eigenvector;
    mode.participations = Participations(e.eigenvector, reference, mo);
    if (mode.participations.size() > 0 && mode.participations.sum() > 0.0)
      mode.participations.maxCoeff(&mode.dominant);
    mode.continued_omega = std::abs(tr.eta.imag());
    if (tr.label >= 0) {
      mode.reference = tr.label;
      mode.label = reference.labels[tr.label];
      mode.type = reference.types.empty() ? "" : reference.types[tr.label];
      mode.participation = mode.participations.size() ? mode.participations[tr.label] : 0.0;
    } else {
      mode.note = "not one of the labelled modes at the start of the continuation";
    }
    if (constant) {
      // Constant coefficients: the eigenvalue of B itself.
      mode.omega = mode.continued_omega;
      mode.branch_confidence = 1.0;
    } else {
      // p(psi_k) = exp(-eta psi_k) Phi(psi_k) v in reference-mode coordinates, weighted
      // so that |.|^2 is the mechanical energy: w_r a_r and a'_r (a = P y, a' = P y').
      const int K = propagators.intervals();
      const int refs = static_cast<int>(reference.projection.rows());
      const Complex eta(e.zeta, mode.omega_principal);
      Eigen::VectorXd w(refs);
      for (int r = 0; r < refs; ++r) w[r] = std::max(reference.frequencies[r], 0.1);
      const Eigen::MatrixXcd P = reference.projection.cast<Complex>();
      Eigen::MatrixXcd p(2 * refs, K);
      Eigen::VectorXcd x = e.eigenvector;
      for (int k = 0; k < K; ++k) {
        const Complex decay = std::exp(-eta * (2.0 * kPi * k / K));
        p.col(k).head(refs) = decay * w.cast<Complex>().cwiseProduct(P * x.head(m));
        p.col(k).tail(refs) = decay * (P * x.segment(m, m));
        x = propagators.E[k] * x;
      }
      const Eigen::VectorXd energy = HarmonicEnergy(p, mode.omega_principal, mode.is_real);
      int best = 0;
      mode.branch_confidence = energy.maxCoeff(&best);
      // Harmonics are known modulo K (sampling): the alias nearest the continued branch.
      const double continued = tr.eta.imag() - mode.omega_principal;  // an integer
      int k = best - K / 2 + 1;
      k += K * static_cast<int>(std::lround((continued - k) / K));
      mode.omega = std::abs(mode.omega_principal + k);
      mode.branch = std::abs(k);
      mode.direction = mode.omega_principal + k >= 0.0 ? 1 : -1;
      if (mode.branch_confidence < o.min_confidence) {
        Eigen::VectorXd rest = energy;
        rest[best] = 0.0;
        int second = 0;
        rest.maxCoeff(&second);
        mode.ambiguous = true;
        mode.note =
            fmt::format("no dominant harmonic: {:.0f} % at {:.3f}/rev, {:.0f} % at {:.3f}/rev",
                        100 * energy[best], mode.omega, 100 * energy[second],
                        std::abs(mode.omega_principal + second - K / 2 + 1));
      } else if (std::abs(mode.omega - mode.continued_omega) > 0.25) {
        mode.note = fmt::format(
            "harmonic content ({:.0f} %) puts it at {:.3f}/rev, the continuation from the "
            "mean system at {:.3f}/rev",
            100 * mode.branch_confidence, mode.omega, mode.continued_omega);
      }
    }
    if (!tr.close.empty()) {
      mode.ambiguous = true;
      mode.note += (mode.note.empty() ? "" : "; ") + std::string("label continuation ") + tr.close +
                   ": the labels may be swapped";
    }
    if (match.ratio > o.separation && (match.worst == track_of[j] || match.rival == track_of[j])) {
      mode.ambiguous = true;
      mode.note +=
          (mode.note.empty() ? "" : "; ") +
          fmt::format("continued multiplier matches the computed ones only loosely (ratio {:.2f})",
                      match.ratio);
    }
    modes.push_back(std::move(mode));
  }
  ExchangeThroughLocks(exponents, tracks, track_of, reference, &modes);

  // A locked pair: two real multipliers with one label are one entry.
  std::vector<IdentifiedMode> merged;
  for (IdentifiedMode& mode : modes) {
    auto same = std::find_if(merged.begin(), merged.end(), [&](const IdentifiedMode& k) {
      return k.is_real && mode.is_real && k.reference >= 0 && k.reference == mode.reference &&
             !k.locked;
    });
    if (same == merged.end()) {
      merged.push_back(std::move(mode));
      continue;
    }
    IdentifiedMode& keep = *same;
    if (mode.zeta > keep.zeta) std::swap(keep, mode);
    keep.locked = true;
    keep.locked_zeta = mode.zeta;
    const std::string lock =
        fmt::format("real multiplier pair, frequency locked at {:g}/rev", keep.omega);
    keep.note = keep.note.empty() ? lock : lock + "; " + keep.note;
  }
  return merged;
}

std::vector<IdentifiedMode> LabelModes(const QuasilinearizationReport& response,
                                       const ModeReference& reference) {
  return LabelByContinuation(response.exponents(), response.linearization, reference);
}

}  // namespace rotoraero
