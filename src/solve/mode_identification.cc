#include "solve/mode_identification.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "core/error.h"

namespace rotoraero {

namespace {

void CheckReference(const ModeReference& reference, int n, const ModeIdentificationOptions& o) {
  const auto r = static_cast<std::size_t>(reference.projection.rows());
  const int m = static_cast<int>(reference.projection.cols());
  if (reference.labels.size() != r || reference.frequencies.size() != r ||
      (!reference.types.empty() && reference.types.size() != r)) {
    throw UsageError(
        fmt::format("ModeReference: {} projection rows but {} labels, {} types, {} frequencies", r,
                    reference.labels.size(), reference.types.size(), reference.frequencies.size()));
  }
  if (r > 0 && (m == 0 || n < (o.use_velocity ? 2 * m : m))) {
    throw UsageError(fmt::format(
        "ModeReference: projection has {} displacement columns, the eigenvectors {} components "
        "(need at least {})",
        m, n, o.use_velocity ? 2 * m : m));
  }
}

// omega = j + s omega_p (s = +-1, j integer, omega >= 0) closest to target. The
// eigenvector of Lambda = exp(2 pi (zeta + i omega_p)) belongs to the frequency
// omega_p + j for some integer j: if the eigenvector turns forward in its phase plane
// (direction > 0) then j >= 0 (s = +1), if backward then j < 0 and the pair's positive
// frequency is |j| - omega_p (s = -1); direction 0: either.
void PlaceOnBranch(double omega_p, double target, int direction, IdentifiedMode* mode) {
  const int j_plus = std::max(0, static_cast<int>(std::lround(target - omega_p)));
  const double plus = j_plus + omega_p;
  int j_minus = static_cast<int>(std::lround(target + omega_p));
  if (j_minus - omega_p < 0.0) j_minus = static_cast<int>(std::ceil(omega_p));
  const double minus = j_minus - omega_p;
  const bool use_minus =
      direction < 0 || (direction == 0 && std::abs(minus - target) < std::abs(plus - target));
  mode->omega = use_minus ? minus : plus;
  mode->branch = use_minus ? j_minus : j_plus;
}

// Sense of rotation of the eigenvector in the phase planes (a_r, a'_r / w_r) of the
// reference modes: sum_r Im(conj(a_r) a'_r) / w_r relative to half the energy sum
// (+-1 for a clean mode): +1, -1, or 0 if below 0.2 in magnitude (real or unclear).
int Direction(const Eigen::VectorXcd& v, const ModeReference& reference,
              const ModeIdentificationOptions& options) {
  const int refs = static_cast<int>(reference.projection.rows());
  const int m = static_cast<int>(reference.projection.cols());
  if (refs == 0 || !options.use_velocity) return 0;
  const Eigen::MatrixXcd P = reference.projection.cast<std::complex<double>>();
  const Eigen::VectorXcd a = P * v.head(m), a_dot = P * v.segment(m, m);
  double turn = 0.0, energy = 0.0;
  for (int r = 0; r < refs; ++r) {
    const double w = std::max(reference.frequencies[r], options.min_frequency);
    turn += std::imag(std::conj(a[r]) * a_dot[r]) / w;
    energy += std::norm(a[r]) + std::norm(a_dot[r]) / (w * w);
  }
  if (energy == 0.0) return 0;
  const double ratio = turn / (0.5 * energy);
  return ratio > 0.2 ? 1 : (ratio < -0.2 ? -1 : 0);
}

// The reported exponents (Im Lambda >= 0), with participations.
std::vector<IdentifiedMode> Candidates(const std::vector<FloquetExponent>& exponents,
                                       const ModeReference& reference,
                                       const ModeIdentificationOptions& options) {
  std::vector<IdentifiedMode> modes;
  for (std::size_t i = 0; i < exponents.size(); ++i) {
    const FloquetExponent& e = exponents[i];
    if (e.multiplier.imag() < 0.0) continue;  // the conjugate of a reported one
    IdentifiedMode mode;
    mode.exponent = static_cast<int>(i);
    mode.zeta = e.zeta;
    mode.is_real = e.is_real();
    mode.omega_principal = std::abs(e.omega);
    mode.omega = mode.omega_principal;
    mode.eigenvector = e.eigenvector;
    mode.participations = Participations(e.eigenvector, reference, options);
    mode.direction = Direction(e.eigenvector, reference, options);
    if (mode.participations.size() > 0 && mode.participations.sum() > 0.0) {
      mode.participations.maxCoeff(&mode.dominant);
    }
    modes.push_back(std::move(mode));
  }
  return modes;
}

void SetLabel(const ModeReference& reference, int r, IdentifiedMode* mode) {
  mode->reference = r;
  mode->label = reference.labels[r];
  mode->type = reference.types.empty() ? "" : reference.types[r];
  mode->participation = mode->participations[r];
}

// Greedy assignment, by decreasing participation, of the free references to the modes
// without a label (each label at most once), then branch placement and ambiguity flags.
void AssignByParticipation(const ModeReference& reference, const ModeIdentificationOptions& o,
                           std::vector<bool>* label_used, std::vector<IdentifiedMode>* modes) {
  const int refs = static_cast<int>(reference.labels.size());
  std::vector<std::tuple<double, int, int>> pairs;  // (-p, mode, reference)
  std::vector<int> open;
  for (int i = 0; i < static_cast<int>(modes->size()); ++i) {
    if ((*modes)[i].reference >= 0) continue;
    open.push_back(i);
    for (int r = 0; r < refs; ++r) {
      if (!(*label_used)[r]) pairs.emplace_back(-(*modes)[i].participations[r], i, r);
    }
  }
  std::stable_sort(pairs.begin(), pairs.end());
  for (const auto& [minus_p, i, r] : pairs) {
    if ((*modes)[i].reference >= 0 || (*label_used)[r]) continue;
    SetLabel(reference, r, &(*modes)[i]);
    (*label_used)[r] = true;
  }
  for (int i : open) {
    IdentifiedMode& mode = (*modes)[i];
    if (refs == 0 || mode.dominant < 0) {
      mode.note = refs == 0 ? "no reference modes" : "zero eigenvector";
      mode.ambiguous = refs > 0;
      continue;
    }
    const Eigen::VectorXd& p = mode.participations;
    const int r = mode.reference >= 0 ? mode.reference : mode.dominant;
    PlaceOnBranch(mode.omega_principal, reference.frequencies[r], mode.direction, &mode);
    std::vector<double> sorted(p.data(), p.data() + p.size());
    std::sort(sorted.rbegin(), sorted.rend());
    if (mode.reference < 0) {
      mode.ambiguous = true;
      mode.note = fmt::format("no free label: dominant '{}' (participation {:.2f}) is taken",
                              reference.labels[mode.dominant], p[mode.dominant]);
    } else if (sorted.size() > 1 && sorted[1] >= o.ambiguity_ratio * sorted[0]) {
      int second = mode.dominant == 0 ? 1 : 0;
      for (int s = 0; s < refs; ++s) {
        if (s != mode.dominant && p[s] > p[second]) second = s;
      }
      mode.ambiguous = true;
      mode.note = fmt::format("close participations: '{}' {:.2f}, '{}' {:.2f}; labelled '{}'",
                              reference.labels[mode.dominant], p[mode.dominant],
                              reference.labels[second], p[second], mode.label);
    } else if (mode.reference != mode.dominant) {
      mode.ambiguous = true;
      mode.note = fmt::format(
          "dominant '{}' (participation {:.2f}) is taken; labelled '{}' (participation {:.2f})",
          reference.labels[mode.dominant], p[mode.dominant], mode.label, mode.participation);
    }
  }
}

}  // namespace

Eigen::VectorXd Participations(const Eigen::VectorXcd& eigenvector, const ModeReference& reference,
                               const ModeIdentificationOptions& options) {
  CheckReference(reference, static_cast<int>(eigenvector.size()), options);
  const int refs = static_cast<int>(reference.projection.rows());
  const int m = static_cast<int>(reference.projection.cols());
  if (refs == 0) return {};
  const Eigen::MatrixXcd P = reference.projection.cast<std::complex<double>>();
  const Eigen::VectorXcd a = P * eigenvector.head(m);
  Eigen::VectorXd e = a.cwiseAbs2();
  if (options.use_velocity) {
    const Eigen::VectorXcd a_dot = P * eigenvector.segment(m, m);
    for (int r = 0; r < refs; ++r) {
      const double w = std::max(reference.frequencies[r], options.min_frequency);
      e[r] += std::norm(a_dot[r]) / (w * w);
    }
  }
  const double total = e.sum();
  return total > 0.0 ? Eigen::VectorXd(e / total) : Eigen::VectorXd::Zero(refs);
}

double Mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const double aa = a.squaredNorm(), bb = b.squaredNorm();
  if (aa == 0.0 || bb == 0.0 || a.size() != b.size()) return 0.0;
  return std::norm(a.dot(b)) / (aa * bb);
}

