// Jacobians of a PeriodicSystem by central differences of its value, the default of
// PeriodicSystem::DoEvaluateJacobians and the reference of the Jacobian checker
// (system/jacobian_check.h). Celi & Friedmann (1988) Eqs. (20)-(21) use forward
// differences with one step h; central differences are second order,
//   dF/dq_j ~ [F(q + h_j e_j, q') - F(q - h_j e_j, q')] / (2 h_j),  likewise for q',
// with h_j = step max(1, |q_j|).
#pragma once

#include <Eigen/Core>

#include "system/periodic_system.h"

namespace rotoraero {

// The step of least total error of a central difference, cbrt(machine epsilon).
inline constexpr double kCentralDifferenceStep = 6.0554544523933395e-6;

// dF/dq and dF/dq' (either may be null) by central differences of the value of `system`
// (2 n evaluations per non-null Jacobian). Throws UsageError (core/error.h) unless q and q'
// have size n and step > 0.
void FiniteDifferenceJacobians(const PeriodicSystem& system, double psi, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& qdot, Eigen::MatrixXd* dFdq,
                               Eigen::MatrixXd* dFdqdot, double step = kCentralDifferenceStep);

}  // namespace rotoraero
