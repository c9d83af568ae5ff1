// Quasilinearization (solve/quasilinearization.h), Celi & Friedmann Eqs. (3)-(17), on a
// manufactured nonlinear periodic system with an exact periodic solution.
#include "solve/quasilinearization.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/constants.h"
#include "core/error.h"
#include "problems/textbook.h"

namespace rotoraero {
namespace {

// The paper's integration of Eqs. (6) and (11), no sampling, no predictive stop.
QuasilinearizationOptions Options(Integrator method, double tolerance, double ql_tolerance) {
  QuasilinearizationOptions o;
  o.method = SolutionMethod::kIntegrate;
  o.samples = 0;
  o.predictive_stop = false;
  o.ode.method = method;
  o.ode.tolerance = tolerance;
  o.ode.rk4_steps = 720;
  o.tolerance = ql_tolerance;
  o.max_iterations = 12;
  return o;
}

double MaxError(const QuasilinearizationReport& r, const ManufacturedDuffing& system) {
  double err = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double psi = 2.0 * kPi * i / 200.0;
    err = std::max(err, (r.q(psi) - system.Exact(psi)).lpNorm<Eigen::Infinity>());
  }
  return err;
}

class QuasilinearizationMethodsTest : public ::testing::TestWithParam<Integrator> {};

TEST_P(QuasilinearizationMethodsTest, ConvergesToTheManufacturedSolution) {
  const ManufacturedDuffing system;  // implicit: dF/dq' != 0
  const QuasilinearizationReport r = SolvePeriodicResponse(system, Options(GetParam(), 1e-9, 1e-6));
  ASSERT_TRUE(r.converged()) << r.FullReport();
  EXPECT_LE(r.iterations(), 8) << r.FullReport();
  // The response converges to the exact periodic solution to ~100 e_R.
  EXPECT_LT(MaxError(r, system), 1e-6) << r.FullReport();
  // q and q' also agree at an azimuth outside [0, 2 pi] (periodic accessor).
  EXPECT_LT((r.q(2.0 * kPi + 1.0) - system.Exact(1.0)).norm(), 1e-6);
  EXPECT_NEAR(r.qdot(1.0)[0], system.Exact(1.0)[1], 1e-5);
  // Every iteration is reported, with its costs.
  ASSERT_EQ(r.history.size(), static_cast<std::size_t>(r.iterations()));
  // One Evaluate per RHS, and after the last iteration the linearization at
  // kLinearizationSamples azimuths for the mode identification and trace check.
  const long table = QuasilinearizationReport::kLinearizationSamples;
  for (const auto& it : r.history) {
    EXPECT_GT(it.function_evaluations, 0);
    const bool last = it.iteration + 1 == r.iterations();
    EXPECT_EQ(it.function_evaluations + (last ? table : 0), it.model_evaluations);
    EXPECT_GE(it.seconds, 0.0);
    EXPECT_EQ(it.exponents.size(), 2u);
  }
  EXPECT_EQ(r.function_evaluations() + table, r.model_evaluations());
  EXPECT_EQ(r.linearization.dimension(), 4);
  EXPECT_TRUE(std::isinf(r.history[0].exponent_change));
}

INSTANTIATE_TEST_SUITE_P(Methods, QuasilinearizationMethodsTest,
                         ::testing::Values(Integrator::kAdams, Integrator::kRk4),
                         [](const auto& p) {
                           return p.param == Integrator::kAdams ? "Adams" : "Rk4";
                         });

TEST(QuasilinearizationTest, ConvergesQuadratically) {
  const ManufacturedDuffing system;
  const QuasilinearizationOptions o = Options(Integrator::kAdams, 1e-11, 1e-8);
  const QuasilinearizationReport r = SolvePeriodicResponse(system, o);
  ASSERT_TRUE(r.converged()) << r.FullReport();
  // Newton's method in function space: e_{k+1} ~ C e_k^2. Above the integration noise
  // floor (~1e-10 at e_R = 1e-11) every change is below 5 (previous change)^2, and the
  // last ones fall from ~1e-2 to ~1e-4 to ~1e-9.
  int checked = 0;
  for (std::size_t k = 2; k < r.history.size(); ++k) {
    const double prev = r.history[k - 1].response_change, cur = r.history[k].response_change;
    if (cur < 1e-9) break;
    EXPECT_LT(cur, 5.0 * prev * prev) << k << "\n" << r.FullReport();
    ++checked;
  }
  EXPECT_GE(checked, 3) << r.FullReport();
  EXPECT_LT(MaxError(r, system), 1e-8) << r.FullReport();
}

TEST(QuasilinearizationTest, FinalExponentsAreThoseOfTheLinearizationAboutTheSolution) {
  const ManufacturedDuffing system;
  const QuasilinearizationReport r =
      SolvePeriodicResponse(system, Options(Integrator::kAdams, 1e-10, 1e-7));
  ASSERT_TRUE(r.converged()) << r.FullReport();
  // Liouville for B = [I - dF/dq']^{-1} dF/dq: tr B = -c / (1 + alpha), so
  // zeta_1 + zeta_2 = -c / (1 + alpha).
  const auto& e = r.exponents();
  ASSERT_EQ(e.size(), 2u);
  const DuffingParameters& p = system.parameters();
  EXPECT_NEAR(e[0].zeta + e[1].zeta, -p.c / (1.0 + p.alpha), 1e-8);
  EXPECT_TRUE(r.floquet.converged());
}

TEST(QuasilinearizationTest, SinglePassAndNPassGiveTheSameHistory) {
  const ManufacturedDuffing system;
  QuasilinearizationOptions o = Options(Integrator::kAdams, 1e-10, 1e-7);
  const QuasilinearizationReport single = SolvePeriodicResponse(system, o);
  o.floquet = FloquetAlgorithm::kNPass;
  const QuasilinearizationReport npass = SolvePeriodicResponse(system, o);
  ASSERT_TRUE(single.converged() && npass.converged());
  EXPECT_EQ(single.iterations(), npass.iterations());
  EXPECT_NEAR(single.exponents()[0].zeta, npass.exponents()[0].zeta, 1e-8);
  EXPECT_LT((single.q(2.0) - npass.q(2.0)).norm(), 1e-8);
}

TEST(QuasilinearizationTest, NonConvergenceIsAReportWithHistory) {
  const ManufacturedDuffing system;
  QuasilinearizationOptions o = Options(Integrator::kAdams, 1e-8, 1e-6);
  o.max_iterations = 1;
  const QuasilinearizationReport r = SolvePeriodicResponse(system, o);
  EXPECT_FALSE(r.converged());
  ASSERT_EQ(r.history.size(), 1u);
  EXPECT_EQ(r.termination, Termination::kNotConverged) << r.BriefReport();
  EXPECT_EQ(r.reason, TerminationReason::kIterationLimit) << r.BriefReport();
  EXPECT_FALSE(r.response.empty());  // the last iterate is still available
  EXPECT_EQ(r.q(0.0).size(), 2);
  EXPECT_FALSE(r.FullReport().empty());
}

// The stored linearization is the B of the last Floquet analysis, i.e. about q^k, not
// about the new response q^{k+1}: with one iteration from q^0 = 0 and samples = 0 it is
// the Jacobian about the zero state.
TEST(QuasilinearizationTest, StoredLinearizationIsAboutTheIterateItWasTakenAbout) {
  const ManufacturedDuffing system;
  QuasilinearizationOptions o = Options(Integrator::kAdams, 1e-8, 1e-6);
  o.max_iterations = 1;
  o.samples = 0;
  const QuasilinearizationReport r = SolvePeriodicResponse(system, o);
  const int n = system.size();
  ASSERT_EQ(r.linearization.dimension(), n * n);
  double gap_to_new_response = 0.0;
  for (int j = 0; j < r.linearization.samples(); ++j) {
    const double psi = 2.0 * kPi * j / r.linearization.samples();
    auto b = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
      Eigen::VectorXd F;
      Eigen::MatrixXd dq, dqd;
      system.Evaluate(psi, q, qd, &F, &dq, &dqd);
      return Eigen::MatrixXd((Eigen::MatrixXd::Identity(n, n) - dqd).lu().solve(dq));
    };
    const Eigen::VectorXd sample = r.linearization.Sample(j);
    const Eigen::Map<const Eigen::MatrixXd> stored(sample.data(), n, n);
    EXPECT_LT((stored - b(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n))).norm(), 1e-12);
    gap_to_new_response = std::max(gap_to_new_response, (stored - b(r.q(psi), r.qdot(psi))).norm());
  }
  EXPECT_GT(gap_to_new_response, 1e-3);  // the test can tell the two apart
}

