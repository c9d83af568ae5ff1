// The trim solver: damped Newton on trim equations R(x) = 0 of the five trim unknowns
// (system/trim_equations.h). The equations are physics (model/propulsive_trim.h,
// model/rigid_rotor.h), their drivers analysis/trim.h.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/solver_summary.h"
#include "system/trim_equations.h"

namespace rotoraero {

// How SolveTrim gets the Jacobian of each Newton step.
enum class TrimJacobian {
  kNewton,   // TrimEquations::Jacobian at every step
  kBroyden,  // Broyden's (good) rank-one update between Jacobians, refreshed when a step fails
};

// The defaults are the validated ones of the case files ([trim], docs/case-file.md).
struct TrimSolverOptions {
  double tolerance = 1e-10;   // on max_i |R_i|, > 0
  int max_iterations = 50;    // Newton steps, >= 0
  std::string name = "trim";  // the subject of the messages ("coupled trim converged in ...")
  TrimJacobian jacobian = TrimJacobian::kNewton;
};

// How the trim ended (core/solver_summary.h): kConverged; kNotConverged with
// kIterationLimit or kStalled; kFailed with kNonFinite (residual or Jacobian) or
// kSingularMatrix (Jacobian).
struct TrimResult : SolverSummary {
  double theta0 = 0.0;                        // collective, rad
  double theta1c = 0.0;                       // lateral cyclic (cos psi), rad
  double theta1s = 0.0;                       // longitudinal cyclic (sin psi), rad
  double alpha_R = 0.0;                       // hub-plane angle of attack, rad, positive nose up
  double lambda = 0.0;                        // inflow ratio, positive down
  int iterations = 0;                         // Newton steps taken
  int residual_evaluations = 0;               // calls of TrimEquations::Residual by SolveTrim
  int jacobian_evaluations = 0;               // calls of TrimEquations::Jacobian
  TrimVector residuals = TrimVector::Zero();  // R at the returned point
  std::vector<double> residual_history;       // max |R_i| at each iterate
  // Filled by the drivers of analysis/trim.h at the returned point:
  HubLoads hub;
  double weight_coefficient = 0.0;  // C_W = C_T cos(alpha_R) - C_H sin(alpha_R)
  // Rigid blade only (zero otherwise): flapping beta0 + beta1c cos psi + beta1s sin psi.
  double beta0 = 0.0;
  double beta1c = 0.0;
  double beta1s = 0.0;

  // BriefReport() after one line per iterate: the step and max |R_i|.
  std::string FullReport() const;
  TrimVector x() const;
  void set_x(const TrimVector& v);  // the unknowns theta0, theta1c, theta1s, alpha_R, lambda
};

// Damped Newton: x <- x - J^{-1} R, the step halved (up to 30 times) until |R|_2
// decreases; converged when max_i |R_i| <= options.tolerance, within
// options.max_iterations steps. The search along a direction stops after
// kTrimMaxFailedEvaluations non-finite residuals (failed evaluations, e.g. a response
// that does not converge). With TrimJacobian::kBroyden, J is the previous one with
// Broyden's (good) update J += (y - J s) s^T / (s^T s) (s the step, y the change in R;
// Broyden 1965; Dennis & Schnabel 1983, Ch. 8); its full step is taken when it reduces
// |R|_2 by kBroydenDecrease, else J is evaluated afresh at x and the step searched as
// Newton's. Never throws for non-convergence: see termination, reason; throws UsageError
// for invalid options.
inline constexpr int kTrimMaxFailedEvaluations = 3;
inline constexpr double kBroydenDecrease = 0.5;
TrimResult SolveTrim(const TrimEquations& equations, const TrimVector& initial,
                     const TrimSolverOptions& options);

}  // namespace rotoraero
