// Labelling Floquet exponents with the reference modes of a model (ModeReference, in
// periodic_system.h), and keeping the labels along a sweep.
//
// A Floquet exponent eta = ln(Lambda)/(2 pi) gives the frequency only modulo 1/rev; its
// eigenvector v = [v_y; v_y'; ...] (q = [y, y'], m = projection.cols() displacement
// components) tells which mode it is. With a = projection v_y and a' = projection v_y',
// the participation of reference mode r is the energy-like fraction
//   e_r = |a_r|^2 + |a'_r|^2 / max(w_r, w_min)^2,   p_r = e_r / sum_s e_s,
// (velocity divided by the reference frequency w_r, so that a pure mode r of frequency
// near w_r counts its displacement and velocity parts equally). Labels are assigned to
// exponents by decreasing participation (greedy assignment: each label at most once).
// The frequency is then placed on the branch j +- omega closest to the labelled mode's
// frequency w_r, the sign taken from the eigenvector's sense of rotation in its phase
// plane (a_r, a'_r) when it is clear: the eigenvector of
// Lambda = exp(2 pi (zeta + i omega)) is that of the frequency omega + j, j integer,
// and a'_r ~ i (omega + j) a_r, so a forward rotation means j >= 0.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solve/floquet.h"
#include "solve/quasilinearization.h"
#include "system/periodic_system.h"

namespace rotoraero {

struct ModeIdentificationOptions {
  // Ambiguous if the second largest participation p_2 >= ambiguity_ratio * p_1 (the two
  // best modes share the eigenvector nearly equally: with 0.5, the best mode must carry
  // more than twice the energy of the next one).
  double ambiguity_ratio = 0.5;
  // Lower bound w_min (per rev) of the frequency dividing the velocity part.
  double min_frequency = 0.1;
  bool use_velocity = true;
  // Tracking: ambiguous if the best MAC with the previous point is below min_mac, or the
  // second best is within mac_margin of it.
  double min_mac = 0.5;
  double mac_margin = 0.1;
};

struct IdentifiedMode {
  std::string label;             // reference label, "" if none could be assigned
  std::string type;              // reference type ("flap", ...), "" if none
  int reference = -1;            // index into ModeReference (-1: none)
  int dominant = -1;             // index of the largest participation (may differ from reference)
  int exponent = -1;             // index into the exponents given
  double zeta = 0.0;             // damping, per rev
  double omega = 0.0;            // frequency placed on its branch (>= 0), per rev
  double omega_principal = 0.0;  // |principal omega| in [0, 1/2]
  int branch = 0;                // omega = branch + omega_principal or branch - omega_principal
  // Sense of rotation of the eigenvector (see mode_identification.cc): +1 if
  // omega = branch + omega_principal, -1 if branch - omega_principal, 0 if undecided
  // (real multiplier or mixed eigenvector: then the branch nearest the target wins).
  int direction = 0;
  bool is_real = false;            // real multiplier
  double participation = 0.0;      // p of the assigned reference (0 if none)
  Eigen::VectorXd participations;  // p_r for every reference mode, sum 1
  double mac = 1.0;                // tracking: MAC with the previous point's mode
  // Label continuation (solve/mode_continuation.h): the share of the periodic
  // eigenvector's energy in the harmonic that gives `omega` (1 for constant coefficients),
  // the frequency the continuation from the mean system ends on, and for a pair locked
  // at j/2 per rev (two real multipliers, one mode) the real part of the second member
  // (`zeta` is the larger).
  double branch_confidence = 0.0;
  double continued_omega = 0.0;
  bool locked = false;
  double locked_zeta = 0.0;
  bool ambiguous = false;
  std::string note;              // why ambiguous (or, unflagged, a remark)
  Eigen::VectorXcd eigenvector;  // of the reported exponent (Im Lambda >= 0)
};

// One entry per conjugate pair (the member with Im Lambda > 0) and per real multiplier,
// in the order of `exponents`. Throws UsageError if the reference does not
// fit the eigenvector size (n >= 2 m) or is inconsistent.
std::vector<IdentifiedMode> IdentifyModes(const std::vector<FloquetExponent>& exponents,
                                          const ModeReference& reference,
                                          const ModeIdentificationOptions& options = {});

// Participations p_r of one eigenvector (see the header comment).
Eigen::VectorXd Participations(const Eigen::VectorXcd& eigenvector, const ModeReference& reference,
                               const ModeIdentificationOptions& options = {});

// Modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2), in [0, 1].
double Mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

// Labels `exponents` of the next point of a sweep by matching their eigenvectors with
// the previous point's identified modes (MAC, conjugates included, greedy by MAC): a
// matched mode keeps the label and its frequency is placed on the branch closest to the
// previous frequency. Unmatched exponents are identified from `reference` as in
// IdentifyModes among the labels left.
std::vector<IdentifiedMode> TrackModes(const std::vector<IdentifiedMode>& previous,
                                       const std::vector<FloquetExponent>& exponents,
                                       const ModeReference& reference,
                                       const ModeIdentificationOptions& options = {});

// The trace identity (Liouville): the sum of all n characteristic exponents equals the
// azimuthal mean of tr B of the linearization they come from (both per rev).
struct TraceCheck {
  double sum_exponents = std::numeric_limits<double>::quiet_NaN();
  double mean_trace = std::numeric_limits<double>::quiet_NaN();
};

// The trace identity of the last linearization of `response` (NaN if there is none).
TraceCheck CheckTrace(const QuasilinearizationReport& response);

}  // namespace rotoraero
