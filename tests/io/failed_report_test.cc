// A failed analysis prints its last iterate marked as not a result, in sensible form.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include "io/analysis_report.h"

namespace rotoraero {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

AnalysisResult Diverged() {
  AnalysisResult r;
  r.mu = 0.3;
  r.trim.SetConverged("trim converged in 3 Newton steps");
  r.response.SetNotConverged(TerminationReason::kIterationLimit,
                             "did not converge in 20 iterations");
  r.failure = "quasilinearization: did not converge";
  r.tip.psi_deg = {0.0, 180.0};
  r.tip.flap = {0.0, 0.0};
  r.tip.lag = {0.0, 0.0};
  r.tip.torsion_deg = {-3.2e89, 1.5e88};
  IdentifiedMode m;
  m.label = "lag2";
  m.zeta = 3.1e29;
  m.omega = 8.7;
  r.modes = {m};
  return r;
}

TEST(FailedReportTest, LastIterateIsNotAResult) {
  const std::string s = AnalysisTable("x", Diverged());
  EXPECT_THAT(s, HasSubstr("tip torsion between -3.200e+89 and 1.500e+88 deg (last iterate, "
                           "NOT A RESULT)"));
  EXPECT_THAT(s, HasSubstr("1 with constant coefficients) (last iterate, NOT A RESULT)"));
  EXPECT_THAT(s, HasSubstr("3.100e+29"));
  EXPECT_THAT(s, Not(HasSubstr("UNSTABLE")));  // no verdict from a diverged iterate
  EXPECT_FALSE(std::regex_search(s, std::regex("[0-9]{20}")));  // no 90-digit numbers
}

TEST(FailedReportTest, TheJsonOfAFailedRunIsNotStable) {
  AnalysisResult r = Diverged();
  for (auto& m : r.modes) m.zeta = -1.0;  // a last iterate that looks stable
  EXPECT_FALSE(AnalysisJson("x", r)["stability"]["stable"].get<bool>());
  // The run says how it ended, by its failed stage.
  EXPECT_EQ(AnalysisJson("x", r)["termination"], "not_converged");
  EXPECT_EQ(AnalysisJson("x", r)["reason"], "iteration_limit");
  EXPECT_EQ(AnalysisJson("x", r)["response"]["reason"], "iteration_limit");
  EXPECT_EQ(AnalysisJson("x", r)["trim"]["termination"], "converged");
  r.response.SetConverged("converged in 3 iterations");
  EXPECT_EQ(AnalysisJson("x", r)["stability"]["stable"].get<bool>(), r.ok());
}

TEST(FailedReportTest, AFailedTrimIsNotAResult) {
  TrimResult t;
  t.SetFailed(TerminationReason::kSingularMatrix, "singular Jacobian");
  t.theta0 = 1e30;
  const std::string s = TrimTable("x", 0.3, t);
  EXPECT_THAT(s, HasSubstr("(last iterate, NOT A RESULT)"));
  EXPECT_THAT(s, HasSubstr("e+31 deg"));
  EXPECT_THAT(s, HasSubstr("singular Jacobian"));
  const nlohmann::json j = TrimJson(0.3, t);
  EXPECT_EQ(j["termination"], "failed");
  EXPECT_EQ(j["reason"], "singular_matrix");
  EXPECT_EQ(j["message"], "singular Jacobian");
}

TEST(FailedReportTest, AConvergedResultKeepsItsFixedFormat) {
  AnalysisResult r = Diverged();
  r.response.SetConverged("converged in 3 iterations");
  r.tip.torsion_deg = {-1.4115, -0.1556};
  r.modes[0].zeta = -0.00068;
  const std::string s = AnalysisTable("x", r);
  EXPECT_THAT(s, HasSubstr("tip torsion between -1.4115 and -0.1556 deg\n"));
  EXPECT_THAT(s, HasSubstr("-0.00068      8.70000    0.00  stable"));
  EXPECT_THAT(s, Not(HasSubstr("NOT A RESULT")));
}

// An exponent below the round-off floor of Phi(2 pi) (FloquetExponent::trusted) is
// marked in the JSON and the table; the others are not.
TEST(FailedReportTest, AnExponentBelowRoundOffIsMarkedNotTrusted) {
  AnalysisResult r = Diverged();
  r.response.SetConverged("converged in 3 iterations");
  r.modes[0].zeta = -0.01;
  r.modes[0].exponent = 0;
  IdentifiedMode damped = r.modes[0];
  damped.label = "torsion9";
  damped.zeta = -9.0;
  damped.exponent = 1;
  r.modes.push_back(damped);
  r.response.floquet.exponents.resize(2);
  r.response.floquet.exponents[1].trusted = false;
  const nlohmann::json e = AnalysisJson("x", r)["stability"]["exponents"];
  EXPECT_TRUE(e[0]["trusted"].get<bool>());
  EXPECT_FALSE(e[1]["trusted"].get<bool>());
  const std::string s = AnalysisTable("x", r);
  EXPECT_THAT(s, HasSubstr("not trusted"));
  EXPECT_EQ(s.find("not trusted"), s.rfind("not trusted"));
  EXPECT_GT(s.find("not trusted"), s.find("torsion9"));
}

// A real part within the exponents' accuracy of 0 (the vacuum blade) is neutral: its
// sign is round-off and no verdict of stable or unstable is printed.
TEST(FailedReportTest, ARealPartWithinTheAccuracyOfZeroIsNeutral) {
  AnalysisResult r = Diverged();
  r.response.SetConverged("converged in 3 iterations");
  r.modes[0].zeta = 1.5e-15;
  const std::string s = AnalysisTable("x", r);
  EXPECT_THAT(s, HasSubstr("neutral"));
  EXPECT_THAT(s, Not(HasSubstr("UNSTABLE")));
  r.modes[0].zeta = 2e-6;
  EXPECT_THAT(AnalysisTable("x", r), HasSubstr("UNSTABLE"));
}

}  // namespace
}  // namespace rotoraero
