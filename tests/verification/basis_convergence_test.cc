// ctest-labels: verification slow
// Basis convergence of the default basis (analysis/case.h, solution.modes = 12) at the
// stiff baseline's worst point, mu = 0.5: its least damped exponents against a much
// larger modal basis, the 18-mode basis (the nodal model, every degree of freedom, takes
// about 33 s at mu = 0.5); 13 to 20 modes agree with it to 7e-4 on these modes
// (docs/user-guide.md, "Basis convergence").
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/analysis.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

// Real part of the least damped exponent labelled `label` (nan if none).
double Zeta(const AnalysisResult& r, const std::string& label) {
  double z = std::nan("");
  for (const IdentifiedMode& m : r.modes)
    if (m.label == label && !(m.zeta <= z)) z = m.zeta;
  return z;
}

AnalysisResult AnalyzeStiff(const std::vector<std::string>& sets, double mu = 0.5) {
  const Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml", sets);
  return Analyze(c, BuildStructure(c), mu);
}

// The nodal model's labelled real parts against a basis of `modes` modes at `mu`, within
// issue 11's 2e-3 per rev.
void ExpectNodalMatchesBasis(double mu, int modes) {
  const AnalysisResult nodal = AnalyzeStiff({"solution.coordinates=nodal"}, mu);
  const AnalysisResult ref = AnalyzeStiff({"solution.modes=" + std::to_string(modes)}, mu);
  ASSERT_TRUE(nodal.ok()) << nodal.failure;
  ASSERT_TRUE(ref.ok()) << ref.failure;
  for (const char* label :
       {"lag1", "lag2", "lag3", "flap1", "flap2", "flap3", "torsion1", "torsion2"}) {
    const double a = Zeta(nodal, label), b = Zeta(ref, label);
    ASSERT_TRUE(std::isfinite(a) && std::isfinite(b)) << label;
    EXPECT_NEAR(a, b, 2e-3) << label << ": nodal " << a << ", " << modes << " modes " << b;
  }
}

// The nodal model (every degree of freedom, propagator method) against the 18-mode basis
// in hover. Measured: the labelled real parts agree to 2.7e-4, lag1-3 to 9e-5.
TEST(NodalModelTest, MatchesALargeBasisInHover) { ExpectNodalMatchesBasis(0.0, 18); }

// The same in forward flight, mu = 0.3 (docs/solvers.md, "Nodal model"; about 10 s CPU,
// 42 s wall in the full suite at -j2 on the loaded 2-core machine),
// against 24 modes: the 18-mode basis' lag3 is 2.0e-3 off (-0.00825) where 24 and 30
// modes (the complete basis of the 30 degrees of freedom, equal to the nodal model to
// 1e-10) give the nodal -0.00627. Measured: lag1-3, flap1-3, torsion1-2 within 4.4e-6.
TEST(NodalModelTest, MatchesALargeBasisAtMu03) { ExpectNodalMatchesBasis(0.3, 24); }

TEST(DefaultBasisTest, MatchesALargeBasisAtMu05) {
  const AnalysisResult def = AnalyzeStiff({});
  const AnalysisResult ref = AnalyzeStiff({"solution.modes=18"});
  ASSERT_TRUE(def.ok()) << def.failure;
  ASSERT_TRUE(ref.ok()) << ref.failure;
  ASSERT_EQ(def.basis_modes.size(), 12u);  // the default
  // Issue 9's check: lag1 and lag2 within 2e-3; and the other modes of the paper's basis.
  for (const char* label : {"lag1", "lag2", "flap1", "flap2", "flap3", "torsion1", "torsion2"}) {
    const double a = Zeta(def, label), b = Zeta(ref, label);
    ASSERT_TRUE(std::isfinite(a) && std::isfinite(b)) << label;
    EXPECT_NEAR(a, b, 2e-3) << label << ": 12 modes " << a << ", 18 modes " << b;
  }
  // Both stable at mu = 0.5 with a converged basis (with the paper's 6 modes lag1 is
  // not: the truncation artefact the default avoids).
  EXPECT_LT(Zeta(def, "lag1"), 0.0);
  EXPECT_LT(Zeta(def, "lag2"), 0.0);
}

}  // namespace
}  // namespace rotoraero
