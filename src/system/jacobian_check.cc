#include "system/jacobian_check.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/constants.h"
#include "core/error.h"

namespace rotoraero {

namespace {

double RelativeError(const Eigen::MatrixXd& J, const Eigen::MatrixXd& D) {
  const double scale = std::max(D.size() ? D.cwiseAbs().maxCoeff() : 0.0, 1.0);
  return D.size() ? (J - D).cwiseAbs().maxCoeff() / scale : 0.0;
}

}  // namespace

JacobianCheckResult CheckJacobians(const PeriodicSystem& system,
                                   const std::vector<JacobianCheckPoint>& points, double step) {
  JacobianCheckResult r;
  Eigen::MatrixXd J, Jd, D, Dd;
  for (const JacobianCheckPoint& p : points) {
    system.Evaluate(p.psi, p.q, p.qdot, nullptr, &J, &Jd);
    FiniteDifferenceJacobians(system, p.psi, p.q, p.qdot, &D, &Dd, step);
    r.dFdq_error = std::max(r.dFdq_error, RelativeError(J, D));
    r.dFdqdot_error = std::max(r.dFdqdot_error, RelativeError(Jd, Dd));
  }
  r.max_relative_error = std::max(r.dFdq_error, r.dFdqdot_error);
  return r;
}

std::vector<JacobianCheckPoint> JacobianCheckPoints(int size, int count, double amplitude,
                                                    unsigned seed) {
  if (size < 1 || count < 1) throw UsageError("JacobianCheckPoints: size and count must be >= 1");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  std::vector<JacobianCheckPoint> points(count);
  for (int k = 0; k < count; ++k) {
    points[k].psi = 2.0 * kPi * k / count;
    points[k].q.resize(size);
    points[k].qdot.resize(size);
    for (int i = 0; i < size; ++i) points[k].q(i) = u(rng);
    for (int i = 0; i < size; ++i) points[k].qdot(i) = u(rng);
  }
  return points;
}

}  // namespace rotoraero