TEST(QuasilinearizationTest, LinearSystemConvergesInTwoIterations) {
  // Linear: the first iterate is already the periodic solution; the second confirms it.
  DuffingParameters p;
  p.eps = 0.0;
  const ManufacturedDuffing system(p);
  const QuasilinearizationReport r =
      SolvePeriodicResponse(system, Options(Integrator::kAdams, 1e-10, 1e-6));
  ASSERT_TRUE(r.converged()) << r.FullReport();
  EXPECT_EQ(r.iterations(), 2);
  EXPECT_LT(MaxError(r, system), 1e-7);
}

TEST(QuasilinearizationTest, InitialGuessFromAConvergedSolution) {
  const ManufacturedDuffing system;
  const QuasilinearizationOptions o = Options(Integrator::kAdams, 1e-10, 1e-6);
  const QuasilinearizationReport first = SolvePeriodicResponse(system, o);
  ASSERT_TRUE(first.converged());
  const QuasilinearizationReport again = SolvePeriodicResponse(system, o, &first.response);
  ASSERT_TRUE(again.converged()) << again.FullReport();
  EXPECT_EQ(again.iterations(), 2);
  EXPECT_LT(again.history[0].response_change, 1e-6);
}

TEST(QuasilinearizationTest, SingularMonodromyIsReported) {
  // x'' + x = 1: Phi(2 pi) = I, no isolated periodic solution (x = 1 + any 2 pi-periodic
  // free oscillation).
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -1, 0;
  const ConstantCoefficientSystem system(A, Eigen::Vector2d(0, 1));
  const QuasilinearizationReport r =
      SolvePeriodicResponse(system, Options(Integrator::kAdams, 1e-6, 1e-6));
  EXPECT_FALSE(r.converged());
  EXPECT_EQ(r.termination, Termination::kFailed) << r.BriefReport();
  EXPECT_EQ(r.reason, TerminationReason::kSingularMatrix) << r.BriefReport();
  EXPECT_NE(r.message.find("I - Phi(2 pi) is singular"), std::string::npos) << r.message;
  EXPECT_EQ(r.history.size(), 1u);
}

