// How a solver run ended, in one vocabulary for every solver of rotoraero (ODE
// integration, Floquet analysis, propagators, quasilinearization, trim Newton): a
// termination type, its cause and a human message, after Ceres Solver's
// Solver::Summary (termination type, message, BriefReport / FullReport). Callers tell
// causes apart by `reason`, never by the message text.
#pragma once

#include <string>
#include <string_view>

namespace rotoraero {

enum class Termination {
  kConverged,     // met its convergence test (an integration: reached its end)
  kNotConverged,  // stopped before meeting it: iteration limit, or no progress
  kFailed,        // could not go on: integrator failure, singular or non-finite quantities
  kNotRun,        // did not run (a default-constructed summary: an earlier stage failed)
};

enum class TerminationReason {
  kNone,                // converged
  kNotRun,              // the solver did not run (a default-constructed summary)
  kIterationLimit,      // the iteration limit was reached
  kStalled,             // no step along the Newton direction reduces the residual
  kIntegratorFailure,   // the ODE integrator stopped (CVODE error, right-hand side threw)
  kSingularMatrix,      // singular I - Phi(2 pi), or singular trim Jacobian
  kEigensolverFailure,  // the eigen-decomposition of the transition matrix failed
  kNonFinite,           // a residual, Jacobian, right-hand side or Phi(2 pi) not finite
  kDiverged,            // the iterate is finite but unresolvably far from a solution
};

// snake_case names, as in the JSON output ("converged", "not_converged", "failed",
// "not_run").
constexpr std::string_view TerminationName(Termination t) {
  switch (t) {
    case Termination::kConverged:
      return "converged";
    case Termination::kNotConverged:
      return "not_converged";
    case Termination::kFailed:
      return "failed";
    case Termination::kNotRun:
      return "not_run";
  }
  return "unknown";
}

constexpr std::string_view ReasonName(TerminationReason r) {
  switch (r) {
    case TerminationReason::kNone:
      return "none";
    case TerminationReason::kNotRun:
      return "not_run";
    case TerminationReason::kIterationLimit:
      return "iteration_limit";
    case TerminationReason::kStalled:
      return "stalled";
    case TerminationReason::kIntegratorFailure:
      return "integrator_failure";
    case TerminationReason::kSingularMatrix:
      return "singular_matrix";
    case TerminationReason::kEigensolverFailure:
      return "eigensolver_failure";
    case TerminationReason::kNonFinite:
      return "non_finite";
    case TerminationReason::kDiverged:
      return "diverged";
  }
  return "unknown";
}

// The common part of every solver's result (each adds its own history and numbers).
struct SolverSummary {
  Termination termination = Termination::kNotRun;
  TerminationReason reason = TerminationReason::kNotRun;
  std::string message;  // what happened, with the numbers ("" if not run; may be "" if converged)

  bool converged() const { return termination == Termination::kConverged; }

  void SetConverged(std::string text) {
    Set(Termination::kConverged, TerminationReason::kNone, std::move(text));
  }
  void SetNotConverged(TerminationReason why, std::string text) {
    Set(Termination::kNotConverged, why, std::move(text));
  }
  void SetFailed(TerminationReason why, std::string text) {
    Set(Termination::kFailed, why, std::move(text));
  }
  // Takes another solver's termination (e.g. the integration that failed inside a
  // Floquet analysis), its message prefixed by `context`.
  void SetFrom(const SolverSummary& inner, const std::string& context) {
    Set(inner.termination, inner.reason, context + inner.message);
  }

  // One line: the message and "[termination: reason]", e.g.
  // "trim did not converge in 20 Newton steps: ... [not_converged: iteration_limit]";
  // without a message, "converged" or "not run".
  std::string BriefReport() const {
    if (message.empty() && termination == Termination::kConverged) return "converged";
    if (message.empty() && termination == Termination::kNotRun) return "not run";
    std::string s = message.empty() ? std::string("(no message)") : message;
    s += " [";
    s += TerminationName(termination);
    if (reason != TerminationReason::kNone) {
      s += ": ";
      s += ReasonName(reason);
    }
    return s + "]";
  }

 private:
  void Set(Termination t, TerminationReason why, std::string text) {
    termination = t;
    reason = why;
    message = std::move(text);
  }
};

}  // namespace rotoraero
