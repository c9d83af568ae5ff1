#include "solve/trim.h"

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <Eigen/LU>

#include "core/error.h"
#include "core/format.h"

namespace rotoraero {

TrimVector TrimResult::x() const {
  TrimVector v;
  v << theta0, theta1c, theta1s, alpha_R, lambda;
  return v;
}

void TrimResult::set_x(const TrimVector& v) {
  theta0 = v(kTrimTheta0);
  theta1c = v(kTrimTheta1c);
  theta1s = v(kTrimTheta1s);
  alpha_R = v(kTrimAlphaR);
  lambda = v(kTrimLambda);
}

std::string TrimResult::FullReport() const {
  std::string s = fmt::format("{:>4} {:>12}\n", "step", "max |R|");
  for (std::size_t i = 0; i < residual_history.size(); ++i)
    s += fmt::format("{:>4} {:>12.4e}\n", i, residual_history[i]);
  return s + BriefReport() + "\n";
}

namespace {

// Broyden's (good) update: the least change of J with J s = y (Broyden 1965;
// Dennis & Schnabel 1983, Ch. 8).
void BroydenUpdate(TrimMatrix* j, const TrimVector& s, const TrimVector& y) {
  const double ss = s.squaredNorm();
  if (ss > 0.0) *j += (y - *j * s) * s.transpose() / ss;
}

}  // namespace

TrimResult SolveTrim(const TrimEquations& equations, const TrimVector& initial,
                     const TrimSolverOptions& options) {
  // The case layer validates trim.tolerance and trim.max_iterations before any work.
  if (!(options.tolerance > 0.0) || options.max_iterations < 0) {
    throw UsageError(
        "SolveTrim: TrimSolverOptions::tolerance must be > 0 and max_iterations >= 0, got " +
        Num(options.tolerance) + " and " + std::to_string(options.max_iterations));
  }
  TrimResult result;
  const bool broyden = options.jacobian == TrimJacobian::kBroyden;
  const std::string steps = " Newton steps";
  auto residual = [&](const TrimVector& xv) {
    ++result.residual_evaluations;
    return equations.Residual(xv);
  };
  TrimVector x = initial;
  TrimVector r = residual(x);
  TrimMatrix j = TrimMatrix::Zero();
  bool updated = false;  // j is a Broyden update (not yet evaluated at x)
  auto store = [&result](const TrimVector& xv, const TrimVector& rv) {
    result.set_x(xv);
    result.residuals = rv;
  };
  for (int it = 0;; ++it) {
    store(x, r);
    if (!r.allFinite()) {
      result.SetFailed(
          TerminationReason::kNonFinite,
          options.name + ": the residual is not finite after " + std::to_string(it) + steps);
      return result;
    }
    const double norm = r.cwiseAbs().maxCoeff();
    result.residual_history.push_back(norm);
    if (norm <= options.tolerance) {
      result.SetConverged(
          options.name + " converged in " + std::to_string(it) + steps +
          (broyden ? " (Broyden, " + std::to_string(result.jacobian_evaluations) + " Jacobians)"
                   : std::string()) +
          ", max |R| = " + Num(norm));
      return result;
    }
    if (it >= options.max_iterations) {
      result.SetNotConverged(TerminationReason::kIterationLimit,
                             options.name + " did not converge in " + std::to_string(it) + steps +
                                 ": max |R| = " + Num(norm) + " > tolerance " +
                                 Num(options.tolerance));
      return result;
    }
    if (updated) {
      // The updated Jacobian's full step, kept if it reduces |R|_2 by kBroydenDecrease.
      updated = false;
      Eigen::FullPivLU<TrimMatrix> lu(j);
      if (lu.isInvertible()) {
        const TrimVector s = lu.solve(-r);
        const TrimVector rn = residual(x + s);
        if (rn.allFinite() && rn.norm() <= kBroydenDecrease * r.norm()) {
          BroydenUpdate(&j, s, rn - r);
          updated = true;
          x += s;
          r = rn;
          result.iterations = it + 1;
          continue;
        }
      }
    }
    ++result.jacobian_evaluations;
    j = equations.JacobianAt(x, r);
    if (!j.allFinite()) {
      result.SetFailed(
          TerminationReason::kNonFinite,
          options.name + ": the Jacobian is not finite at Newton step " + std::to_string(it));
      return result;
    }
    Eigen::FullPivLU<TrimMatrix> lu(j);
    if (!lu.isInvertible()) {
      result.SetFailed(TerminationReason::kSingularMatrix,
                       options.name + ": singular Jacobian at Newton step " + std::to_string(it) +
                           " (max |R| = " + Num(norm) + ")");
      return result;
    }
    const TrimVector dx = lu.solve(-r);
    double step = 1.0;
    bool accepted = false;
    int failed = 0;  // evaluations with a non-finite residual
    for (int k = 0; k <= 30; ++k, step *= 0.5) {
      const TrimVector xn = x + step * dx;
      const TrimVector rn = residual(xn);
      if (!rn.allFinite()) {
        if (++failed == kTrimMaxFailedEvaluations) break;
        continue;
      }
      if (rn.norm() < r.norm()) {
        if (broyden) {
          BroydenUpdate(&j, step * dx, rn - r);
          updated = true;
        }
        x = xn;
        r = rn;
        accepted = true;
        break;
      }
    }
    result.iterations = it + 1;
    if (!accepted) {
      result.iterations = it;
      result.SetNotConverged(
          TerminationReason::kStalled,
          options.name + ": no step along the Newton direction reduces the residual at step " +
              std::to_string(it) + " (max |R| = " + Num(norm) +
              (failed == kTrimMaxFailedEvaluations
                   ? "; the evaluations failed down to step " + Num(step) + ")"
                   : ")"));
      return result;
    }
  }
}

}  // namespace rotoraero