// A change of scale of the coordinates, p = D^-1 q with D diagonal, keeps the multipliers
// of Phi and moves the smallest singular value of I - Phi at will: Eq. (16) is judged on
// the multipliers (docs/solvers.md, "Is I - Phi singular?").
Eigen::MatrixXd Scaled(const Eigen::MatrixXd& A, const Eigen::VectorXd& d) {
  return d.cwiseInverse().asDiagonal() * A * d.asDiagonal();
}

TEST(QuasilinearizationTest, BadlyScaledCoordinatesAreNotSingular) {
  // x'' + 0.1 x' + 1.105 x = 1 in p = (x, 1e6 x'): multipliers exp(2 pi (-0.05 +- 1.05 i)),
  // far from 1; periodic solution x = 1 / 1.105, x' = 0.
  Eigen::MatrixXd A0(2, 2);
  A0 << 0, 1, -1.105, -0.1;
  const Eigen::Vector2d d(1.0, 1e-6);
  const Eigen::MatrixXd A = Scaled(A0, d);
  const Eigen::VectorXd c = d.cwiseInverse().asDiagonal() * Eigen::Vector2d(0, 1);
  const ConstantCoefficientSystem system(A, c);
  // The smallest singular value of I - Phi is below 2e-5, the floor the propagator
  // method used to apply to it (100 x its default accuracy 2e-7).
  const Eigen::MatrixXd phi = (2.0 * kPi * A).exp();
  EXPECT_LT(
      Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::Matrix2d::Identity() - phi).singularValues()(1),
      1e-5);
  for (SolutionMethod method : {SolutionMethod::kPropagator, SolutionMethod::kIntegrate}) {
    QuasilinearizationOptions o = Options(Integrator::kAdams, 1e-10, 1e-6);
    o.method = method;
    if (method == SolutionMethod::kPropagator) o.samples = 64;
    const QuasilinearizationReport r = SolvePeriodicResponse(system, o);
    ASSERT_TRUE(r.converged()) << r.FullReport();
    EXPECT_NEAR(r.q(1.0)(0), 1.0 / 1.105, 1e-7);
    EXPECT_NEAR(r.q(1.0)(1) * 1e-6, 0.0, 1e-7);  // x'
  }
}

