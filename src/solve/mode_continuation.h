// Labels and frequency branches of the Floquet exponents of a converged linearization
// q' = B(psi) q by continuation (docs/solvers.md, "Mode identification"):
//  1. start: the clean labelled system A0 (ModeReference::start, or the reference
//     frequencies as undamped uncoupled oscillators); each eigenvector of A0 takes the
//     label of the reference mode it is (participation x subspace share >= 1/2);
//  2. A0 + t (B0 - A0), t: 0 -> 1, B0 the azimuthal mean of B: its eigenvalues are
//     followed continuously (adaptive steps, every match much nearer than any rival of
//     another label), so each keeps its label, and its frequency has no branch question;
//  3. B0 + s (B(psi) - B0), s: 0 -> 1: the multipliers of the monodromy matrix
//     (fourth-order Magnus on the samples of B, Blanes et al. 2009) are followed in the
//     same way, then matched with the given exponents. A pair that locks onto j/2 per rev
//     becomes two real multipliers that both carry its label; they are merged into one
//     entry (`locked`, both real parts kept).
// Frequency: with constant coefficients (hover) the imaginary part of the eigenvalue of
// B0 itself; in forward flight the branch of the dominant harmonic of the periodic
// eigenvector p(psi) = exp(-eta psi) Phi(psi) v (Peters, Lieb & Ahaus, JAHS 56, 2011),
// whose energy share is `branch_confidence`.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "solve/floquet.h"
#include "solve/mode_identification.h"
#include "solve/periodic_interpolant.h"
#include "solve/quasilinearization.h"
#include "system/periodic_system.h"

namespace rotoraero {

struct ContinuationOptions {
  double initial_step = 0.125;  // of t and s
  double min_step = 1.0 / 512;  // below it a close approach is accepted and flagged
  // A step is accepted when every match costs less than `separation` times its nearest
  // rival carrying another label.
  double separation = 0.5;
  double label_threshold = 0.5;  // participation x subspace share for a start label
  double min_confidence = 0.5;   // branch confidence below which the branch is flagged
  // B is constant if max |B(psi) - B0| <= constant_tolerance * max(1, max |B0|) (hover:
  // the response is steady to the integration accuracy, not to round-off).
  double constant_tolerance = 1e-6;
  // Step 3 (s) may be adaptive above initial_step, up to max_step, or up to
  // max_step_one_label when the tracks carry at most one label (nothing to exchange: the
  // rigid flap). A step longer than initial_step (the first tries the limit; a step
  // doubles after a match under separation / 4 of its rivals) is accepted if every match
  // is under separation times its nearest rival and no exponent moves by more than
  // max_motion per rev in it, else halved (as often as needed for both to pass by a
  // margin if they scaled with the step, down to initial_step); at initial_step and below
  // the rules above apply. Not the default with several labels: long steps can pass a
  // close approach the fixed steps resolve and flag (soft blade, 12 modes, x_I = -0.05 c,
  // mu = 0.25: lag1 and torsion1 exchanged, docs/solvers.md "Mode identification").
  // Step 2 always has fixed steps (cheap eigenvalue problems).
  double max_step = 0.125;
  double max_step_one_label = 1.0;
  double max_motion = 0.1;
};

// Work done by one LabelByContinuation (for tests and benchmarks): accepted steps and
// eigenvalue problems (accepted or rejected) of steps 2 and 3, and sets of K Magnus
// propagators computed in step 3.
struct ContinuationCounts {
  int t_steps = 0, t_tries = 0;
  int s_steps = 0, s_tries = 0;
  int monodromies = 0;
};

// One entry per conjugate pair (the member with Im Lambda > 0) and per real multiplier,
// in the order of `exponents`, a locked pair as one entry. `linearization` holds the n^2
// entries of B (column-major) at equally spaced azimuths. Falls back to IdentifyModes
// (participations at psi = 0, noted) when the reference gives no start matrix.
std::vector<IdentifiedMode> LabelByContinuation(const std::vector<FloquetExponent>& exponents,
                                                const PeriodicInterpolant& linearization,
                                                const ModeReference& reference,
                                                const ContinuationOptions& options = {},
                                                ContinuationCounts* counts = nullptr);

// A0 of step 1 for a system of size n, empty if the reference gives none.
Eigen::MatrixXd ContinuationStart(const ModeReference& reference, int n);

// Harmonic content of the periodic eigenvector p at K equally spaced azimuths (columns of
// `p`, displacement amplitudes): energy of each harmonic k = -K/2+1 .. K/2
// (index k + K/2 - 1), normalized to sum 1. For a real multiplier (omega_principal 0 or
// 1/2) the harmonics k and -k - 2 omega_principal are one frequency and are summed.
Eigen::VectorXd HarmonicEnergy(const Eigen::MatrixXcd& p, double omega_principal, bool is_real);

// Labels the exponents of the last linearization of `response` and puts their
// frequencies on their branches, by continuation from the clean modes of `reference`
// (solve/mode_continuation.h): the same at a point of a sweep as alone.
std::vector<IdentifiedMode> LabelModes(const QuasilinearizationReport& response,
                                       const ModeReference& reference);

}  // namespace rotoraero
