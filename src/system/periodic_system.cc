#include "system/periodic_system.h"

#include <stdexcept>
#include <string>

#include "core/error.h"
#include "system/finite_difference.h"

namespace rotoraero {

namespace {

void CheckOutput(bool ok, const char* what, int n) {
  if (!ok)
    throw std::logic_error(std::string("PeriodicSystem::Evaluate: the model returned ") + what +
                           " of the wrong size (n = " + std::to_string(n) + ")");
}

}  // namespace

void PeriodicSystem::Evaluate(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                              Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                              Eigen::MatrixXd* dFdqdot) const {
  const int n = size();
  if (q.size() != n || qdot.size() != n)
    throw UsageError("PeriodicSystem::Evaluate: q and q' must have the system's size " +
                     std::to_string(n) + ", got " + std::to_string(q.size()) + " and " +
                     std::to_string(qdot.size()));
  if (dFdq || dFdqdot) {
    DoEvaluateJacobians(psi, q, qdot, F, dFdq, dFdqdot);
  } else if (F) {
    DoEvaluate(psi, q, qdot, F);
  }
  if (F) CheckOutput(F->size() == n, "F", n);
  if (dFdq) CheckOutput(dFdq->rows() == n && dFdq->cols() == n, "dF/dq", n);
  if (dFdqdot) CheckOutput(dFdqdot->rows() == n && dFdqdot->cols() == n, "dF/dq'", n);
}

void PeriodicSystem::DoEvaluateJacobians(double psi, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qdot, Eigen::VectorXd* F,
                                         Eigen::MatrixXd* dFdq, Eigen::MatrixXd* dFdqdot) const {
  if (F) DoEvaluate(psi, q, qdot, F);
  FiniteDifferenceJacobians(*this, psi, q, qdot, dFdq, dFdqdot);
}

}  // namespace rotoraero