TEST(QuasilinearizationTest, SingularMonodromyIsReportedInAnyScaling) {
  // x'' + x = 1 as in SingularMonodromyIsReported, by propagators, unscaled and in
  // p = (x, 1e6 x'): the multipliers are 1 in both.
  Eigen::MatrixXd A0(2, 2);
  A0 << 0, 1, -1, 0;
  for (double scale : {1.0, 1e-6}) {
    const Eigen::Vector2d d(1.0, scale);
    const ConstantCoefficientSystem system(Scaled(A0, d),
                                           d.cwiseInverse().asDiagonal() * Eigen::Vector2d(0, 1));
    QuasilinearizationOptions o = Options(Integrator::kAdams, 1e-10, 1e-6);
    o.method = SolutionMethod::kPropagator;
    o.samples = 64;
    const QuasilinearizationReport r = SolvePeriodicResponse(system, o);
    EXPECT_EQ(r.termination, Termination::kFailed) << r.BriefReport();
    EXPECT_EQ(r.reason, TerminationReason::kSingularMatrix) << r.BriefReport();
    EXPECT_NE(r.message.find("the multiplier 1"), std::string::npos) << r.message;
    EXPECT_EQ(r.history.size(), 1u);
  }
}

// A scalar system whose loads switch where s = sin psi + 1/2 changes sign: chi = 1 for
// 7 pi / 6 < psi < 11 pi / 6, else 0.
class SineSwitched : public PeriodicSystemWithJacobians {
 public:
  int size() const override { return 1; }
  int num_switches() const override { return 1; }
  static double Chi(double psi) { return std::sin(psi) + 0.5 < 0.0 ? 1.0 : 0.0; }

 protected:
  void DoSwitches(double psi, const Eigen::VectorXd&, const Eigen::VectorXd&,
                  Eigen::VectorXd* s) const override {
    *s = Eigen::VectorXd::Constant(1, std::sin(psi) + 0.5);
  }
};

// q' = -(1 + chi) q + chi, chi = 1 where the switching function s = sin psi + 1/2 is
// negative (7 pi / 6 < psi < 11 pi / 6), else 0: B and f jump at both ends. The exponent
// is the mean of B, -1 - 1/3, and the periodic solution is piecewise exponential.
class SwitchedDecay : public SineSwitched {
 public:
  static constexpr double kA = 7.0 * kPi / 6.0, kB = 11.0 * kPi / 6.0;
  static double Exact(double psi) {
    const double e2 = std::exp(-2.0 * (kB - kA)), tail = std::exp(-(2.0 * kPi - kB));
    const double q0 = tail * 0.5 * (1.0 - e2) / (1.0 - tail * std::exp(-kA) * e2);
    const double qa = q0 * std::exp(-kA);
    if (psi <= kA) return q0 * std::exp(-psi);
    if (psi <= kB) return 0.5 + (qa - 0.5) * std::exp(-2.0 * (psi - kA));
    return (0.5 + (qa - 0.5) * e2) * std::exp(-(psi - kB));
  }

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd&,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override {
    const double chi = Chi(psi);
    if (F) *F = Eigen::VectorXd::Constant(1, -(1.0 + chi) * q(0) + chi);
    if (dFdq) *dFdq = Eigen::MatrixXd::Constant(1, 1, -(1.0 + chi));
    if (dFdqdot) *dFdqdot = Eigen::MatrixXd::Zero(1, 1);
  }
};