std::vector<IdentifiedMode> IdentifyModes(const std::vector<FloquetExponent>& exponents,
                                          const ModeReference& reference,
                                          const ModeIdentificationOptions& options) {
  std::vector<IdentifiedMode> modes = Candidates(exponents, reference, options);
  std::vector<bool> used(reference.labels.size(), false);
  AssignByParticipation(reference, options, &used, &modes);
  return modes;
}

std::vector<IdentifiedMode> TrackModes(const std::vector<IdentifiedMode>& previous,
                                       const std::vector<FloquetExponent>& exponents,
                                       const ModeReference& reference,
                                       const ModeIdentificationOptions& options) {
  std::vector<IdentifiedMode> modes = Candidates(exponents, reference, options);
  // MAC of each labelled previous mode with each candidate, conjugate included (a pair
  // whose frequency crosses 1/2 mod 1 swaps which member has Im Lambda > 0).
  const int np = static_cast<int>(previous.size()), nc = static_cast<int>(modes.size());
  Eigen::MatrixXd mac = Eigen::MatrixXd::Zero(np, nc);
  std::vector<std::tuple<double, int, int>> pairs;  // (-MAC, previous, candidate)
  for (int i = 0; i < np; ++i) {
    if (previous[i].reference < 0) continue;
    for (int j = 0; j < nc; ++j) {
      const Eigen::VectorXcd& v = modes[j].eigenvector;
      mac(i, j) =
          std::max(Mac(previous[i].eigenvector, v), Mac(previous[i].eigenvector, v.conjugate()));
      pairs.emplace_back(-mac(i, j), i, j);
    }
  }
  std::stable_sort(pairs.begin(), pairs.end());
  std::vector<bool> used(reference.labels.size(), false);
  std::vector<bool> previous_done(np, false), matched(nc, false);
  for (const auto& [minus_mac, i, j] : pairs) {
    const int r = previous[i].reference;
    if (previous_done[i] || modes[j].reference >= 0 || r >= static_cast<int>(used.size()) ||
        used[r]) {
      continue;
    }
    IdentifiedMode& mode = modes[j];
    SetLabel(reference, r, &mode);
    used[r] = true;
    previous_done[i] = true;
    matched[j] = true;
    mode.mac = -minus_mac;
    PlaceOnBranch(mode.omega_principal, previous[i].omega, mode.direction, &mode);
    double rival = 0.0;  // best competing MAC, for this previous mode or this candidate
    for (int s = 0; s < nc; ++s) {
      if (s != j) rival = std::max(rival, mac(i, s));
    }
    for (int s = 0; s < np; ++s) {
      if (s != i && previous[s].reference >= 0) rival = std::max(rival, mac(s, j));
    }
    if (mode.mac < options.min_mac) {
      mode.ambiguous = true;
      mode.note = fmt::format("weak match with the previous point: MAC {:.2f}", mode.mac);
    } else if (rival > mode.mac - options.mac_margin) {
      mode.ambiguous = true;
      mode.note = fmt::format("MAC {:.2f} with the previous '{}', rival MAC {:.2f}", mode.mac,
                              mode.label, rival);
    }
  }
  for (int j = 0; j < nc; ++j) {
    if (!matched[j]) modes[j].mac = 0.0;
  }
  AssignByParticipation(reference, options, &used, &modes);
  for (int j = 0; j < nc; ++j) {
    if (!matched[j] && modes[j].reference >= 0 && modes[j].note.empty()) {
      modes[j].note = "no match with the previous point: labelled by participation";
    }
  }
  return modes;
}

TraceCheck CheckTrace(const QuasilinearizationReport& response) {
  TraceCheck t;
  const int n = static_cast<int>(response.exponents().size());
  if (n == 0 || response.linearization.dimension() != n * n) return t;
  t.sum_exponents = 0.0;
  for (const FloquetExponent& e : response.exponents()) t.sum_exponents += e.zeta;
  // Liouville: ln det Phi(2 pi) = int_0^2pi tr B dpsi, so sum eta = mean of tr B (per rev),
  // the mean of the interpolant (with its jumps, docs/solvers.md Eq. P6).
  const Eigen::VectorXd mean = response.linearization.Mean();
  double trace = 0.0;
  for (int i = 0; i < n; ++i) trace += mean(i * n + i);
  t.mean_trace = trace;
  return t;
}

}  // namespace rotoraero
