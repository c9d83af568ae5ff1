// Periodic response and stability of q' = F(q, q'; psi) by quasilinearization,
// Celi & Friedmann (1988) Eqs. (3)-(17). At iteration k, about q^k(psi):
//   B^k = [I - dF/dq']^{-1} dF/dq,
//   f^k = [I - dF/dq']^{-1} (F^k - dF/dq q^k - dF/dq' q^k'),          Eqs. (6)-(8)
// Phi^k(2 pi) of q' = B^k q (single or n pass, Eqs. 9-14), qbar^k from q' = B^k q + f^k,
// qbar(0) = 0, then [I - Phi^k(2 pi)] q^{k+1}(0) = qbar^k(2 pi) (Eq. 16) and q^{k+1}(psi)
// from q' = B^k q + f^k over one period; or all three from one set of Magnus
// propagators (method kPropagator). Start: q^0 = 0 (rigid blade), or `initial`; with
// `plain_start` the first iterations run on the plain table.
// Derivation and stopping test: docs/solvers.md.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solve/floquet.h"
#include "solve/ode.h"
#include "solve/periodic_interpolant.h"
#include "system/periodic_system.h"

namespace rotoraero {

// How each quasilinearization iteration solves its linear periodic problem
// (docs/solvers.md): Magnus propagators over the tabulated B, f, or the paper's
// integration of Eqs. (6) and (11) with the ODE solver.
enum class SolutionMethod { kPropagator, kIntegrate };

// The defaults are the validated ones of the case files (docs/solvers.md, docs/user-guide.md).
struct QuasilinearizationOptions {
  OdeOptions ode;  // integrator, e_R = e_A, rk4_steps (trajectory recording is set here)
  FloquetAlgorithm floquet = FloquetAlgorithm::kSinglePass;
  // Converged when both
  //   max_psi |q^{k+1} - q^k|_inf / (max_psi |q^{k+1}|_inf + ode.tolerance) < tolerance
  //   max |eta^k - eta^{k-1}| (matched exponents, per rev)              < tolerance.
  // The response can only converge to about the integration accuracy: keep
  // tolerance >= ode.tolerance.
  double tolerance = 1e-5;
  int max_iterations = 20;  // >= 1
  // Also converged, without the confirming iteration, when the response change is below
  // `tolerance` and the changes predicted for the next iteration from the quadratic
  // convergence (response d_k^2 / d_{k-1}, exponents e_k d_k / d_{k-1}) are below
  // tolerance / 10 (docs/solvers.md, "Stopping test"). Meant for the propagator method.
  bool predictive_stop = true;
  // Converged when the response change alone is below `tolerance`, whatever the
  // exponents do: for the evaluations of a response trim, which need the response and
  // not its stability (analysis/trim.h). The exponents reported are then those of the
  // last linearization, not converged.
  bool response_only = false;
  // With located jumps and samples > 0: an iteration whose q^k makes the switching
  // functions change sign more often than the table has samples fails at once (the
  // table cannot resolve such jumps; q^k is diverging), instead of locating and
  // tabulating them all. For the evaluations of a response trim, where a failed
  // evaluation halves the trim's step (analysis/trim.h).
  bool unresolved_jumps_fail = false;
  // Linearization samples per period. 0: the model and its Jacobians are evaluated at
  // every azimuth the integrator asks for, as Celi & Friedmann do. N >= 8: B^k and f^k
  // are evaluated at N equally spaced azimuths and interpolated trigonometrically
  // (spectrally accurate; N/2 - 1 harmonics), so one iteration costs N model
  // evaluations whatever the integrator does.
  int samples = 64;
  // Samples per period where the model's loads jump along q^0 (reversed flow; located
  // with `locate_jumps` and the propagator method): the remainder of Eq. P6 converges
  // algebraically in N, so such a solve tabulates, and stores its response, at
  // max(samples, jump_samples) from its first iteration on (docs/solvers.md "Accuracy of
  // the propagator method"). 0: always `samples`.
  int jump_samples = 128;
  // Samples of the stored response q^{k+1}(psi) (trigonometric interpolation; the
  // response at the samples comes from the integrator's dense output). With samples > 0
  // the response uses the same azimuths.
  int response_samples = 128;
  // Locate the jumps of F along q^k (the model's switching functions, e.g. reversed flow
  // at each station) and keep the accuracy there: the table interpolates with the jumps
  // removed and the propagators end intervals at them (docs/solvers.md Eq. P6). Costs four
  // model evaluations per jump with samples > 0. Without, the tabulation error falls
  // only like 1/N.
  bool locate_jumps = true;
  // With the located jumps and the propagator method: the response's Newton step moves
  // each jump with q by the state map of its crossing (docs/solvers.md Eq. P8), which makes
  // the convergence quadratic where the jumps move. The exponents stay those of B^k.
  bool move_jumps = true;
  // kIntegrate: Phi^k by `floquet` and the responses by `ode` (Celi & Friedmann).
  // kPropagator: Magnus propagators over B^k, f^k (solve/propagator.h, docs/solvers.md
  // "Propagator method"), B^k and f^k from the table (samples > 0) or from the model at
  // the Gauss points (samples = 0). The number of intervals is chosen at the first
  // iteration by step doubling from the number of stored response samples (estimated
  // error of the exponents and of q(0) <= propagator_accuracy) unless `intervals` > 0
  // fixes it (a multiple of the stored response samples).
  SolutionMethod method = SolutionMethod::kPropagator;
  int intervals = 0;
  double propagator_accuracy = 2e-7;
  // A cheaper start than the rigid blade (docs/solvers.md "Plain-table start"): > 0 with
  // the propagator method, located jumps, samples > 0, no `initial` and jumps along
  // q^0: the first iterations use the plain table (`samples`, no located jumps, as many
  // intervals as samples) until the response change falls below plain_start (at most
  // kMaxPlainStartIterations), the rest the full table from that response. The stopping
  // test and the predictive stop count only the full iterations (at least two), so the
  // fixed point and its test are the full table's. 0: every iteration on the full table
  // from the rigid blade (Celi & Friedmann's start).
  double plain_start = 0.0;
  static constexpr int kMaxPlainStartIterations = 4;

