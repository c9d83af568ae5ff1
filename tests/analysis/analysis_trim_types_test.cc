// trim.type = "fixed" and "wind-tunnel" (docs/theory.md, "Trim types", Eqs. (A26)-(A27))
// for both models, the vacuum blade, the rigid flapping blade beyond mu = 1, and the
// input errors of [controls].
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "aero/inflow.h"
#include "analysis/analysis.h"
#include "core/constants.h"
#include "core/error.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

std::string CasePath(const std::string& name) {
  return std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + name + ".toml";
}

std::vector<std::string> Fixed(double theta0_deg, double lambda) {
  return {"trim.type=fixed", "controls.theta0_deg=" + std::to_string(theta0_deg),
          "controls.theta1c_deg=0", "controls.theta1s_deg=0",
          "controls.lambda=" + std::to_string(lambda)};
}

// First harmonics of beta (the rigid blade) or of any periodic f.
template <class F>
std::pair<double, double> Harmonics(F&& f) {
  double c = 0.0, s = 0.0;
  const int m = 256;
  for (int k = 0; k < m; ++k) {
    const double psi = 2 * kPi * k / m;
    c += 2.0 / m * f(psi) * std::cos(psi);
    s += 2.0 / m * f(psi) * std::sin(psi);
  }
  return {c, s};
}

// The vacuum elastic blade (no air, no structural damping) at constant pitch: its
// equations are conservative with gyroscopic (Coriolis) coupling, so every exponent is
// on the imaginary axis: real parts zero to the integration accuracy.
TEST(TrimTypesTest, VacuumElasticBladeIsNeutrallyStable) {
  std::vector<std::string> sets = Fixed(8.0, 0.0);
  sets.push_back("solution.modes=6");
  const Case c = LoadCase(CasePath("uniform-beam"), sets);
  const Structure s = BuildStructure(c);
  const AnalysisResult r = Analyze(c, s, 0.3);
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_FALSE(r.hub_loads.available);  // no coefficients by rho without air
  ASSERT_EQ(r.modes.size(), 6u);
  for (const auto& m : r.modes) EXPECT_NEAR(m.zeta, 0.0, 1e-6) << m.label;
  EXPECT_NEAR(r.trace.sum_exponents, 0.0, 1e-6);
}

// The vacuum rigid blade: beta'' + p^2 beta = 0, exponents +-i p.
TEST(TrimTypesTest, VacuumRigidBladeIsNeutrallyStable) {
  std::vector<std::string> sets = Fixed(8.0, 0.0);
  sets.push_back("model.lock_number=0");
  const Case c = LoadCase(CasePath("rigid-flap"), sets);
  const AnalysisResult r = AnalyzeRigidFlap(c, 0.4);
  ASSERT_TRUE(r.ok()) << r.failure;
  for (const auto& e : r.response.exponents()) EXPECT_NEAR(e.zeta, 0.0, 1e-8);
}

// The rigid flapping blade at fixed controls up to mu = 3, against an independent
// re-derivation: Johnson's flap equation (Helicopter Theory, Eq. (5-24) with p, no
// reversed flow) integrated here by classical RK4 for the monodromy matrix, its
// exponents ln(rho)/(2 pi); and the trace identity, sum = -gamma/8 at every mu.
TEST(TrimTypesTest, RigidFlapAtMuThreeMatchesAnIndependentMonodromy) {
  const double gamma = 6.0, p = 1.0;
  for (double mu : {0.0, 1.5, 3.0}) {
    std::vector<std::string> sets = Fixed(6.0, 0.01);
    sets.push_back("model.lock_number=6");
    sets.push_back("model.flap_frequency=1");
    const Case c = LoadCase(CasePath("rigid-flap"), sets);
    const AnalysisResult r = AnalyzeRigidFlap(c, mu);
    ASSERT_TRUE(r.ok()) << r.failure;
    // beta'' + (g/8)(1 + 4/3 mu s) beta' + [p^2 + (g/8)(4/3 mu c + mu^2 sin 2psi)] beta = 0
    auto f = [&](double psi, const Eigen::Vector2d& y) {
      const double damp = gamma / 8 * (1 + 4.0 / 3 * mu * std::sin(psi));
      const double stiff =
          p * p + gamma / 8 * (4.0 / 3 * mu * std::cos(psi) + mu * mu * std::sin(2 * psi));
      return Eigen::Vector2d(y(1), -damp * y(1) - stiff * y(0));
    };
    Eigen::Matrix2d phi;
    const int steps = 20000;
    const double h = 2 * kPi / steps;
    for (int col = 0; col < 2; ++col) {
      Eigen::Vector2d y = Eigen::Vector2d::Unit(col);
      for (int k = 0; k < steps; ++k) {
        const double t = k * h;
        const Eigen::Vector2d k1 = f(t, y), k2 = f(t + h / 2, y + h / 2 * k1),
                              k3 = f(t + h / 2, y + h / 2 * k2), k4 = f(t + h, y + h * k3);
        y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      phi.col(col) = y;
    }
    Eigen::EigenSolver<Eigen::Matrix2d> es(phi);
    std::vector<double> expected;
    for (int i = 0; i < 2; ++i)
      expected.push_back(std::log(std::abs(es.eigenvalues()(i))) / (2 * kPi));
    std::sort(expected.begin(), expected.end());
    std::vector<double> got;
    for (const auto& e : r.response.exponents()) got.push_back(e.zeta);
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got.size(), 2u);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(got[i], expected[i], 1e-6) << "mu " << mu;
    EXPECT_NEAR(got[0] + got[1], -gamma / 8, 1e-8) << "mu " << mu;
  }
}

