#include "solve/propagator.h"

#include <cmath>

#include <unsupported/Eigen/MatrixFunctions>

#include "core/constants.h"
#include "core/error.h"

namespace rotoraero {

namespace {

// Work matrices of at most kSmall rows live on the stack (no allocation per interval):
// the rigid flapping blade and other few-state systems.
constexpr int kSmall = 6;
template <int Max>
using Work = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, Max, Max>;

template <class M>
M Magnus(const M& A1, const M& A2, double h) {
  // Blanes, Casas, Oteo & Ros (2009) Eq. (253).
  M omega = 0.5 * h * (A1 + A2);
  omega.noalias() += (std::sqrt(3.0) / 12.0 * h * h) * (A2 * A1);
  omega.noalias() -= (std::sqrt(3.0) / 12.0 * h * h) * (A1 * A2);
  return omega;
}

// ComputePropagators with work matrices of at most Max rows (Eigen::Dynamic: any).
template <int Max>
Propagators PropagatorsWith(const LinearFunction& Bf, int n, int intervals, bool forced) {
  using M = Work<Max>;
  const double h = 2.0 * kPi / intervals;
  Propagators p;
  p.E.resize(intervals);
  if (forced) p.g.resize(intervals);
  Eigen::MatrixXd B1(n, n), B2(n, n);
  Eigen::VectorXd f1(n), f2(n);
  M A1(n, n), A2(n, n), e(n + 1, n + 1);
  M augmented = M::Zero(n + 1, n + 1);
  for (int k = 0; k < intervals; ++k) {
    double psi1, psi2;
    GaussPoints(k, intervals, &psi1, &psi2);
    Bf(psi1, &B1, forced ? &f1 : nullptr);
    Bf(psi2, &B2, forced ? &f2 : nullptr);
    A1 = B1;
    A2 = B2;
    if (!forced) {
      e = Magnus(A1, A2, h).exp();
      p.E[k] = e;
      continue;
    }
    // y = [q; 1], y' = [[B, f], [0, 0]] y: the same Magnus step (Eq. P2); its exponent's
    // last column is h/2 (f1 + f2) + sqrt(3)/12 h^2 (A2 f1 - A1 f2).
    augmented.topLeftCorner(n, n) = Magnus(A1, A2, h);
    augmented.topRightCorner(n, 1) =
        0.5 * h * (f1 + f2) + std::sqrt(3.0) / 12.0 * h * h * (A2 * f1 - A1 * f2);
    e = augmented.exp();
    p.E[k] = e.topLeftCorner(n, n);
    p.g[k] = e.topRightCorner(n, 1);
  }
  return p;
}

}  // namespace

Eigen::MatrixXd MagnusExponent(const Eigen::MatrixXd& A1, const Eigen::MatrixXd& A2, double h) {
  return Magnus(A1, A2, h);
}

Eigen::MatrixXd MagnusPropagator(const Eigen::MatrixXd& A1, const Eigen::MatrixXd& A2, double h) {
  if (A1.rows() > kSmall) return Magnus(A1, A2, h).exp();
  const Work<kSmall> a1 = A1, a2 = A2;
  const Work<kSmall> e = Magnus(a1, a2, h).exp();
  return e;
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
  if (n + 1 <= kSmall) return PropagatorsWith<kSmall>(Bf, n, intervals, forced);
  return PropagatorsWith<Eigen::Dynamic>(Bf, n, intervals, forced);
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
