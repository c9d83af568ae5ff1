// The rigid flapping blade (model/rigid_flap.h): exact hover exponents, Liouville's
// determinant in forward flight, and the periodic response against harmonic balance.
#include "model/rigid_flap.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "analysis/case.h"
#include "core/constants.h"
#include "core/error.h"
#include "solve/floquet.h"
#include "solve/mode_identification.h"
#include "solve/quasilinearization.h"

namespace rotoraero {
namespace {

FloquetResult Floquet(const RigidFlap& blade, Integrator method, FloquetAlgorithm algorithm,
                      double tolerance) {
  FloquetOptions o;
  o.ode.method = method;
  o.ode.tolerance = tolerance;
  o.ode.rk4_steps = 1440;
  o.algorithm = algorithm;
  return ComputeFloquet(
      [&](double psi, Eigen::MatrixXd* B) {
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
        Eigen::VectorXd F;
        blade.Evaluate(psi, zero, zero, &F, B, nullptr);
      },
      2, o);
}

// The periodic solution of beta'' + c beta' + k beta = f by harmonic balance with
// `harmonics` harmonics (least squares on 8 harmonics' worth of collocation points:
// exact Galerkin for the trigonometric polynomials c, k, f of degree <= 3).
Eigen::VectorXd HarmonicBalance(const RigidFlap& blade, int harmonics) {
  const int unknowns = 2 * harmonics + 1, points = 4 * harmonics + 16;
  Eigen::MatrixXd R(points, unknowns);
  Eigen::VectorXd f(points);
  for (int i = 0; i < points; ++i) {
    const double psi = 2.0 * kPi * i / points;
    const double c = blade.Damping(psi), k = blade.Stiffness(psi);
    R(i, 0) = k;
    for (int h = 1; h <= harmonics; ++h) {
      const double ch = std::cos(h * psi), sh = std::sin(h * psi);
      R(i, 2 * h - 1) = -h * h * ch - c * h * sh + k * ch;  // cos h psi
      R(i, 2 * h) = -h * h * sh + c * h * ch + k * sh;      // sin h psi
    }
    f[i] = blade.Forcing(psi);
  }
  return R.colPivHouseholderQr().solve(f);
}

double Beta(const Eigen::VectorXd& a, double psi) {
  double beta = a[0];
  for (int h = 1; 2 * h < a.size(); ++h) {
    beta += a[2 * h - 1] * std::cos(h * psi) + a[2 * h] * std::sin(h * psi);
  }
  return beta;
}

class RigidFlapMethodsTest
    : public ::testing::TestWithParam<std::tuple<Integrator, FloquetAlgorithm>> {};

TEST_P(RigidFlapMethodsTest, HoverExponentsAreExact) {
  const auto [method, algorithm] = GetParam();
  for (double p : {1.0, 1.125}) {
    RigidFlapParameters params;
    params.lock_number = 5.5;
    params.flap_frequency = p;
    const RigidFlap blade(params);
    const FloquetResult r = Floquet(blade, method, algorithm, 1e-10);
    ASSERT_TRUE(r.converged()) << r.message;
    // beta'' + (gamma/8) beta' + p^2 beta = 0: eta = -gamma/16 +- i sqrt(p^2 - (gamma/16)^2).
    const double zeta = -5.5 / 16.0, omega = std::sqrt(p * p - zeta * zeta);
    for (const FloquetExponent& e : r.exponents) EXPECT_NEAR(e.zeta, zeta, 1e-8);
    // The frequency is known mod 1 only; identification puts it on the branch near p.
    const auto modes = IdentifyModes(r.exponents, blade.Modes());
    ASSERT_EQ(modes.size(), 1u);
    EXPECT_EQ(modes[0].label, "flap1");
    EXPECT_EQ(modes[0].type, "flap");
    EXPECT_FALSE(modes[0].ambiguous) << modes[0].note;
    EXPECT_NEAR(modes[0].omega, omega, 1e-8);
    EXPECT_NEAR(modes[0].zeta, zeta, 1e-8);
  }
}

TEST_P(RigidFlapMethodsTest, LiouvilleDeterminantInForwardFlight) {
  const auto [method, algorithm] = GetParam();
  for (double mu : {0.3, 0.8, 1.5}) {
    RigidFlapParameters params;
    params.lock_number = 8.0;
    params.flap_frequency = 1.05;
    params.mu = mu;
    const RigidFlap blade(params);
    const FloquetResult r = Floquet(blade, method, algorithm, 1e-10);
    ASSERT_TRUE(r.converged()) << r.message;
    // det Phi(2 pi) = exp(int tr B) = exp(-gamma pi / 4). Phi is accurate to
    // delta ~ 100 e_R = 1e-8, so det to ~ 2 |Phi| delta (2 x 2), relative to det.
    const double det = std::exp(-8.0 * kPi / 4.0);
    const double tol = 2.0 * r.transition.norm() * 1e-8 / det;
    EXPECT_NEAR(r.transition.determinant() / det, 1.0, tol) << mu;
    EXPECT_NEAR(r.exponents[0].zeta + r.exponents[1].zeta, -8.0 / 8.0, tol) << mu;
  }
}

INSTANTIATE_TEST_SUITE_P(All, RigidFlapMethodsTest,
                         ::testing::Combine(::testing::Values(Integrator::kAdams, Integrator::kRk4),
                                            ::testing::Values(FloquetAlgorithm::kSinglePass,
                                                              FloquetAlgorithm::kNPass)));

TEST(RigidFlapTest, PeriodicResponseMatchesHarmonicBalance) {
  RigidFlapParameters params;
  params.lock_number = 5.5;
  params.flap_frequency = 1.125;
  params.mu = 0.35;
  params.theta0 = 8.0 * kDegToRad;
  params.theta1c = 1.5 * kDegToRad;
  params.theta1s = -4.0 * kDegToRad;
  params.twist = -8.0 * kDegToRad;
  params.inflow = 0.04;
  const RigidFlap blade(params);
  for (Integrator method : {Integrator::kAdams, Integrator::kRk4}) {
    QuasilinearizationOptions o;
    o.method = SolutionMethod::kIntegrate;  // the paper's integration, no sampling
    o.samples = 0;
    o.predictive_stop = false;
    o.ode.method = method;
    o.ode.tolerance = 1e-10;
    o.ode.rk4_steps = 720;
    o.tolerance = 1e-8;
    const QuasilinearizationReport r = SolvePeriodicResponse(blade, o);
    ASSERT_TRUE(r.converged()) << r.FullReport();
    EXPECT_EQ(r.iterations(), 2);  // linear: the first iterate is the answer
    const Eigen::VectorXd a = HarmonicBalance(blade, 24);
    double err = 0.0, size = 0.0;
    for (int i = 0; i < 72; ++i) {
      const double psi = 2.0 * kPi * i / 72.0;
      err = std::max(err, std::abs(r.q(psi)[0] - Beta(a, psi)));
      size = std::max(size, std::abs(Beta(a, psi)));
    }
    // Global error of Adams at e_R = 1e-10 (and RK4 at h = 2 pi/720) is < 1e-8.
    EXPECT_LT(err, 1e-8 * std::max(1.0, size)) << err;
    EXPECT_GT(size, 0.05);  // a real response (~ 5 deg of coning and cyclic flapping)
  }
}

TEST(RigidFlapTest, HoverResponseIsTheConingAngle) {
  RigidFlapParameters params;
  params.theta0 = 0.2;
  params.twist = -0.1;
  params.inflow = 0.05;
  params.flap_frequency = 1.1;
  const RigidFlap blade(params);
  const QuasilinearizationReport r = SolvePeriodicResponse(blade, {});  // e_R = 1e-6
  ASSERT_TRUE(r.converged()) << r.FullReport();
  // beta_0 = (gamma/8)(theta0 + 0.8 theta_tw - (4/3) lambda) / p^2 = 0.0303; the error
  // of a transient-free constant solution is a few e_R (absolute, e_A = e_R).
  const double beta0 = 5.5 / 8.0 * (0.2 - 0.08 - 4.0 / 3.0 * 0.05) / (1.1 * 1.1);
  for (double psi : {0.0, 1.0, 3.0, 5.5}) {
    EXPECT_NEAR(r.q(psi)[0], beta0, 1e-5);
    EXPECT_NEAR(r.q(psi)[1], 0.0, 1e-5);
  }
}

TEST(RigidFlapTest, JacobianMatchesFiniteDifferences) {
  RigidFlapParameters params;
  params.mu = 0.4;
  params.theta0 = 0.1;
  const RigidFlap blade(params);
  const Eigen::Vector2d q(0.05, -0.02), qdot(0.01, 0.3);
  const double psi = 0.7, h = 1e-7;
  Eigen::VectorXd F, Fp;
  Eigen::MatrixXd J, K;
  blade.Evaluate(psi, q, qdot, &F, &J, &K);
  for (int j = 0; j < 2; ++j) {
    blade.Evaluate(psi, q + h * Eigen::Vector2d::Unit(j), qdot, &Fp, nullptr, nullptr);
    EXPECT_LT(((Fp - F) / h - J.col(j)).norm(), 1e-7);
  }
  EXPECT_TRUE(K.isZero(0.0));
}

TEST(RigidFlapTest, FromCaseAndValidation) {
  Case c;
  c.model.type = ModelType::kRigidFlap;
  c.model.lock_number = 7.0;
  c.model.flap_frequency = 1.04;
  c.flight.mu = 0.25;
  RigidFlapControls controls;
  controls.theta0 = 0.12;
  const RigidFlap blade(RigidFlapParametersOf(c, controls));
  EXPECT_EQ(blade.parameters().lock_number, 7.0);
  EXPECT_EQ(blade.parameters().flap_frequency, 1.04);
  EXPECT_EQ(blade.parameters().mu, 0.25);
  EXPECT_EQ(blade.parameters().theta0, 0.12);
  EXPECT_EQ(blade.Modes().labels, std::vector<std::string>{"flap1"});
  EXPECT_EQ(blade.Modes().frequencies[0], 1.04);
  c.model.lock_number = -1.0;
  EXPECT_THROW(RigidFlap{RigidFlapParametersOf(c)}, InputError);
}

}  // namespace
}  // namespace rotoraero