// Fixed controls with the inflow from momentum theory (controls.shaft_deg, no lambda):
// Glauert's relation (A17) holds with the blade's own thrust.
TEST(TrimTypesTest, FixedControlsInflowFromMomentumTheory) {
  const Case c = LoadCase(CasePath("rigid-flap"),
                          {"trim.type=fixed", "controls.theta0_deg=8", "controls.theta1c_deg=1",
                           "controls.theta1s_deg=-4", "controls.shaft_deg=-5"});
  const double mu = 0.3;
  const AnalysisResult r = AnalyzeRigidFlap(c, mu);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_TRUE(r.hub_loads.available);
  EXPECT_NEAR(r.trim.theta0 * kRadToDeg, 8.0, 1e-12);
  EXPECT_NEAR(r.trim.alpha_R * kRadToDeg, -5.0, 1e-12);
  EXPECT_LT(std::abs(GlauertResidual(r.trim.lambda, r.hub_loads.mean.CT, mu, r.trim.alpha_R)),
            2e-9);
  EXPECT_GT(r.hub_loads.mean.CT, 0.0);
}

// Wind-tunnel trim of the rigid flapping blade: target thrust, no first-harmonic
// flapping, the given shaft angle.
TEST(TrimTypesTest, WindTunnelTrimOfTheRigidBlade) {
  const Case c =
      LoadCase(CasePath("rigid-flap"), {"trim.type=wind-tunnel", "controls.shaft_deg=-3"});
  const double mu = 0.35;
  const AnalysisResult r = AnalyzeRigidFlap(c, mu);
  ASSERT_TRUE(r.ok()) << r.failure;
  // The trim tolerance 1e-9 (the flap rows are times C_T*), the reported response
  // repeating the trimmed one to its convergence.
  EXPECT_NEAR(r.hub_loads.mean.CT, c.rotor.thrust_coefficient, 2e-9);
  const auto [b1c, b1s] = Harmonics([&](double psi) { return r.response.q(psi)(0); });
  EXPECT_LT(std::abs(b1c), 2e-9 / c.rotor.thrust_coefficient);
  EXPECT_LT(std::abs(b1s), 2e-9 / c.rotor.thrust_coefficient);
  EXPECT_NEAR(r.trim.alpha_R * kRadToDeg, -3.0, 1e-12);
  EXPECT_LT(std::abs(GlauertResidual(r.trim.lambda, r.hub_loads.mean.CT, mu, r.trim.alpha_R)),
            2e-9);
}

// A response trim names itself once in its messages: "wind-tunnel trim converged in ...",
// "coupled trim did not converge in ...", never "... trim: trim ...".
TEST(TrimTypesTest, ResponseTrimMessagesNameTheTrimOnce) {
  const Case ok =
      LoadCase(CasePath("rigid-flap"), {"trim.type=wind-tunnel", "controls.shaft_deg=-3"});
  EXPECT_EQ(AnalyzeRigidFlap(ok, 0.35).trim.message.rfind("wind-tunnel trim converged in ", 0), 0u);
  const Case stopped =
      LoadCase(CasePath("rigid-flap"), {"trim.type=coupled", "trim.max_iterations=1"});
  const AnalysisResult r = AnalyzeRigidFlap(stopped, 0.35);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.trim.message.rfind("coupled trim did not converge in 1 Newton steps", 0), 0u)
      << r.trim.message;
  EXPECT_EQ(r.failure.find("trim: trim"), std::string::npos) << r.failure;
}

