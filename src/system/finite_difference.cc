#include "system/finite_difference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace rotoraero {

namespace {

// Columns of dF/dx, x = q (part 0) or q' (part 1), by central differences.
void Differences(const PeriodicSystem& system, double psi, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& qdot, int part, double step, Eigen::MatrixXd* J) {
  const int n = static_cast<int>(q.size());
  J->resize(n, n);
  Eigen::VectorXd x[2] = {q, qdot}, fp, fm;
  for (int j = 0; j < n; ++j) {
    const double x0 = x[part](j), h = step * std::max(1.0, std::abs(x0));
    x[part](j) = x0 + h;
    system.Evaluate(psi, x[0], x[1], &fp, nullptr, nullptr);
    x[part](j) = x0 - h;
    system.Evaluate(psi, x[0], x[1], &fm, nullptr, nullptr);
    x[part](j) = x0;
    J->col(j) = (fp - fm) / (2.0 * h);
  }
}

}  // namespace

void FiniteDifferenceJacobians(const PeriodicSystem& system, double psi, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& qdot, Eigen::MatrixXd* dFdq,
                               Eigen::MatrixXd* dFdqdot, double step) {
  const int n = system.size();
  if (q.size() != n || qdot.size() != n)
    throw UsageError("FiniteDifferenceJacobians: q and q' must have the system's size " +
                     std::to_string(n));
  if (!(step > 0.0))
    throw UsageError("FiniteDifferenceJacobians: the step must be > 0, got " +
                     std::to_string(step));
  if (dFdq) Differences(system, psi, q, qdot, 0, step, dFdq);
  if (dFdqdot) Differences(system, psi, q, qdot, 1, step, dFdqdot);
}

}  // namespace rotoraero
