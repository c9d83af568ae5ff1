// Floquet transition matrix and characteristic exponents (solve/floquet.h) on systems
// with exact answers: constant coefficients, Liouville's formula, Mathieu's equation.
#include "solve/floquet.h"

#include <cmath>
#include <complex>
#include <functional>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/constants.h"
#include "problems/textbook.h"

namespace rotoraero {
namespace {

FloquetOptions Options(Integrator method, FloquetAlgorithm algorithm, double tolerance) {
  FloquetOptions o;
  o.ode.method = method;
  o.ode.tolerance = tolerance;
  o.ode.rk4_steps = 1440;
  o.algorithm = algorithm;
  return o;
}

MatrixFunction FromSystem(const PeriodicSystem& system, long* calls) {
  return [&system, calls](double psi, Eigen::MatrixXd* B) {
    ++*calls;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
    Eigen::VectorXd F;
    system.Evaluate(psi, zero, zero, &F, B, nullptr);
  };
}

// Two damped oscillators, frequencies 0.3 and 1.7 per rev, lightly coupled.
Eigen::MatrixXd TwoOscillators() {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  A.topRightCorner(2, 2).setIdentity();
  A.bottomLeftCorner(2, 2) << -0.09, 0.02, 0.02, -2.89;
  A.bottomRightCorner(2, 2) << -0.05, 0.0, 0.0, -0.2;
  return A;
}

struct Case {
  Integrator method;
  FloquetAlgorithm algorithm;
};

class FloquetMethodsTest : public ::testing::TestWithParam<Case> {};

TEST_P(FloquetMethodsTest, ConstantCoefficientExponentsAreEigenvaluesOfA) {
  const Eigen::MatrixXd A = TwoOscillators();
  const ConstantCoefficientSystem system(A);
  long calls = 0;
  const FloquetResult r = ComputeFloquet(FromSystem(system, &calls), 4,
                                         Options(GetParam().method, GetParam().algorithm, 1e-10));
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_EQ(r.rhs_evaluations, calls);
  // Phi(2 pi) = exp(2 pi A); eta = eig(A) with Im taken mod 1.
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
  ASSERT_EQ(r.exponents.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    double best = 1e9;
    for (const FloquetExponent& e : r.exponents) {
      const double dw = e.omega - eig[i].imag();
      best = std::min(best, std::hypot(e.zeta - eig[i].real(), dw - std::round(dw)));
    }
    // Phi is accurate to ~100 e_R (Adams) or ~1e-9 (RK4, h = 2 pi/1440): so is
    // eta = ln(Lambda)/(2 pi) divided by |Lambda| ~ 0.5..1.
    EXPECT_LT(best, 1e-7) << eig[i];
  }
}

TEST_P(FloquetMethodsTest, LiouvilleDeterminant) {
  // det Phi(2 pi) = exp(int_0^2pi tr B) = exp(-2 pi tr C0) for CoupledOscillators.
  const CoupledOscillators system(3, 0.1, 0.05);
  long calls = 0;
  const FloquetResult r = ComputeFloquet(FromSystem(system, &calls), 6,
                                         Options(GetParam().method, GetParam().algorithm, 1e-10));
  ASSERT_TRUE(r.converged()) << r.message;
  const double trace_c0 = 2.0 * 0.05 * system.frequencies().sum();
  EXPECT_NEAR(r.transition.determinant() / std::exp(-2.0 * kPi * trace_c0), 1.0, 1e-6);
  std::complex<double> product = 1.0;
  for (const FloquetExponent& e : r.exponents) product *= e.multiplier;
  EXPECT_NEAR(std::log(std::abs(product)) / (2.0 * kPi), -trace_c0, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(All, FloquetMethodsTest,
                         ::testing::Values(Case{Integrator::kAdams, FloquetAlgorithm::kSinglePass},
                                           Case{Integrator::kAdams, FloquetAlgorithm::kNPass},
                                           Case{Integrator::kRk4, FloquetAlgorithm::kSinglePass},
                                           Case{Integrator::kRk4, FloquetAlgorithm::kNPass}),
                         [](const auto& p) {
                           return std::string(p.param.method == Integrator::kAdams ? "Adams"
                                                                                   : "Rk4") +
                                  (p.param.algorithm == FloquetAlgorithm::kSinglePass ? "SinglePass"
                                                                                      : "NPass");
                         });

TEST(FloquetTest, SinglePassEqualsNPass) {
  const CoupledOscillators system(4, 0.1);
  long single_calls = 0, n_calls = 0;
  const FloquetResult single =
      ComputeFloquet(FromSystem(system, &single_calls), 8,
                     Options(Integrator::kAdams, FloquetAlgorithm::kSinglePass, 1e-10));
  const FloquetResult npass =
      ComputeFloquet(FromSystem(system, &n_calls), 8,
                     Options(Integrator::kAdams, FloquetAlgorithm::kNPass, 1e-10));
  ASSERT_TRUE(single.converged() && npass.converged());
  // Both accurate to ~100 e_R relative to |Phi|.
  EXPECT_LT((single.transition - npass.transition).norm() / single.transition.norm(), 1e-7);
  // Single pass evaluates B once per step for all n columns: far fewer evaluations.
  EXPECT_EQ(single.rhs_evaluations, single_calls);
  EXPECT_EQ(npass.rhs_evaluations, n_calls);
  EXPECT_LT(2 * single.rhs_evaluations, npass.rhs_evaluations);
}

TEST(FloquetTest, AdamsMatchesRk4) {
  const CoupledOscillators system(3, 0.1);
  long calls = 0;
  const FloquetResult adams =
      ComputeFloquet(FromSystem(system, &calls), 6,
                     Options(Integrator::kAdams, FloquetAlgorithm::kSinglePass, 1e-10));
  const FloquetResult rk4 =
      ComputeFloquet(FromSystem(system, &calls), 6,
                     Options(Integrator::kRk4, FloquetAlgorithm::kSinglePass, 1e-10));
  ASSERT_TRUE(adams.converged() && rk4.converged());
  // RK4 with 1440 steps: error ~ 2 pi (h w_max)^4 / 120 ~ 1e-7 for w_max = 1.6.
  EXPECT_LT((adams.transition - rk4.transition).norm(), 1e-6);
}

TEST(CharacteristicExponentsTest, PrincipalBranch) {
  // Rotation by 2 pi 0.7 (omega = -0.3 mod 1), a decaying real mode, and Lambda = -2.
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(4, 4);
  const double t = 2.0 * kPi * 0.7, r = std::exp(-2.0 * kPi * 0.1);
  phi.topLeftCorner(2, 2) << r * std::cos(t), -r * std::sin(t), r * std::sin(t), r * std::cos(t);
  phi(2, 2) = 0.5;
  phi(3, 3) = -2.0;
  const std::vector<FloquetExponent> e = CharacteristicExponents(phi);
  ASSERT_EQ(e.size(), 4u);
  // Sorted by omega: -0.3, 0 (0.5), 0.3, 0.5 (-2).
  EXPECT_NEAR(e[0].omega, -0.3, 1e-12);
  EXPECT_NEAR(e[0].zeta, -0.1, 1e-12);
  EXPECT_NEAR(e[1].omega, 0.0, 1e-12);
  EXPECT_NEAR(e[1].zeta, std::log(0.5) / (2.0 * kPi), 1e-12);
  EXPECT_TRUE(e[1].is_real());
  EXPECT_NEAR(e[2].omega, 0.3, 1e-12);
  EXPECT_NEAR(e[3].omega, 0.5, 1e-12);
  EXPECT_NEAR(e[3].zeta, std::log(2.0) / (2.0 * kPi), 1e-12);
  for (const FloquetExponent& x : e) {
    EXPECT_NEAR(
        (phi.cast<std::complex<double>>() * x.eigenvector - x.multiplier * x.eigenvector).norm(),
        0.0, 1e-12);
    EXPECT_NEAR(x.eigenvector.norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(ExponentChange(e, e), 0.0, 1e-15);
}

TEST(FloquetTest, ExponentChangeMatchesNearest) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2, 2), b = a;
  a.diagonal() << 0.5, 0.9;
  b.diagonal() << 0.9 * std::exp(2.0 * kPi * 1e-4), 0.5;  // swapped order, one shifted
  EXPECT_NEAR(ExponentChange(CharacteristicExponents(a), CharacteristicExponents(b)), 1e-4, 1e-12);
}

// Mathieu x_tt + (a - 2 q cos 2t) x = 0, q = 1: the characteristic numbers are where
// tr Phi(2 pi) (psi = 2t) is +2 (a_0, b_2) or -2 (b_1, a_1). Reference values:
// Abramowitz & Stegun Table 20.1 (8 digits).
double MathieuTrace(double a) {
  const MathieuSystem system(a, 1.0);
  long calls = 0;
  const FloquetResult r =
      ComputeFloquet(FromSystem(system, &calls), 2,
                     Options(Integrator::kAdams, FloquetAlgorithm::kSinglePass, 1e-11));
  EXPECT_TRUE(r.converged()) << r.message;
  return r.transition.trace();
}

// Root of MathieuTrace(a) = target in [lo, hi] (Illinois regula falsi).
double MathieuBoundary(double target, double lo, double hi) {
  double flo = MathieuTrace(lo) - target, fhi = MathieuTrace(hi) - target;
  EXPECT_LT(flo * fhi, 0.0) << "no bracket in [" << lo << ", " << hi << "]";
  int side = 0;
  double mid = lo;
  for (int i = 0; i < 60; ++i) {
    mid = (lo * fhi - hi * flo) / (fhi - flo);
    const double fmid = MathieuTrace(mid) - target;
    if (std::abs(fmid) < 1e-12) break;
    if (fmid * fhi > 0.0) {
      hi = mid;
      fhi = fmid;
      if (side == -1) flo *= 0.5;
      side = -1;
    } else {
      lo = mid;
      flo = fmid;
      if (side == 1) fhi *= 0.5;
      side = 1;
    }
  }
  return mid;
}

TEST(MathieuTest, CharacteristicNumbersForQEqualsOne) {
  // Phi is accurate to ~1e-9 (e_R = 1e-11) and d tr Phi / da = O(1): a to ~1e-8.
  EXPECT_NEAR(MathieuBoundary(2.0, -0.6, -0.3), -0.45513860, 2e-7);  // a_0
  EXPECT_NEAR(MathieuBoundary(-2.0, -0.3, 0.5), -0.11024882, 2e-7);  // b_1
  EXPECT_NEAR(MathieuBoundary(-2.0, 1.5, 2.2), 1.85910807, 2e-7);    // a_1
  EXPECT_NEAR(MathieuBoundary(2.0, 3.6, 4.2), 3.91702477, 2e-7);     // b_2
}

TEST(MathieuTest, StableAndUnstableOnEitherSideOfTheBoundaries) {
  auto max_zeta = [](double a) {
    const MathieuSystem system(a, 1.0);
    long calls = 0;
    const FloquetResult r =
        ComputeFloquet(FromSystem(system, &calls), 2,
                       Options(Integrator::kAdams, FloquetAlgorithm::kSinglePass, 1e-10));
    double z = -1e9;
    for (const auto& e : r.exponents) z = std::max(z, e.zeta);
    return z;
  };
  // Hamiltonian: det Phi = 1, so stable means zeta = 0 for both exponents (to ~1e-9),
  // unstable means one zeta > 0 clearly.
  const double d = 0.02;
  EXPECT_GT(max_zeta(-0.45513860 - d), 1e-3);  // below a_0: unstable
  EXPECT_LT(max_zeta(-0.45513860 + d), 1e-7);  // a_0 < a < b_1: stable
  EXPECT_LT(max_zeta(-0.11024882 - d), 1e-7);
  EXPECT_GT(max_zeta(-0.11024882 + d), 1e-3);  // b_1 < a < a_1: unstable
  EXPECT_GT(max_zeta(1.85910807 - d), 1e-3);
  EXPECT_LT(max_zeta(1.85910807 + d), 1e-7);  // a_1 < a < b_2: stable
  EXPECT_LT(max_zeta(3.91702477 - d), 1e-7);
  EXPECT_GT(max_zeta(3.91702477 + d), 1e-4);  // b_2 < a < a_2: unstable
}

}  // namespace
}  // namespace rotoraero
