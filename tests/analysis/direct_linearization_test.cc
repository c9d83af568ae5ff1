// The tabulated linearization against the paper's direct evaluation of the Jacobians.
// About 5 s in Release and five minutes under AddressSanitizer: labelled slow, so the
// sanitizer phase of CI skips it (the Release suite runs it).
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

}  // namespace
}  // namespace rotoraero
