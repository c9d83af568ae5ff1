// Checks a model's Jacobians against central differences of its value
// (system/finite_difference.h): the test every new PeriodicSystem should pass
// (docs/architecture.md, "Adding a model").
#pragma once

#include <vector>

#include <Eigen/Core>

#include "system/finite_difference.h"
#include "system/periodic_system.h"

namespace rotoraero {

// One state at which to compare.
struct JacobianCheckPoint {
  double psi = 0.0;
  Eigen::VectorXd q, qdot;
};

struct JacobianCheckResult {
  // max |J - D| / max(max |D|, 1) over the entries of each Jacobian, J the model's and D
  // the central differences; the largest of the two.
  double dFdq_error = 0.0;
  double dFdqdot_error = 0.0;
  double max_relative_error = 0.0;
};

// The model's Jacobians (Evaluate) against FiniteDifferenceJacobians at every point.
// Throws UsageError for a point whose sizes are not the model's.
JacobianCheckResult CheckJacobians(const PeriodicSystem& system,
                                   const std::vector<JacobianCheckPoint>& points,
                                   double step = kCentralDifferenceStep);

// `count` points at psi = 2 pi k / count with q, q' of entries uniformly in
// [-amplitude, amplitude] (a fixed seed: reproducible).
std::vector<JacobianCheckPoint> JacobianCheckPoints(int size, int count, double amplitude,
                                                    unsigned seed = 1);

}  // namespace rotoraero
