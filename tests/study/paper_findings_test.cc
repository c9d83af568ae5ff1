// The findings of `rotoraero paper` (study/paper_findings.h) on synthetic runs: each
// statement's verdict follows the numbers, and the rules text follows the thresholds.
#include "study/paper_findings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "core/format.h"
#include "study/paper_claims.h"

namespace rotoraero::paper {
namespace {

using ::testing::HasSubstr;

const Figure& FigureNumber(int n) {
  for (const Figure& f : Figures())
    if (f.number == n) return f;
  throw std::out_of_range("no figure");
}

// A family run over kOffsets x FigureMu() with the real parts zeta(x, mu, mode) of the
// modes lag1, torsion1, flap1 and a tip torsion of peak-to-peak tip(x) degrees.
Run Family(
    const std::string& key, const std::function<double(double, double, const std::string&)>& zeta,
    const std::function<double(double)>& tip = [](double) { return 1.0; }) {
  Run r;
  r.id = "stiff-x_I";
  r.spec.mu = FigureMu();
  r.spec.vary = {{key, kOffsets}};
  r.done = true;
  for (double x : kOffsets)
    for (double mu : FigureMu()) {
      SweepPointResult p;
      p.point.values = {{key, FormatDouble(x), x, 0}};
      p.result.mu = mu;
      p.result.trim.SetConverged("synthetic");
      p.result.response.SetConverged("synthetic");
      for (const char* mode : {"lag1", "torsion1", "flap1"}) {
        IdentifiedMode m;
        m.label = mode;
        m.zeta = zeta(x, mu, mode);
        p.result.modes.push_back(m);
      }
      p.result.tip.torsion_deg = {-0.5 * tip(x), 0.5 * tip(x)};
      r.result.points.push_back(p);
    }
  return r;
}

TEST(PaperFindingsTest, EveryStatementOfAFigureIsTested) {
  const paper::Run r = Family("blade.x_I", [](double, double, const std::string&) { return -0.1; });
  for (const Figure& f : Figures()) {
    EXPECT_EQ(FigureClaims(r, f).size(), f.statements.size()) << f.number;
    for (const Claim& c : FigureClaims(r, f)) EXPECT_FALSE(c.verdict.empty()) << f.number;
  }
}

TEST(PaperFindingsTest, Figure4FollowsTheNumbers) {
  // lag1 crosses zero between mu = 0.3 and 0.35 with no offset; the CG ahead (+0.05) damps it at
  // every mu and keeps it negative; the CG behind (-0.05) damps lag1 and drives torsion1 unstable.
  auto zeta = [](double x, double mu, const std::string& mode) {
    if (mode == "lag1") return mu - 0.33 - 0.1 * std::abs(x) / 0.05 * (x > 0 ? 5 : 1);
    if (mode == "torsion1") return x < 0 ? 0.01 : -0.2;
    return -0.3;
  };
  const std::vector<Claim> c = FigureClaims(Family("blade.x_I", zeta), FigureNumber(4));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].paper, FigureNumber(4).statements[0]);
  EXPECT_EQ(c[0].verdict, "reproduced");
  EXPECT_THAT(c[0].ours, HasSubstr("largest ζ_L1 over μ ≤ 0.5 is 0.17000 (≥ 0 from μ = 0.35)"));
  EXPECT_EQ(c[1].verdict, "reproduced");
  EXPECT_THAT(c[1].ours, HasSubstr("below the x_I = 0 value at 11 of 11 advance ratios"));
  EXPECT_EQ(c[2].verdict, "reproduced");
  EXPECT_THAT(c[2].ours, HasSubstr("ζ_T1 reaches 0.01000 (≥ 0 from μ = 0)"));

  // The CG ahead less damped than no offset at mu = 0.45 and 0.5, and unstable there: partly.
  auto worse = [&](double x, double mu, const std::string& mode) {
    return x > 0 && mode == "lag1" && mu > 0.42 ? 0.2 : zeta(x, mu, mode);
  };
  const std::vector<Claim> w = FigureClaims(Family("blade.x_I", worse), FigureNumber(4));
  EXPECT_EQ(w[1].verdict, "partly reproduced");
  EXPECT_THAT(w[1].ours, HasSubstr("(no instability: no)"));
  EXPECT_THAT(w[1].ours, HasSubstr("at 9 of 11 advance ratios"));
  // No instability anywhere, far from neutral: the first statement is not reproduced.
  const std::vector<Claim> n =
      FigureClaims(Family("blade.x_I", [](double, double, const std::string&) { return -0.1; }),
                   FigureNumber(4));
  EXPECT_EQ(n[0].verdict, "not reproduced");
  EXPECT_THAT(n[0].ours, HasSubstr("never ≥ 0"));
}