  void Validate() const;  // throws UsageError naming the field
};

struct QuasilinearizationIteration {
  int iteration = 0;                       // k = 0, 1, ...: linearization about q^k
  double response_change = 0.0;            // relative, see QuasilinearizationOptions::tolerance
  double exponent_change = 0.0;            // per rev; infinity at k = 0
  std::vector<FloquetExponent> exponents;  // of Phi^k(2 pi)
  // Celi & Friedmann's count (Fig. 3): one evaluation = one right-hand side of Eq. (6)
  // or of Eq. (11) (or of Eq. (9) for the n-pass algorithm).
  long function_evaluations = 0;
  long model_evaluations = 0;  // PeriodicSystem::Evaluate calls
  long steps = 0;              // integrator steps, all integrations of the iteration
                               // (propagator method: intervals, summed over the trials)
  int intervals = 0;           // propagator method: intervals of the propagators used
  bool plain_start = false;    // on the plain table (QuasilinearizationOptions::plain_start)
  double seconds = 0.0;
};

// How it ended (core/solver_summary.h): kConverged; kNotConverged with kIterationLimit;
// kFailed with the reason of the integration or Floquet analysis that failed, or
// kSingularMatrix (I - Phi(2 pi) singular). `message` says why, with the numbers.
class QuasilinearizationReport : public SolverSummary {
 public:
  std::vector<QuasilinearizationIteration> history;
  // Floquet analysis of the last linearization (about the q^k that produced `response`).
  FloquetResult floquet;
  // q^{k+1}(psi) over [0, 2 pi], trigonometric interpolation of equally spaced samples.
  PeriodicInterpolant response;
  // B^k(psi) of that last linearization, its n^2 entries column-major: the table the
  // integrators used (samples > 0) or, with samples = 0, the Jacobians evaluated at
  // kLinearizationSamples azimuths. For the mode identification and the trace check.
  PeriodicInterpolant linearization;
  static constexpr int kLinearizationSamples = 64;

  // The periodic solution and its derivative at any psi (taken mod 2 pi).
  Eigen::VectorXd q(double psi) const;
  Eigen::VectorXd qdot(double psi) const;
  const std::vector<FloquetExponent>& exponents() const { return floquet.exponents; }
  int iterations() const { return static_cast<int>(history.size()); }
  long function_evaluations() const;
  long model_evaluations() const;
  // One line per iteration, then BriefReport().
  std::string FullReport() const;
};

// Called after each iteration of every SolvePeriodicResponse on this thread while the
// scope lives (e.g. a progress line of the CLI for slow analyses); scopes nest, the
// innermost wins.
using IterationObserver = std::function<void(const QuasilinearizationIteration&)>;
class ScopedIterationObserver {
 public:
  explicit ScopedIterationObserver(IterationObserver observer);
  ~ScopedIterationObserver();
  ScopedIterationObserver(const ScopedIterationObserver&) = delete;
  ScopedIterationObserver& operator=(const ScopedIterationObserver&) = delete;

 private:
  IterationObserver previous_;
};

// Never throws for non-convergence or integration failure (see termination, reason);
// throws UsageError for invalid options. `initial`, if given and non-empty, replaces
// q^0 = 0 (e.g. the previous point of a sweep).
QuasilinearizationReport SolvePeriodicResponse(const PeriodicSystem& system,
                                               const QuasilinearizationOptions& options,
                                               const PeriodicInterpolant* initial = nullptr);

}  // namespace rotoraero
