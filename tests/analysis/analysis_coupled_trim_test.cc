// The coupled trim of the elastic blade (trim.type = "coupled"): the reported periodic
// response's own mean hub loads meet the propulsive-trim targets (the acceptance,
// with the paper's six modes to keep the cost down: 3.2 s Release at load 6, far more
// sanitized).
// ctest-labels: slow
#include <gtest/gtest.h>

#include "analysis/analysis.h"
#include "core/constants.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

TEST(CoupledTrimTest, StiffInplaneBladeMeetsTheTargetsWithItsOwnHubLoads) {
  const Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml",
                          {"trim.type=coupled", "solution.modes=6"});
  const Structure s = BuildStructure(c);
  const AnalysisResult r = Analyze(c, s, 0.3);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_TRUE(r.hub_loads.available) << r.hub_loads.note;
  const PropulsiveTrimTarget target{0.3, c.rotor.thrust_coefficient, c.rotor.flat_plate_area};
  const HubLoads h{.thrust = r.hub_loads.mean.CT,
                   .h_force = r.hub_loads.mean.CH,
                   .pitch_moment = r.hub_loads.mean.CMy,
                   .roll_moment = r.hub_loads.mean.CMx};
  const TrimVector res = PropulsiveTrimResidual(target, r.trim.x(), h);
  EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-6 * c.rotor.thrust_coefficient) << res.transpose();
  // The rigid trim it started from leaves the elastic blade short of thrust; the coupled
  // trim needs more collective.
  ASSERT_TRUE(r.rigid_trim.converged());
  EXPECT_GT(r.trim.theta0, r.rigid_trim.theta0);
  EXPECT_GE(r.trim.residual_history.size(), 2u);
}

// A response that fails to converge (here: 2 quasilinearization iterations allowed) stops
// the trim at once, with the failed evaluation named in the message.
TEST(CoupledTrimTest, FailedEvaluationIsNamed) {
  const Case c =
      LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml",
               {"trim.type=coupled", "solution.modes=6", "solution.ql_max_iterations=2"});
  const Structure s = BuildStructure(c);
  const AnalysisResult r = Analyze(c, s, 0.3);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.trim.reason, TerminationReason::kNonFinite);
  EXPECT_EQ(r.trim.residual_evaluations, 1);
  EXPECT_NE(r.trim.message.find("(last failed evaluation: the periodic response at theta0 "),
            std::string::npos)
      << r.trim.message;
}

// Wind-tunnel trim of the elastic blade: the target thrust and no first harmonics of the
// tip flap, at the given shaft angle.
TEST(WindTunnelTrimTest, StiffInplaneBladeMeetsTheTargets) {
  const Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml",
                          {"trim.type=wind-tunnel", "controls.shaft_deg=-4", "solution.modes=6"});
  const Structure s = BuildStructure(c);
  const AnalysisResult r = Analyze(c, s, 0.3);
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_NEAR(r.hub_loads.mean.CT, c.rotor.thrust_coefficient, 5e-9);
  double w1c = 0.0, w1s = 0.0;
  const int m = 72;  // the tip response's 73 points, 0 to 360 deg
  for (int k = 0; k < m; ++k) {
    const double psi = r.tip.psi_deg[k] * kDegToRad;
    w1c += 2.0 / m * r.tip.flap[k] * std::cos(psi);
    w1s += 2.0 / m * r.tip.flap[k] * std::sin(psi);
  }
  // Trimmed to 1e-9 in thrust units (flap times C_T*): 2e-7 R; 72-point harmonics.
  EXPECT_LT(std::abs(w1c), 1e-6);
  EXPECT_LT(std::abs(w1s), 1e-6);
  EXPECT_NEAR(r.trim.alpha_R * kRadToDeg, -4.0, 1e-12);
}

}  // namespace
}  // namespace rotoraero
