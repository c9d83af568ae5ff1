// Floquet analysis of q' = B(psi) q, B periodic with period 2 pi (Celi & Friedmann
// (1988) Eqs. 9-14 and 17):
//  - single pass: the n columns of Phi are integrated together as one n^2 system
//    Z' = B Z, Z(0) = I (Eqs. 10-14), coding only the n x n matrix B;
//  - n pass: the classic algorithm, Eq. (9) integrated n times from the unit vectors.
#pragma once

#include <complex>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/solver_summary.h"
#include "solve/ode.h"

namespace rotoraero {

// B(psi), n x n. One call per right-hand side evaluation of Eq. (9) or Eq. (11).
using MatrixFunction = std::function<void(double psi, Eigen::MatrixXd* B)>;

enum class FloquetAlgorithm { kSinglePass, kNPass };

struct FloquetOptions {
  OdeOptions ode;
  FloquetAlgorithm algorithm = FloquetAlgorithm::kSinglePass;
  void Validate() const { ode.Validate(); }
};

// One eigenvalue Lambda of Phi(2 pi) and its characteristic exponent
// eta = ln(Lambda) / (2 pi) = zeta + i omega (Eq. 17), principal branch:
// omega = arg(Lambda) / (2 pi) in (-1/2, 1/2]. The true frequency is omega + j for an
// unknown integer j (see mode_identification.h).
struct FloquetExponent {
  std::complex<double> multiplier;  // Lambda
  double zeta = 0.0;                // damping, per rev: stable if < 0
  double omega = 0.0;               // frequency mod 1, per rev
  Eigen::VectorXcd eigenvector;     // Phi v = Lambda v, |v| = 1
  // False when round-off in Phi alone could move zeta by more than kTrustedZetaError:
  // n u |Phi|_F / (2 pi |Lambda|) > kTrustedZetaError (u the unit round-off; a heavily
  // damped mode's multiplier is lost against the dominant ones, docs/solvers.md).
  bool trusted = true;
  static constexpr double kTrustedZetaError = 1e-6;
  std::complex<double> exponent() const { return {zeta, omega}; }
  bool is_real() const { return multiplier.imag() == 0.0; }
};

// converged(): Phi(2 pi) and its n exponents computed (message ""); otherwise kFailed
// with the integration's reason (solve/ode.h), kNonFinite (Phi not finite) or
// kEigensolverFailure.
struct FloquetResult : SolverSummary {
  Eigen::MatrixXd transition;              // Phi(2 pi)
  std::vector<FloquetExponent> exponents;  // ascending omega, then zeta
  long rhs_evaluations = 0;                // of Eq. (11) (single pass) or Eq. (9), summed (n pass)
  long steps = 0;
};

// Phi(2 pi) of q' = B(psi) q, q of size n, and its characteristic exponents.
FloquetResult ComputeFloquet(const MatrixFunction& B, int n, const FloquetOptions& options);

// Eigen-decomposition of a transition matrix Phi(2 pi) into characteristic exponents.
std::vector<FloquetExponent> CharacteristicExponents(const Eigen::MatrixXd& transition);

// Largest |eta_a - eta_b| over a nearest-neighbour matching of two exponent sets (by
// the branch-free distance |ln(Lambda_a / Lambda_b)| / (2 pi)); infinity if the sizes
// differ or either is empty.
double ExponentChange(const std::vector<FloquetExponent>& a, const std::vector<FloquetExponent>& b);

}  // namespace rotoraero
