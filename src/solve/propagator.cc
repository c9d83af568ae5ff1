#include "solve/propagator.h"

#include <cmath>

#include <unsupported/Eigen/MatrixFunctions>

#include "core/constants.h"
#include "core/error.h"

namespace rotoraero {

Eigen::MatrixXd MagnusExponent(const Eigen::MatrixXd& A1, const Eigen::MatrixXd& A2, double h) {
  // Blanes, Casas, Oteo & Ros (2009) Eq. (253).
  Eigen::MatrixXd omega = 0.5 * h * (A1 + A2);
  omega.noalias() += (std::sqrt(3.0) / 12.0 * h * h) * (A2 * A1);
  omega.noalias() -= (std::sqrt(3.0) / 12.0 * h * h) * (A1 * A2);
  return omega;
}

void GaussPoints(int k, int intervals, double* psi1, double* psi2) {
  const double h = 2.0 * kPi / intervals, c = std::sqrt(3.0) / 6.0;
  *psi1 = (k + 0.5 - c) * h;
  *psi2 = (k + 0.5 + c) * h;
}

Eigen::MatrixXd Propagators::Monodromy() const {
  ROTORAERO_ASSERT(!E.empty());
  Eigen::MatrixXd phi = E.front();
  for (std::size_t k = 1; k < E.size(); ++k) phi = E[k] * phi;
  return phi;
}

std::vector<Eigen::VectorXd> Propagators::March(const Eigen::VectorXd& q0) const {
  std::vector<Eigen::VectorXd> q{q0};
  q.reserve(E.size() + 1);
  for (std::size_t k = 0; k < E.size(); ++k) {
    Eigen::VectorXd next = E[k] * q.back();
    if (!g.empty()) next += g[k];
    q.push_back(std::move(next));
  }
  return q;
}

Propagators ComputePropagators(const LinearFunction& Bf, int n, int intervals, bool forced) {
  ROTORAERO_ASSERT(n > 0 && intervals > 0);
  const double h = 2.0 * kPi / intervals;
  Propagators p;
  p.E.resize(intervals);
  if (forced) p.g.resize(intervals);
  Eigen::MatrixXd A1(n, n), A2(n, n);
  Eigen::VectorXd f1(n), f2(n);
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (int k = 0; k < intervals; ++k) {
    double psi1, psi2;
    GaussPoints(k, intervals, &psi1, &psi2);
    Bf(psi1, &A1, forced ? &f1 : nullptr);
    Bf(psi2, &A2, forced ? &f2 : nullptr);
    if (!forced) {
      p.E[k] = MagnusExponent(A1, A2, h).exp();
      continue;
    }
    // y = [q; 1], y' = [[B, f], [0, 0]] y: the same Magnus step (Eq. P2); its exponent's
    // last column is h/2 (f1 + f2) + sqrt(3)/12 h^2 (A2 f1 - A1 f2).
    augmented.topLeftCorner(n, n) = MagnusExponent(A1, A2, h);
    augmented.topRightCorner(n, 1) =
        0.5 * h * (f1 + f2) + std::sqrt(3.0) / 12.0 * h * h * (A2 * f1 - A1 * f2);
    const Eigen::MatrixXd e = augmented.exp();
    p.E[k] = e.topLeftCorner(n, n);
    p.g[k] = e.topRightCorner(n, 1);
  }
  return p;
}

FloquetResult MagnusFloquet(const MatrixFunction& B, int n, int intervals) {
  FloquetResult result;
  const Propagators p = ComputePropagators(
      [&](double psi, Eigen::MatrixXd* b, Eigen::VectorXd*) { B(psi, b); }, n, intervals, false);
  result.rhs_evaluations = 2L * intervals;
  result.steps = intervals;
  result.transition = p.Monodromy();
  if (!result.transition.allFinite()) {
    result.SetFailed(TerminationReason::kNonFinite,
                     "Floquet (propagators): the transition matrix is not finite");
    return result;
  }
  result.exponents = CharacteristicExponents(result.transition);
  if (static_cast<int>(result.exponents.size()) != n) {
    result.SetFailed(TerminationReason::kEigensolverFailure,
                     "Floquet (propagators): the eigen-decomposition of the transition matrix "
                     "failed");
    return result;
  }
  result.SetConverged("");
  return result;
}

}  // namespace rotoraero