// The tabulated linearization with its jumps located (docs/solvers.md Eq. P6) is exact
// to round-off on this piecewise-constant B and f: the jumps are found to 1e-12, the
// remainder is constant, and the propagators end intervals at the jumps; the response,
// whose rate jumps there, is interpolated with those jumps (Eq. P7). Without, the
// trigonometric interpolants of the steps and kinks converge only like 1/N.
TEST(QuasilinearizationTest, JumpsOfTheModelAreLocated) {
  const SwitchedDecay system;
  for (bool locate : {true, false}) {
    QuasilinearizationOptions o;  // the default propagators, over a 64-sample table
    o.jump_samples = 0;
    o.locate_jumps = locate;
    const QuasilinearizationReport r = SolvePeriodicResponse(system, o);
    ASSERT_TRUE(r.converged()) << r.FullReport();
    ASSERT_EQ(r.floquet.exponents.size(), 1u);
    const double exponent_error = std::abs(r.floquet.exponents[0].zeta + 4.0 / 3.0);
    double q_error = 0.0, between = 0.0;
    for (int i = 0; i < 64; ++i) {
      const double psi = 2.0 * kPi * i / 64.0;
      q_error = std::max(q_error, std::abs(r.q(psi)(0) - SwitchedDecay::Exact(psi)));
      const double mid = psi + kPi / 64.0;  // between the stored samples
      between = std::max(between, std::abs(r.q(mid)(0) - SwitchedDecay::Exact(mid)));
    }
    if (locate) {
      EXPECT_LT(exponent_error, 1e-10);
      EXPECT_LT(q_error, 1e-9);
      // The stored response with its rate's jumps (Eq. P7): a C1 remainder, measured
      // 3.9e-4 between the samples against 1.4e-2 without.
      EXPECT_LT(between, 1e-3) << between;
    } else {
      EXPECT_GT(exponent_error, 1e-4);
      EXPECT_GT(q_error, 1e-4);
      EXPECT_GT(between, 1e-2);
    }
  }
}

// q' = -q + cos psi + chi / 2, chi = 1 where the switching function s = q - 1/5 is
// positive: f jumps where q crosses 1/5, so the jumps move with q.
class StateSwitchedDecay : public PeriodicSystemWithJacobians {
 public:
  int size() const override { return 1; }
  int num_switches() const override { return 1; }

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd&,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override {
    const double chi = q(0) - 0.2 < 0.0 ? 0.0 : 1.0;
    if (F) *F = Eigen::VectorXd::Constant(1, -q(0) + std::cos(psi) + 0.5 * chi);
    if (dFdq) *dFdq = Eigen::MatrixXd::Constant(1, 1, -1.0);
    if (dFdqdot) *dFdqdot = Eigen::MatrixXd::Zero(1, 1);
  }
  void DoSwitches(double, const Eigen::VectorXd& q, const Eigen::VectorXd&,
                  Eigen::VectorXd* s) const override {
    *s = Eigen::VectorXd::Constant(1, q(0) - 0.2);
  }
};

// Eq. (P8): without the state maps of the moving jumps the iteration converges linearly
// (measured ratio 0.44 at N = 64 to 512; a fine-grid re-derivation in numpy gives 0.43),
// with them quadratically: to 1e-10 in 7 iterations instead of 29. The two responses
// differ by the error of the maps' reference q^k(psi_c), which is the interpolant's.
TEST(QuasilinearizationTest, MovingJumpsConvergeQuadratically) {
  const StateSwitchedDecay system;
  QuasilinearizationReport r[2];
  for (int move = 0; move < 2; ++move) {
    QuasilinearizationOptions o;
    o.tolerance = 1e-10;
    o.max_iterations = 40;
    o.predictive_stop = false;
    o.jump_samples = 0;
    o.move_jumps = move == 1;
    r[move] = SolvePeriodicResponse(system, o);
    ASSERT_TRUE(r[move].converged()) << r[move].FullReport();
    EXPECT_NEAR(r[move].floquet.exponents[0].zeta, -1.0, 1e-12);
  }
  EXPECT_GT(r[0].history.size(), 20u);
  EXPECT_LE(r[1].history.size(), 8u);
  double diff = 0.0;
  for (double psi = 0.0; psi < 2.0 * kPi; psi += 0.01)
    diff = std::max(diff, std::abs(r[1].q(psi)(0) - r[0].q(psi)(0)));
  EXPECT_LT(diff, 1e-4);  // measured 5.5e-5, below the interpolant's own error (Eq. P7)
}

