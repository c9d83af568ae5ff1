// The propagator method against the paper's Adams single pass on the same linearization
// table (samples = 64, e_R = 1e-10) for both baselines, default basis: the labelled
// exponents agree within 1e-6 per rev. The same table means the plain one
// (solution.locate_jumps = false): the jumps are located for the propagators only. How
// close the tables are to the direct evaluation (samples = 0):
// tests/analysis/direct_linearization_test.cc, docs/solvers.md "Accuracy of the
// propagator method".
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "analysis/analysis.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

struct Point {
  const char* blade;
  double mu;
};

class PropagatorAccuracyTest : public ::testing::TestWithParam<Point> {};

TEST_P(PropagatorAccuracyTest, AgreesWithTheAdamsSinglePass) {
  const std::string file =
      std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + GetParam().blade + ".toml";
  Case c = LoadCase(file, {"solution.locate_jumps=false"});
  ASSERT_EQ(c.solution.method, SolutionMethod::kPropagator);
  const Structure s = BuildStructure(c);
  const AnalysisResult prop = Analyze(c, s, GetParam().mu);
  c.solution.method = SolutionMethod::kIntegrate;
  const AnalysisResult adams = Analyze(c, s, GetParam().mu);
  ASSERT_TRUE(prop.ok() && adams.ok()) << prop.failure << adams.failure;
  std::map<std::string, const IdentifiedMode*> reference;
  for (const IdentifiedMode& m : adams.modes) reference[m.label] = &m;
  ASSERT_EQ(prop.modes.size(), adams.modes.size());
  for (const IdentifiedMode& m : prop.modes) {
    ASSERT_TRUE(reference.count(m.label)) << m.label;
    EXPECT_NEAR(m.zeta, reference[m.label]->zeta, 1e-6) << m.label;
    EXPECT_NEAR(m.omega, reference[m.label]->omega, 1e-6) << m.label;
  }
  for (const FloquetExponent& e : prop.response.exponents()) EXPECT_TRUE(e.trusted);
}

INSTANTIATE_TEST_SUITE_P(Baselines, PropagatorAccuracyTest,
                         ::testing::Values(Point{"stiff-inplane", 0.0}, Point{"stiff-inplane", 0.3},
                                           Point{"stiff-inplane", 0.5}, Point{"soft-inplane", 0.0},
                                           Point{"soft-inplane", 0.3}, Point{"soft-inplane", 0.5}),
                         [](const auto& p) {
                           return std::string(p.param.blade[1] == 't' ? "Stiff" : "Soft") + "Mu" +
                                  std::to_string(static_cast<int>(p.param.mu * 10));
                         });

}  // namespace
}  // namespace rotoraero
