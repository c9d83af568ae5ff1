// The coupled trim of the elastic blade (trim.type = "coupled"): the reported periodic
// response's own mean hub loads meet the propulsive-trim targets (the acceptance,
// with the paper's six modes to keep the cost down: ~10 s, far more sanitized).
// ctest-labels: slow
#include <gtest/gtest.h>

#include "blade/case_file.h"
#include "core/constants.h"
#include "solve/analysis.h"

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
  const HubLoads h{.thrust = r.hub_loads.mean.CT, .h_force = r.hub_loads.mean.CH,
                   .pitch_moment = r.hub_loads.mean.CMy, .roll_moment = r.hub_loads.mean.CMx};
  const TrimVector res = PropulsiveTrimResidual(target, r.trim.x(), h);
  EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-6 * c.rotor.thrust_coefficient) << res.transpose();
  // The rigid trim it started from leaves the elastic blade short of thrust; the coupled
  // trim needs more collective.
  ASSERT_TRUE(r.rigid_trim.converged);
  EXPECT_GT(r.trim.theta0, r.rigid_trim.theta0);
  EXPECT_GE(r.trim.residual_history.size(), 2u);
}

}  // namespace
}  // namespace rotoraero