// Where the model jumps along q^0, the table and the stored response use jump_samples
// (default 128); where it does not, or the jumps are not located, `samples`.
TEST(QuasilinearizationTest, JumpSamplesWhereTheModelJumps) {
  const SwitchedDecay system;
  for (bool locate : {true, false}) {
    QuasilinearizationOptions o;
    o.locate_jumps = locate;
    const QuasilinearizationReport r = SolvePeriodicResponse(system, o);
    ASSERT_TRUE(r.converged()) << r.FullReport();
    EXPECT_EQ(r.response.samples(), locate ? 128 : 64);
    if (locate) {
      EXPECT_NEAR(r.floquet.exponents[0].zeta, -4.0 / 3.0, 1e-10);
    }
  }
}

// q' = -(1 + chi) q - q^3 + 2 chi + cos psi, chi as in SwitchedDecay: B and f jump at
// fixed azimuths, and the cubic term makes the iteration take several Newton steps.
class SwitchedCubicDecay : public SineSwitched {
 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd&,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override {
    const double chi = Chi(psi), x = q(0);
    if (F)
      *F = Eigen::VectorXd::Constant(1, -(1.0 + chi) * x - x * x * x + 2.0 * chi + std::cos(psi));
    if (dFdq) *dFdq = Eigen::MatrixXd::Constant(1, 1, -(1.0 + chi) - 3.0 * x * x);
    if (dFdqdot) *dFdqdot = Eigen::MatrixXd::Zero(1, 1);
  }
};

// The plain-table start (docs/solvers.md "Plain-table start"): the first iterations on
// the plain 64-sample table, flagged, without the jump evaluations; then the full table
// (128 samples and the jumps) to the same fixed point as the rigid start, within the
// tolerance; at least two full iterations.
TEST(QuasilinearizationTest, PlainTableStartEndsAtTheFullTablesFixedPoint) {
  const SwitchedCubicDecay system;
  QuasilinearizationReport r[2];
  for (int plain = 0; plain < 2; ++plain) {
    QuasilinearizationOptions o;
    o.tolerance = 1e-10;
    o.plain_start = plain == 1 ? 0.5 : 0.0;
    r[plain] = SolvePeriodicResponse(system, o);
    ASSERT_TRUE(r[plain].converged()) << r[plain].FullReport();
    EXPECT_EQ(r[plain].response.samples(), 128);
  }
  for (const QuasilinearizationIteration& it : r[0].history) EXPECT_FALSE(it.plain_start);
  std::size_t starts = 0;
  while (starts < r[1].history.size() && r[1].history[starts].plain_start) {
    EXPECT_EQ(r[1].history[starts].model_evaluations, 64);
    EXPECT_EQ(r[1].history[starts].intervals, 64);
    ++starts;
  }
  EXPECT_GE(starts, 1u);
  EXPECT_LE(starts, static_cast<std::size_t>(QuasilinearizationOptions::kMaxPlainStartIterations));
  ASSERT_GE(r[1].history.size(), starts + 2);
  for (std::size_t i = starts; i < r[1].history.size(); ++i) {
    EXPECT_FALSE(r[1].history[i].plain_start);
    EXPECT_GT(r[1].history[i].model_evaluations, 128);  // the table and the jumps
  }
  double diff = 0.0;
  for (double psi = 0.0; psi < 2.0 * kPi; psi += 0.01)
    diff = std::max(diff, std::abs(r[1].q(psi)(0) - r[0].q(psi)(0)));
  EXPECT_LT(diff, 1e-9);
  EXPECT_NEAR(r[1].floquet.exponents[0].zeta, r[0].floquet.exponents[0].zeta, 1e-9);
}

