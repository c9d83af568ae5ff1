#include "solve/floquet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "core/constants.h"
#include "core/error.h"

namespace rotoraero {

namespace {

FloquetResult SinglePass(const MatrixFunction& B, int n, const FloquetOptions& options) {
  FloquetResult result;
  Eigen::MatrixXd b(n, n);
  // Eq. (11) z' = D z with D = diag(B, ..., B) (Eq. 10): z stacks the columns z_i of Z
  // (column-major), so z' = D z is the matrix product Z' = B Z.
  OdeRhs rhs = [&](double psi, const Eigen::Ref<const Eigen::VectorXd>& z,
                   Eigen::Ref<Eigen::VectorXd> zdot) {
    B(psi, &b);
    Eigen::Map<const Eigen::MatrixXd> Z(z.data(), n, n);
    Eigen::Map<Eigen::MatrixXd> Zdot(zdot.data(), n, n);
    Zdot.noalias() = b * Z;
  };
  // Eq. (12): z(0) = [e_1; ...; e_n].
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd z0 = Eigen::Map<const Eigen::VectorXd>(identity.data(), n * n);
  OdeOptions ode = options.ode;
  ode.record_trajectory = false;
  const OdeResult r = Integrate(rhs, 0.0, 2.0 * kPi, z0, {}, ode);
  result.rhs_evaluations = r.summary.rhs_evaluations;
  result.steps = r.summary.steps;
  if (!r.summary.converged()) {
    result.SetFrom(r.summary, "Floquet (single pass): ");
    return result;
  }
  // Eqs. (13)-(14): Phi(2 pi) = [z_1(2 pi) ... z_n(2 pi)].
  result.transition = Eigen::Map<const Eigen::MatrixXd>(r.x_final.data(), n, n);
  result.SetConverged("");
  return result;
}

FloquetResult NPass(const MatrixFunction& B, int n, const FloquetOptions& options) {
  FloquetResult result;
  result.transition.resize(n, n);
  Eigen::MatrixXd b(n, n);
  OdeRhs rhs = [&](double psi, const Eigen::Ref<const Eigen::VectorXd>& q,
                   Eigen::Ref<Eigen::VectorXd> qdot) {
    B(psi, &b);
    qdot.noalias() = b * q;
  };
  OdeOptions ode = options.ode;
  ode.record_trajectory = false;
  for (int i = 0; i < n; ++i) {
    // Eq. (9) from the unit vector e_i gives the i-th column of Phi(2 pi).
    const OdeResult r = Integrate(rhs, 0.0, 2.0 * kPi, Eigen::VectorXd::Unit(n, i), {}, ode);
    result.rhs_evaluations += r.summary.rhs_evaluations;
    result.steps += r.summary.steps;
    if (!r.summary.converged()) {
      result.SetFrom(r.summary, fmt::format("Floquet (n pass, column {}): ", i));
      return result;
    }
    result.transition.col(i) = r.x_final;
  }
  result.SetConverged("");
  return result;
}

}  // namespace

std::vector<FloquetExponent> CharacteristicExponents(const Eigen::MatrixXd& transition) {
  std::vector<FloquetExponent> exponents;
  if (transition.size() == 0 || !transition.allFinite()) return exponents;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(transition, true);
  if (solver.info() != Eigen::Success) return exponents;
  const Eigen::VectorXcd values = solver.eigenvalues();
  const Eigen::MatrixXcd vectors = solver.eigenvectors();
  // Round-off floor of the multipliers: a backward error of about n u |Phi| in Phi.
  const double floor = static_cast<double>(transition.rows()) *
                       std::numeric_limits<double>::epsilon() * transition.norm();
  for (int i = 0; i < values.size(); ++i) {
    FloquetExponent e;
    e.multiplier = values[i];
    // Eq. (17): eta = ln(Lambda) / (2 pi), principal branch.
    e.zeta = std::log(std::abs(values[i])) / (2.0 * kPi);
    e.omega = std::arg(values[i]) / (2.0 * kPi);
    if (e.omega <= -0.5) e.omega += 1.0;
    e.eigenvector = vectors.col(i).normalized();
    e.trusted = floor < FloquetExponent::kTrustedZetaError * 2.0 * kPi * std::abs(values[i]);
    exponents.push_back(std::move(e));
  }
  std::stable_sort(exponents.begin(), exponents.end(),
                   [](const FloquetExponent& a, const FloquetExponent& b) {
                     if (a.omega != b.omega) return a.omega < b.omega;
                     return a.zeta < b.zeta;
                   });
  return exponents;
}

FloquetResult ComputeFloquet(const MatrixFunction& B, int n, const FloquetOptions& options) {
  options.Validate();
  ROTORAERO_ASSERT(n > 0);
  FloquetResult result = options.algorithm == FloquetAlgorithm::kNPass ? NPass(B, n, options)
                                                                       : SinglePass(B, n, options);
  if (!result.converged()) return result;
  if (!result.transition.allFinite()) {
    result.SetFailed(TerminationReason::kNonFinite, "Floquet: the transition matrix is not finite");
    return result;
  }
  result.exponents = CharacteristicExponents(result.transition);
  if (static_cast<int>(result.exponents.size()) != n) {
    result.SetFailed(TerminationReason::kEigensolverFailure,
                     "Floquet: the eigen-decomposition of the transition matrix failed");
  }
  return result;
}

double ExponentChange(const std::vector<FloquetExponent>& a,
                      const std::vector<FloquetExponent>& b) {
  if (a.empty() || a.size() != b.size()) return std::numeric_limits<double>::infinity();
  const std::size_t n = a.size();
  auto distance = [&](std::size_t i, std::size_t j) {
    if (b[j].multiplier == 0.0 || a[i].multiplier == 0.0) {
      return std::numeric_limits<double>::infinity();
    }
    return std::abs(std::log(a[i].multiplier / b[j].multiplier)) / (2.0 * kPi);
  };
  // Greedy matching by increasing distance.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) pairs.emplace_back(distance(i, j), i, j);
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used_a(n, false), used_b(n, false);
  double worst = 0.0;
  std::size_t matched = 0;
  for (const auto& [d, i, j] : pairs) {
    if (used_a[i] || used_b[j]) continue;
    used_a[i] = used_b[j] = true;
    worst = std::max(worst, d);
    if (++matched == n) break;
  }
  return worst;
}

}  // namespace rotoraero
