// The coupled trim of the elastic blade (trim.type = "coupled"): the reported periodic
// response's own mean hub loads meet the propulsive-trim targets (the acceptance,
// with the paper's six modes to keep the cost down: 3.2 s Release at load 6, far more
// sanitized).
// ctest-labels: slow
#include <gtest/gtest.h>

#include "analysis/analysis.h"
#include "core/constants.h"
#include "io/case_reader.h"
#include "solve/quasilinearization.h"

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

// The quasilinearization iterations of each periodic response of an analysis, in order.
struct Responses {
  std::vector<std::vector<QuasilinearizationIteration>> runs;
  ScopedIterationObserver observer{[this](const QuasilinearizationIteration& it) {
    if (it.iteration == 0) runs.emplace_back();
    runs.back().push_back(it);
  }};
  long Iterations() const {
    long n = 0;
    for (const auto& r : runs) n += static_cast<long>(r.size());
    return n;
  }
};

// The responses of a response trim: each evaluation stops once its response has settled
// (change < 1e-5), whatever its exponents do, and the reported response starts from the
// trim's last one, so it takes fewer iterations than the first response, which started
// from the rigid blade. Forward differences (trim.differences) save 5 responses per
// Jacobian and end within the trim tolerance of the central ones.
TEST(CoupledTrimTest, ResponsesDoOnlyWhatTheTrimNeeds) {
  const std::vector<std::string> sets = {"trim.type=coupled", "solution.modes=6"};
  const Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml", sets);
  const Structure s = BuildStructure(c);
  Responses central;
  const AnalysisResult r = Analyze(c, s, 0.3);
  ASSERT_TRUE(r.ok()) << r.failure;
  EXPECT_LE(r.trim.residual_history.back(), 1e-9);
  // The trim's responses, then the reported one.
  const auto& runs = central.runs;
  ASSERT_EQ(runs.size(), static_cast<std::size_t>(r.trim.residual_evaluations +
                                                  10 * r.trim.jacobian_evaluations + 1));
  bool exponents_unsettled = false;
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
    EXPECT_LT(runs[k].back().response_change, 1e-5) << "response " << k;
    exponents_unsettled |= !(runs[k].back().exponent_change < c.solution.ql_tolerance);
  }
  EXPECT_TRUE(exponents_unsettled) << "no evaluation stopped before its exponents settled";
  ASSERT_TRUE(r.response.converged()) << r.response.message;
  EXPECT_EQ(static_cast<std::size_t>(r.response.iterations()), runs.back().size());
  EXPECT_LT(r.response.iterations(), static_cast<int>(runs.front().size()));
  EXPECT_LE(r.response.iterations(), 2);

  Case f = c;
  f.trim.differences = TrimDifferences::kForward;
  Responses forward;
  const AnalysisResult rf = Analyze(f, s, 0.3);
  ASSERT_TRUE(rf.ok()) << rf.failure;
  EXPECT_LE(rf.trim.residual_history.back(), 1e-9);
  EXPECT_EQ(forward.runs.size(), static_cast<std::size_t>(rf.trim.residual_evaluations +
                                                          5 * rf.trim.jacobian_evaluations + 1));
  EXPECT_LT(forward.runs.size(), runs.size());
  EXPECT_LT(forward.Iterations(), central.Iterations());
  EXPECT_LT((rf.trim.x() - r.trim.x()).cwiseAbs().maxCoeff(), 1e-6);
  RecordProperty("central_responses", static_cast<int>(runs.size()));
  RecordProperty("central_iterations", static_cast<int>(central.Iterations()));
  RecordProperty("forward_responses", static_cast<int>(forward.runs.size()));
  RecordProperty("forward_iterations", static_cast<int>(forward.Iterations()));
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