// q' = (chi - 21/64) q + 1, chi as in SwitchedDecay: 21 of the 64 table samples have
// chi = 1, so the plain table's B has mean zero and Phi(2 pi) = 1 (Eq. 16 singular),
// while the exact mean is 1/3 - 21/64 = 1/192 per rev. The failed start is abandoned:
// the solve begins again from the rigid blade on the full table and says so.
class PlainTableSingular : public SineSwitched {
 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd&,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override {
    const double b = Chi(psi) - 21.0 / 64.0;
    if (F) *F = Eigen::VectorXd::Constant(1, b * q(0) + 1.0);
    if (dFdq) *dFdq = Eigen::MatrixXd::Constant(1, 1, b);
    if (dFdqdot) *dFdqdot = Eigen::MatrixXd::Zero(1, 1);
  }
};

TEST(QuasilinearizationTest, AFailedPlainTableStartBeginsAgainFromTheRigidBlade) {
  QuasilinearizationOptions o;
  o.plain_start = 0.5;
  const QuasilinearizationReport r = SolvePeriodicResponse(PlainTableSingular(), o);
  ASSERT_TRUE(r.converged()) << r.FullReport();
  ASSERT_EQ(r.history.size(), 3u);
  EXPECT_TRUE(r.history[0].plain_start);
  EXPECT_FALSE(r.history[1].plain_start);
  EXPECT_NEAR(r.floquet.exponents[0].zeta, 1.0 / 192.0, 1e-10);
  EXPECT_NE(r.message.find("the plain-table start failed at iteration 0 (I - Phi(2 pi) is "
                           "singular"),
            std::string::npos)
      << r.message;
}

// q' = -q + chi, chi = 1 where sin(10 psi + 0.1) < 0; four switching functions
// sin(10 psi + 0.1 + 0.7 i), 80 sign changes per rev in all, more than a 64-sample table.
class ManySwitches : public PeriodicSystemWithJacobians {
 public:
  int size() const override { return 1; }
  int num_switches() const override { return 4; }

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd&,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override {
    const double chi = std::sin(10.0 * psi + 0.1) < 0.0 ? 1.0 : 0.0;
    if (F) *F = Eigen::VectorXd::Constant(1, -q(0) + chi);
    if (dFdq) *dFdq = Eigen::MatrixXd::Constant(1, 1, -1.0);
    if (dFdqdot) *dFdqdot = Eigen::MatrixXd::Zero(1, 1);
  }
  void DoSwitches(double psi, const Eigen::VectorXd&, const Eigen::VectorXd&,
                  Eigen::VectorXd* s) const override {
    s->resize(4);
    for (int i = 0; i < 4; ++i) (*s)(i) = std::sin(10.0 * psi + 0.1 + 0.7 * i);
  }
};

// unresolved_jumps_fail (the response trims' evaluations): more sign changes than table
// samples fail the iteration at once, before any jump is located or tabulated; with
// fewer, the solve is the same to the bit.
TEST(QuasilinearizationTest, UnresolvedJumpsFailAtOnce) {
  QuasilinearizationOptions o;
  o.jump_samples = 0;  // a 64-sample table
  const QuasilinearizationReport plain = SolvePeriodicResponse(ManySwitches(), o);
  EXPECT_TRUE(plain.converged()) << plain.FullReport();
  o.unresolved_jumps_fail = true;
  const QuasilinearizationReport cut = SolvePeriodicResponse(ManySwitches(), o);
  EXPECT_EQ(cut.termination, Termination::kFailed);
  EXPECT_EQ(cut.reason, TerminationReason::kDiverged);
  ASSERT_EQ(cut.history.size(), 1u);
  EXPECT_EQ(cut.history[0].model_evaluations, 0);
  EXPECT_NE(cut.message.find("change sign 80 times"), std::string::npos) << cut.message;

  QuasilinearizationOptions d;
  const QuasilinearizationReport a = SolvePeriodicResponse(SwitchedDecay(), d);
  d.unresolved_jumps_fail = true;
  const QuasilinearizationReport b = SolvePeriodicResponse(SwitchedDecay(), d);
  ASSERT_TRUE(a.converged() && b.converged());
  ASSERT_EQ(a.history.size(), b.history.size());
  EXPECT_EQ(a.floquet.exponents[0].zeta, b.floquet.exponents[0].zeta);
  for (int i = 0; i < a.response.samples(); ++i)
    EXPECT_EQ(a.response.Sample(i), b.response.Sample(i));
}

}  // namespace
}  // namespace rotoraero
