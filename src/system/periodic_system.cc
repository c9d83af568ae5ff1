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

// q and q' of the system's size n, or UsageError naming the call.
void CheckInputs(const char* call, int n, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  if (q.size() != n || qdot.size() != n)
    throw UsageError(std::string("PeriodicSystem::") + call +
                     ": q and q' must have the system's size " + std::to_string(n) + ", got " +
                     std::to_string(q.size()) + " and " + std::to_string(qdot.size()));
}

}  // namespace

void PeriodicSystem::Evaluate(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                              Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                              Eigen::MatrixXd* dFdqdot) const {
  const int n = size();
  CheckInputs("Evaluate", n, q, qdot);
  if (dFdq || dFdqdot) {
    DoEvaluateJacobians(psi, q, qdot, F, dFdq, dFdqdot);
  } else if (F) {
    DoEvaluate(psi, q, qdot, F);
  }
  if (F) CheckOutput(F->size() == n, "F", n);
  if (dFdq) CheckOutput(dFdq->rows() == n && dFdq->cols() == n, "dF/dq", n);
  if (dFdqdot) CheckOutput(dFdqdot->rows() == n && dFdqdot->cols() == n, "dF/dq'", n);
}

void PeriodicSystem::Switches(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                              Eigen::VectorXd* s) const {
  const int n = size();
  CheckInputs("Switches", n, q, qdot);
  const int m = num_switches();
  if (m == 0) {
    s->resize(0);
    return;
  }
  DoSwitches(psi, q, qdot, s);
  CheckOutput(s->size() == m, "switching functions", n);
}

void PeriodicSystem::DoSwitches(double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                Eigen::VectorXd* s) const {
  s->resize(0);
}

void PeriodicSystem::DoEvaluateJacobians(double psi, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qdot, Eigen::VectorXd* F,
                                         Eigen::MatrixXd* dFdq, Eigen::MatrixXd* dFdqdot) const {
  if (F) DoEvaluate(psi, q, qdot, F);
  FiniteDifferenceJacobians(*this, psi, q, qdot, dFdq, dFdqdot);
}

}  // namespace rotoraero
