// The tabulated linearization against the paper's direct evaluation of the Jacobians, and
// the default against its converged limit. About 10 s in Release and minutes under
// AddressSanitizer: labelled slow, so the sanitizer phase of CI skips it.
// ctest-labels: slow
#include <gtest/gtest.h>

#include "analysis/analysis.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

// With the paper's six coupled modes (the default is 12): the test is about the
// solvers, not the basis.
Case Baseline(const std::string& name) {
  return LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + name + ".toml",
                  {"solution.modes=6"});
}

// The tabulated linearization (64 samples, the default) against the paper's way of
// evaluating the Jacobians wherever the integrator asks (the Adams single pass,
// samples = 0, e_R = 1e-10: issue 11's reference). Reversed flow (r < 0.3 on the
// retreating side) makes B and f jump where a station's u_T changes sign (docs/theory.md
// Eq. A15r); with those jumps located and removed from the interpolation (docs/solvers.md
// Eq. P6) the two agree, measured, to 6.3e-8 in the real parts and 4.6e-7 in the
// imaginary parts (without: 5.2e-6 and 9.5e-6, the interpolant converging like 1/N).
TEST(AnalysisTest, TabulatedLinearizationMatchesDirectEvaluation) {
  Case c = Baseline("stiff-inplane");
  Structure s = BuildStructure(c);
  AnalysisResult tab = Analyze(c, s, 0.3);
  c.solution.samples = 0;
  c.solution.method = SolutionMethod::kIntegrate;
  AnalysisResult direct = Analyze(c, s, 0.3);
  ASSERT_TRUE(tab.ok() && direct.ok());
  ASSERT_EQ(tab.modes.size(), direct.modes.size());
  for (size_t i = 0; i < tab.modes.size(); ++i) {
    EXPECT_EQ(tab.modes[i].label, direct.modes[i].label);
    EXPECT_NEAR(tab.modes[i].zeta, direct.modes[i].zeta, 1e-6) << tab.modes[i].label;
    EXPECT_NEAR(tab.modes[i].omega, direct.modes[i].omega, 1e-6) << tab.modes[i].label;
  }
  for (size_t i = 0; i < tab.tip.torsion_deg.size(); ++i)
    EXPECT_NEAR(tab.tip.torsion_deg[i], direct.tip.torsion_deg[i], 1e-4);
}

// Issue 11's accuracy condition for the default (12 modes, 128 samples where the loads
// jump): every labelled exponent within 1e-6 per rev of the converged limit, N = 512 with
// Eqs. P6-P7 and ql_tolerance 1e-8, at the stiff baseline's hardest point, mu = 0.5
// (measured 3.2e-7 / 8.4e-7; with 64 samples 2.2e-6 / 1.0e-5, docs/solvers.md "Accuracy
// of the propagator method").
TEST(AnalysisTest, DefaultMeetsTheAccuracyOfIssue11) {
  const std::string file = std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml";
  Case c = LoadCase(file);
  const Structure s = BuildStructure(c);
  const AnalysisResult def = Analyze(c, s, 0.5);
  c.solution.samples = 512;
  c.solution.ql_tolerance = 1e-8;
  const AnalysisResult limit = Analyze(c, s, 0.5);
  ASSERT_TRUE(def.ok() && limit.ok()) << def.failure << limit.failure;
  ASSERT_EQ(def.modes.size(), limit.modes.size());
  for (size_t i = 0; i < def.modes.size(); ++i) {
    EXPECT_EQ(def.modes[i].label, limit.modes[i].label);
    EXPECT_NEAR(def.modes[i].zeta, limit.modes[i].zeta, 1e-6) << def.modes[i].label;
    EXPECT_NEAR(def.modes[i].omega, limit.modes[i].omega, 1e-6) << def.modes[i].label;
  }
}

}  // namespace
}  // namespace rotoraero
