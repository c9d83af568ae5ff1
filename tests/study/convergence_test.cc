// Basis convergence (study/convergence.h): the bases tried, the judgement on synthetic
// results, and `analyze --convergence` as a user runs it.
#include "study/convergence.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "io/case_reader.h"
#include "support/test_support.h"

namespace rotoraero {
namespace {

using ::testing::HasSubstr;
using testing_support::CliResult;
using testing_support::RunCli;

Case Stiff(std::vector<std::string> sets = {}) {
  return LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml", sets);
}

TEST(ConvergenceBasesTest, GrowFromThePapersBasisAndIncludeTheCases) {
  SweepAxis a = ConvergenceBases(Stiff());
  EXPECT_EQ(a.key, "solution.modes");
  EXPECT_EQ(a.values, (std::vector<double>{6, 7, 8, 9, 10, 11, 12, 13, 14, 15}));  // 12 + 3
  a = ConvergenceBases(Stiff({"solution.modes=4"}));
  EXPECT_EQ(a.values.front(), 4);
  EXPECT_EQ(a.values.back(), 12);
  // Capped by the mesh: 2 elements have 12 coupled modes.
  a = ConvergenceBases(Stiff({"blade.nodes=[0, 0.5, 1]"}));
  EXPECT_EQ(a.values.back(), 12);
  a = ConvergenceBases(Stiff({"solution.basis=uncoupled"}));
  EXPECT_EQ(a.key, "solution.modes_per_dof");
  EXPECT_EQ(a.values, (std::vector<double>{2, 3, 4}));
  try {
    ConvergenceBases(Stiff({"solution.coordinates=nodal"}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "solution.coordinates");
    EXPECT_THAT(e.what(), HasSubstr("\"modal\""));
  }
}

// A converged point of the synthetic sweep with `modes` (label, zeta).
SweepPointResult Point(int index, std::vector<std::pair<std::string, double>> modes) {
  SweepPointResult p;
  p.point.index = index;
  p.result.trim.SetConverged("trim converged");
  p.result.response.SetConverged("converged");
  for (const auto& [label, zeta] : modes) {
    IdentifiedMode m;
    m.label = label;
    m.zeta = zeta;
    m.omega = 1.0;
    p.result.modes.push_back(m);
  }
  return p;
}

TEST(BasisConvergenceTest, JudgesTheModesOfTheSmallestBasisAgainstTheLargest) {
  BasisConvergence b;
  b.tolerance = 1e-3;
  b.axis = {"solution.modes", {6, 7, 8, 9}};
  b.own = 0;
  // lag1 is unstable with 6 modes and settles from 7 on; top modes (flap4, torsion2) are
  // not judged however much they move.
  b.sweep.points = {
      Point(0, {{"flap1", -0.30}, {"lag1", 0.0005}}),
      Point(1, {{"flap1", -0.3001}, {"lag1", -0.0160}, {"torsion2", -0.10}}),
      Point(2, {{"flap1", -0.3002}, {"lag1", -0.0158}, {"torsion2", -0.15}, {"flap4", 0.2}}),
      Point(3, {{"flap1", -0.3002}, {"lag1", -0.0161}, {"torsion2", -0.16}, {"flap4", -0.2}})};
  EvaluateBasisConvergence(&b);
  ASSERT_EQ(b.rows.size(), 5u);  // least damped, flap1, flap4, lag1, torsion2
  EXPECT_EQ(b.rows[0].label, "least damped");
  EXPECT_FALSE(b.rows[0].judged);
  EXPECT_DOUBLE_EQ(b.rows[0].zeta[2], 0.2);  // flap4 with 8 modes
  for (const ConvergenceRow& r : b.rows)
    EXPECT_EQ(r.judged, r.label == "flap1" || r.label == "lag1") << r.label;
  EXPECT_TRUE(std::isnan(b.change[0]));
  EXPECT_NEAR(b.change[1], 0.0165, 1e-12);
  EXPECT_NEAR(b.difference[0], 0.0166, 1e-12);
  EXPECT_EQ(b.worst[0], "lag1");
  EXPECT_NEAR(b.difference[1], 1e-4, 1e-12);
  EXPECT_TRUE(std::isnan(b.difference[3]));
  EXPECT_EQ(b.converged_from, 1);
  EXPECT_FALSE(b.own_converged());
  EXPECT_TRUE(b.last_step_converged());  // 3e-4
  b.own = 1;
  EXPECT_TRUE(b.own_converged());
  // The table says so.
  const std::string t = ConvergenceTable(b);
  EXPECT_THAT(t, HasSubstr("lag1 *"));
  EXPECT_THAT(t, HasSubstr("every basis from 7 coupled on is within it of the largest"));
  EXPECT_THAT(t, HasSubstr("(converged)"));
  // A tighter tolerance: nothing converged.
  b.tolerance = 1e-5;
  EvaluateBasisConvergence(&b);
  EXPECT_EQ(b.converged_from, -1);
  EXPECT_FALSE(b.last_step_converged());
  EXPECT_THAT(ConvergenceTable(b), HasSubstr("NOT converged"));
  const nlohmann::json j = ConvergenceJson(b);
  EXPECT_EQ(j["bases"].size(), 4u);
  EXPECT_TRUE(j["converged_from"].is_null());
  EXPECT_EQ(j["case_basis"], 7);
  EXPECT_EQ(j["case_basis_converged"], false);
}

TEST(BasisConvergenceTest, AFailedBasisIsNotJudged) {
  BasisConvergence b;
  b.axis = {"solution.modes", {6, 7, 8}};
  b.sweep.points = {Point(0, {{"lag1", -0.01}}), Point(1, {{"lag1", -0.01}}),
                    Point(2, {{"lag1", -0.01}})};
  b.sweep.points[1].result.response.SetNotConverged(TerminationReason::kIterationLimit,
                                                    "not converged in 20 iterations");
  b.sweep.points[1].result.failure = "quasilinearization: did not converge";
  EvaluateBasisConvergence(&b);
  EXPECT_TRUE(b.failed());
  EXPECT_TRUE(std::isnan(b.difference[1]));
  EXPECT_EQ(b.converged_from, -1);  // the chain from the largest down is broken at 7
  EXPECT_THAT(ConvergenceTable(b), HasSubstr("7 coupled failed: quasilinearization"));
}

TEST(AnalyzeConvergenceTest, JsonOfTheSoftBladeInHover) {
  // Two elements (at most 12 coupled modes) keep the run short.
  const CliResult r = RunCli("analyze " + std::string(ROTORAERO_SOURCE_DIR) +
                             "/cases/soft-inplane.toml --mu 0 --convergence --format json "
                             "--set 'blade.nodes=[0, 0.5, 1]'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["key"], "solution.modes");
  EXPECT_EQ(j["tolerance"], 1e-3);
  ASSERT_EQ(j["bases"].size(), 7u);  // 6 ... 12
  EXPECT_EQ(j["bases"][0]["solution.modes"], 6);
  EXPECT_EQ(j["case_basis"], 12);
  EXPECT_TRUE(j["case_basis_converged"].is_null());  // the largest: judged by the last step
  for (const auto& b : j["bases"]) {
    EXPECT_TRUE(b["ok"].get<bool>());
    bool lag1 = false;
    for (const auto& m : b["exponents"]) lag1 |= m["mode"] == "lag1";
    EXPECT_TRUE(lag1);
  }
}

TEST(AnalyzeConvergenceTest, BadInputIsExitTwo) {
  const std::string c = std::string(ROTORAERO_SOURCE_DIR) + "/cases/soft-inplane.toml";
  CliResult r = RunCli("analyze " + c + " --convergence --set solution.coordinates=nodal");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("'solution.coordinates'"));
  r = RunCli("analyze " + c + " --convergence --convergence-tol 0");
  EXPECT_EQ(r.status, 2);
  r = RunCli("analyze " + c + " --convergence --output /tmp/x");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--output"));
  r = RunCli("analyze " + std::string(ROTORAERO_SOURCE_DIR) +
             "/cases/rigid-flap.toml --convergence");
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace rotoraero