// trim.jacobian: Broyden's updates (the default) meet the same tolerance as full Newton
// with fewer central-difference Jacobians (10 responses each) and fewer responses; the
// two end within the trim tolerance of each other.
TEST(TrimTypesTest, BroydenCoupledTrimNeedsFewerResponsesThanNewton) {
  const AnalysisResult b =
      AnalyzeRigidFlap(LoadCase(CasePath("rigid-flap"), {"trim.type=coupled"}), 0.35);
  const AnalysisResult n = AnalyzeRigidFlap(
      LoadCase(CasePath("rigid-flap"), {"trim.type=coupled", "trim.jacobian=newton"}), 0.35);
  ASSERT_TRUE(b.ok()) << b.failure;
  ASSERT_TRUE(n.ok()) << n.failure;
  EXPECT_LE(b.trim.residual_history.back(), 1e-9);
  EXPECT_LE(n.trim.residual_history.back(), 1e-9);
  EXPECT_EQ(n.trim.jacobian_evaluations, n.trim.iterations);
  EXPECT_LT(b.trim.jacobian_evaluations, n.trim.jacobian_evaluations);
  EXPECT_LT(b.trim.residual_evaluations + 10 * b.trim.jacobian_evaluations,
            n.trim.residual_evaluations + 10 * n.trim.jacobian_evaluations);
  EXPECT_LT((b.trim.x() - n.trim.x()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(TrimTypesTest, TrimJacobianIsValidated) {
  try {
    LoadCase(CasePath("rigid-flap"), {"trim.jacobian=secant"});
    ADD_FAILURE() << "accepted trim.jacobian=secant";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("trim.jacobian"), std::string::npos) << m;
    EXPECT_NE(m.find("broyden"), std::string::npos) << m;
  }
  try {
    LoadCase(CasePath("rigid-flap"), {"trim.differences=backward"});
    ADD_FAILURE() << "accepted trim.differences=backward";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("trim.differences"), std::string::npos) << m;
    EXPECT_NE(m.find("forward"), std::string::npos) << m;
  }
}

void ExpectKeyError(const std::string& name, const std::vector<std::string>& sets,
                    const std::string& key) {
  try {
    LoadCase(CasePath(name), sets);
    ADD_FAILURE() << "accepted; expected an error naming " << key;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
  }
}

TEST(TrimTypesTest, ControlsAreCheckedAgainstTheTrimType) {
  ExpectKeyError("rigid-flap",
                 {"trim.type=fixed", "controls.theta1c_deg=0", "controls.theta1s_deg=0",
                  "controls.lambda=0.02"},
                 "controls.theta0_deg");
  ExpectKeyError("rigid-flap",
                 {"trim.type=fixed", "controls.theta0_deg=5", "controls.theta1c_deg=0",
                  "controls.theta1s_deg=0"},
                 "controls.lambda");
  ExpectKeyError("stiff-inplane", {"controls.shaft_deg=-3"}, "controls.shaft_deg");
  ExpectKeyError("stiff-inplane", {"trim.type=coupled", "controls.shaft_deg=-3"},
                 "controls.shaft_deg");
  ExpectKeyError("stiff-inplane", {"trim.type=wind-tunnel"}, "controls.shaft_deg");
  ExpectKeyError("stiff-inplane", {"flight.mu=2"}, "flight.mu");
  ExpectKeyError("rigid-flap",
                 {"trim.type=fixed", "controls.theta0_deg=5", "controls.theta1c_deg=0",
                  "controls.theta1s_deg=0", "controls.lambda=0", "flight.mu=3.5"},
                 "flight.mu");
  ExpectKeyError("rigid-flap",
                 {"trim.type=fixed", "controls.theta0_deg=50", "controls.theta1c_deg=0",
                  "controls.theta1s_deg=0", "controls.lambda=0"},
                 "controls.theta0_deg");
  // Accepted: mu = 3 at fixed controls; controls as initial guesses of the propulsive trim.
  EXPECT_NO_THROW(LoadCase(CasePath("rigid-flap"),
                           {"trim.type=fixed", "controls.theta0_deg=5", "controls.theta1c_deg=0",
                            "controls.theta1s_deg=0", "controls.lambda=0", "flight.mu=3"}));
  const Case guess = LoadCase(CasePath("rigid-flap"), {"controls.theta0_deg=7"});
  const AnalysisResult r = AnalyzeRigidFlap(guess, 0.2);
  EXPECT_TRUE(r.ok()) << r.failure;
}

}  // namespace
}  // namespace rotoraero