TEST(PaperFindingsTest, TipResponseRatios) {
  auto stable = [](double, double, const std::string&) { return -0.1; };
  // Fig. 5: the CG behind doubles the peak-to-peak tip torsion.
  const paper::Run r = Family("blade.x_I", stable, [](double x) { return x < 0 ? 4.0 : 2.0; });
  const std::vector<Claim> c = FigureClaims(r, FigureNumber(5));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].verdict, "reproduced");
  EXPECT_THAT(c[0].ours, HasSubstr("4.00 deg at x_I = -0.05 c against 2.00 deg with no offset "
                                   "(x2.00)"));
  // x1.2: partly; x0.9: not.
  EXPECT_EQ(FigureClaims(Family("blade.x_I", stable, [](double x) { return x < 0 ? 2.4 : 2.0; }),
                         FigureNumber(5))[0]
                .verdict,
            "partly reproduced");
  EXPECT_EQ(FigureClaims(Family("blade.x_I", stable, [](double x) { return x < 0 ? 1.8 : 2.0; }),
                         FigureNumber(5))[0]
                .verdict,
            "not reproduced");
  // Fig. 11 states nothing to test.
  EXPECT_EQ(FigureClaims(Family("blade.x_A", stable), FigureNumber(11))[0].verdict,
            "no claim to test");
}

TEST(PaperFindingsTest, Table1AgainstThePapersColumn) {
  paper::Run v;
  v.spec.mu = {kTable1Mu};
  SweepPointResult p;
  p.result.mu = kTable1Mu;
  p.result.trim.SetConverged("synthetic");
  p.result.response.SetConverged("synthetic");
  for (const PaperExponent& e : kTable1) {
    IdentifiedMode m;
    m.label = e.mode;
    m.zeta = e.mode == std::string("flap1") ? 1.2 * e.a : 1.05 * e.a;  // 20 %, 5 % off
    p.result.modes.push_back(m);
  }
  v.result.points.push_back(p);
  const Table1Values t = Table1Of(v, 0);
  EXPECT_NEAR(t.worst, 0.2, 1e-12);
  EXPECT_NEAR(t.best, 0.05, 1e-12);
  EXPECT_NEAR(t.mean, 0.08, 1e-12);
  EXPECT_EQ(PctRange(t), "5 to 20 % (mean 8 %)");
  const Claim c = Table1Claim(t);
  EXPECT_EQ(c.paper, kTable1Statement);
  EXPECT_EQ(c.verdict, "partly reproduced");
  // The family sums: flap1 + flap2, lag2, torsion1 + torsion2.
  EXPECT_NEAR(t.sums.flap, 1.2 * -0.3819 + 1.05 * -0.2116, 1e-12);
  EXPECT_EQ(Ratio(-0.6, -0.3), "2.00");
  EXPECT_EQ(Ratio(-0.6, 0.0), "-");
  // A missing mode: no difference can be given.
  v.result.points[0].result.modes.pop_back();
  EXPECT_EQ(PctRange(Table1Of(v, 0)), "- (a mode of the table is missing)");
  EXPECT_EQ(Table1Claim(Table1Of(v, 0)).verdict, "not reproduced");
}

TEST(PaperFindingsTest, ConvergenceAgainstThePapersProcedures) {
  ConvergenceStats s{
      .runs = 50, .converged = 50, .min_iterations = 4, .max_iterations = 7, .total = 250};
  Claim c = ConvergenceClaim(s);
  EXPECT_EQ(c.paper, kConvergenceStatement);
  EXPECT_EQ(c.ours, "50 of 50 converge, in 4-7 iterations.");
  EXPECT_EQ(c.verdict, "reproduced (more iterations)");
  s.total = 150;  // mean 3 against the paper's 3.3
  EXPECT_EQ(ConvergenceClaim(s).verdict, "reproduced (fewer iterations)");
  s.converged = 49;
  EXPECT_EQ(ConvergenceClaim(s).verdict, "not reproduced");
  EXPECT_EQ(ConvergenceClaim(ConvergenceStats{}).verdict, "not reproduced");
  EXPECT_EQ(IterationComparison(kConvergence.mean), "as many iterations");
}

TEST(PaperFindingsTest, RulesTextFollowsTheThresholds) {
  const std::string r = VerdictRules();
  EXPECT_THAT(r, HasSubstr(fmt::format("within {}-{} per rev of neutral",
                                       FormatDouble(kNeutralBand), FormatDouble(kNearNeutral))));
  EXPECT_THAT(r, HasSubstr("at least 1.5 (partly: above 1.1)"));
  EXPECT_THAT(r, HasSubstr("own 11 % spread between its two programs (partly: 25 %)"));
  EXPECT_EQ(OnsetText(0.35), "≥ 0 from μ = 0.35");
  EXPECT_EQ(OnsetText(kNan), "never ≥ 0");
  EXPECT_EQ(MuList({}), "none");
  EXPECT_EQ(MuList({0.1, 0.25}), "0.1, 0.25");
}

}  // namespace
}  // namespace rotoraero::paper
