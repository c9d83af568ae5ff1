// `rotoraero paper`: the item list, the verdict rules on synthetic inputs, and a small
// report written end to end.
#include "study/paper.h"
#include "study/paper_verdicts.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/analysis.h"
#include "core/error.h"
#include "fem/structure.h"
#include "study/paper_runs.h"
#include "support/test_support.h"

namespace rotoraero {
namespace {

using ::testing::HasSubstr;
using testing_support::ReadFile;
using testing_support::TempDir;

TEST(PaperItemsTest, ParsesListsInReportOrder) {
  EXPECT_EQ(ParsePaperItems("").size(), 13u);
  EXPECT_EQ(ParsePaperItems("fig05, Table1,FIG4"),
            (std::vector<std::string>{"table1", "fig4", "fig5"}));
  EXPECT_EQ(ParsePaperItems("fig12,fig12"), (std::vector<std::string>{"fig12"}));
  try {
    ParsePaperItems("fig4,fig13");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--only"));
    EXPECT_THAT(e.what(), HasSubstr("'fig13'"));
    EXPECT_THAT(e.what(), HasSubstr("table1 and fig1 to fig12"));
  }
  EXPECT_THROW(ParsePaperItems("fig4,"), InputError);
}

TEST(PaperItemsTest, CountsTheAnalysesEachItemNeeds) {
  // Table 1: the paper's basis, the converged basis, five what-if values.
  EXPECT_EQ(PaperAnalysisCount({"table1"}), 1 + 1 + 5);
  EXPECT_EQ(PaperAnalysisCount({"table1", "fig1"}), 8);
  // 3 offsets x 11 mu, with the paper's basis and the converged one; Fig. 4 (and 8) also
  // 3 offsets x 6 mu under the coupled trim.
  EXPECT_EQ(PaperAnalysisCount({"fig4", "fig5"}), 2 * 33 + 18);
  EXPECT_EQ(PaperAnalysisCount({"fig8"}), 2 * 33 + 18);
  EXPECT_EQ(PaperAnalysisCount({"fig10", "fig11", "fig12"}), 2 * 33);
  EXPECT_EQ(PaperAnalysisCount({"fig3"}), 60);  // 2 blades x 6 e_R x 5 mu, paper's basis
  EXPECT_EQ(PaperAnalysisCount({"fig4", "fig6"}),
            2 * (11 + 22 + 22) + 18);                           // one baseline per blade
  EXPECT_EQ(PaperAnalysisCount({"fig2"}), 2 * (11 + 22 + 22));  // the paper's basis only
  EXPECT_EQ(PaperAnalysisCount(ParsePaperItems("")), 8 + 2 * 2 * (11 + 22 + 22) + 60 + 2 * 18);
}

TEST(PaperVerdictTest, ThresholdsOfTheRules) {
  EXPECT_EQ(Verdict(true, false), "reproduced");
  EXPECT_EQ(Verdict(false, true), "partly reproduced");
  EXPECT_EQ(Verdict(false, false), "not reproduced");
  // An instability: positive, or within the band of neutral.
  EXPECT_EQ(InstabilityVerdict(0.00048), "reproduced");
  EXPECT_EQ(InstabilityVerdict(-0.0002), "partly reproduced");
  EXPECT_EQ(InstabilityVerdict(-0.016), "not reproduced");
  EXPECT_EQ(InstabilityVerdict(-0.016, 0.02), "partly reproduced");
  EXPECT_EQ(InstabilityVerdict(std::nan("")), "not reproduced");
  EXPECT_EQ(RatioVerdict(1.5), "reproduced");
  EXPECT_EQ(RatioVerdict(1.2), "partly reproduced");
  EXPECT_EQ(RatioVerdict(0.9), "not reproduced");
  EXPECT_EQ(Table1Verdict(0.11), "reproduced");
  EXPECT_EQ(Table1Verdict(0.2), "partly reproduced");
  EXPECT_EQ(Table1Verdict(0.5), "not reproduced");
  EXPECT_EQ(CostVerdict(0.05), "reproduced");
  EXPECT_EQ(CostVerdict(0.6), "not reproduced");
}

TEST(PaperVerdictTest, ToleranceStudy) {
  // Loosest first: evaluations fall as e_R is relaxed; the loosest converges mostly and
  // moves the real parts by less than 1e-3.
  std::vector<ToleranceStat> good = {
      {1e-3, 200, 9, 10, 5e-4}, {1e-6, 800, 10, 10, 1e-7}, {1e-10, 3000, 10, 10, 0}};
  ToleranceVerdictResult v = ToleranceVerdict(good);
  EXPECT_TRUE(v.falls);
  EXPECT_TRUE(v.acceptable);
  EXPECT_EQ(v.verdict, "reproduced");
  // The trend alone.
  std::vector<ToleranceStat> loose = good;
  loose[0].converged = 3;
  v = ToleranceVerdict(loose);
  EXPECT_TRUE(v.falls);
  EXPECT_FALSE(v.acceptable);
  EXPECT_EQ(v.verdict, "partly reproduced");
  loose[0].converged = 9;
  loose[0].max_dzeta = 2e-3;
  EXPECT_FALSE(ToleranceVerdict(loose).acceptable);
  // A rise within 5 % is noise; a fall to less than half is needed.
  std::vector<ToleranceStat> flat = {{1e-3, 441, 0, 10, 0.1},
                                     {1e-5, 765, 0, 10, 1e-3},
                                     {1e-6, 759, 3, 10, 6e-5},
                                     {1e-10, 2644, 10, 10, 0}};
  EXPECT_TRUE(ToleranceVerdict(flat).falls);
  EXPECT_EQ(ToleranceVerdict(flat).verdict, "partly reproduced");
  flat[0].evaluations = 1400;
  EXPECT_FALSE(ToleranceVerdict(flat).falls);
  // Neither: the count rises somewhere and the loosest fails.
  std::vector<ToleranceStat> bad = {{1e-3, 900, 0, 10, 0.1}, {1e-10, 800, 10, 10, 0}};
  v = ToleranceVerdict(bad);
  EXPECT_FALSE(v.falls);
  EXPECT_EQ(v.verdict, "not reproduced");
  EXPECT_EQ(ToleranceVerdict({}).verdict, "not reproduced");
}

TEST(PaperVerdictTest, SurvivalAndFamilySums) {
  EXPECT_EQ(Survival("reproduced", "reproduced"), "survives");
  EXPECT_EQ(Survival("reproduced", "not reproduced"), "changes: reproduced -> not reproduced");
  EXPECT_EQ(Survival("reproduced", ""), "");
  FamilySums f = SumByFamily({{"flap1", -0.3},
                              {"flap2", -0.2},
                              {"lag2", -0.01},
                              {"torsion1", -0.2},
                              {"torsion2", -0.1},
                              {"?", -5.0},
                              {"torsion3", std::nan("")}});
  EXPECT_DOUBLE_EQ(f.flap, -0.5);
  EXPECT_DOUBLE_EQ(f.lag, -0.01);
  EXPECT_DOUBLE_EQ(f.torsion, -0.1 - 0.2);
  EXPECT_EQ(f.n_flap, 2);
  EXPECT_EQ(f.n_lag, 1);
  EXPECT_EQ(f.n_torsion, 2);
}

TEST(PaperVerdictTest, ChangeBetweenTrims) {
  const double nan = std::nan("");
  // Point 2 moves most (|-0.01 - 0.02| = 0.03); point 3 has no coupled value (failed),
  // point 4 no rigid value (not compared, not missing).
  TrimChange c = CompareTrims({-0.10, -0.05, 0.02, 0.01, nan}, {-0.11, -0.04, -0.01, nan, 0.5});
  EXPECT_NEAR(c.largest, 0.03, 1e-15);
  EXPECT_EQ(c.at, 2);
  EXPECT_EQ(c.compared, 3);
  EXPECT_EQ(c.missing, 1);
  // A shorter coupled list: the points beyond it are missing.
  c = CompareTrims({-0.1, -0.2}, {-0.1});
  EXPECT_EQ(c.largest, 0.0);
  EXPECT_EQ(c.at, 0);
  EXPECT_EQ(c.missing, 1);
  // Nothing to compare.
  c = CompareTrims({-0.1}, {nan});
  EXPECT_TRUE(std::isnan(c.largest));
  EXPECT_EQ(c.at, -1);
  EXPECT_EQ(c.compared, 0);
  EXPECT_EQ(c.missing, 1);
}

TEST(PaperTest, Table1AndFigure1Report) {
  const TempDir tmp("rotoraero-paper");
  const auto dir = tmp / "paper_table1";
  int points = 0;
  PaperSummary s = RunPaper({.output = dir,
                             .items = {"table1", "fig1"},
                             .jobs = 2,
                             .plots = false,
                             .on_point = [&](const std::string&, bool) { ++points; }});
  EXPECT_EQ(s.analyses, 8);
  EXPECT_EQ(points, 8);
  EXPECT_EQ(s.failed, 0);
  ASSERT_FALSE(s.files.empty());
  EXPECT_EQ(s.files.front(), dir / "REPORT.md");
  const std::string md = ReadFile(dir / "REPORT.md");
  EXPECT_THAT(md, HasSubstr("## Table 1"));
  EXPECT_THAT(md, HasSubstr("| flap1 | -0."));
  EXPECT_THAT(md, HasSubstr("-0.3819"));  // the paper's column (A), quoted
  EXPECT_THAT(md, HasSubstr("## Figure 1"));
  EXPECT_THAT(md, HasSubstr("| Table 1 |"));  // in the summary
  // Both bases, the family sums and the what-if table, all computed.
  EXPECT_THAT(md, HasSubstr("**With 12 coupled modes:**"));
  EXPECT_THAT(md, HasSubstr("| torsion | -0.6169 |"));  // the paper's family sum, quoted
  EXPECT_THAT(md, HasSubstr("| blade.chord = 0.0733"));
  EXPECT_THAT(md, ::testing::Not(HasSubstr("γ/16")));
  ASSERT_EQ(s.verdicts.size(), 2u);
  EXPECT_EQ(s.verdicts[0].item, "Table 1");
  EXPECT_FALSE(s.verdicts[0].converged.empty());
  EXPECT_TRUE(s.verdicts[1].converged.empty());  // Fig. 1: no stability verdict
  const std::string summary = ReadFile(dir / "SUMMARY.md");
  EXPECT_THAT(summary, HasSubstr("| Table 1 |"));
  EXPECT_THAT(summary, ::testing::Not(HasSubstr(" s on ")));  // no times

  // table1.csv: every paper mode with our value beside the paper's.
  const std::string csv = ReadFile(dir / "table1.csv");
  EXPECT_THAT(csv, HasSubstr("mode,ours,paper_A,paper_B,ours_vs_A,ours_vs_B,ours_converged\n"));
  for (const char* m : {"lag2,", "flap1,", "flap2,", "torsion1,", "torsion2,"})
    EXPECT_THAT(csv, HasSubstr(std::string("\n") + m)) << m;
  EXPECT_TRUE(std::filesystem::exists(dir / "fig01.csv"));
}

// The pool of RunPaper starts the costliest points first: coupled trims, then the
// converged basis, higher mu first; equal costs in the given order.
TEST(PaperTest, JobsStartCostliestFirst) {
  auto job = [](double mu, bool coupled, bool converged) {
    PaperJob j;
    j.mu = mu;
    j.coupled_trim = coupled;
    j.converged_basis = converged;
    return j;
  };
  const std::vector<PaperJob> jobs = {job(0.5, false, false), job(0.1, true, false),
                                      job(0.5, false, true), job(0.5, false, false),
                                      job(0.4, true, false)};
  EXPECT_EQ(PaperJobOrder(jobs), (std::vector<int>{4, 1, 2, 0, 3}));
}

// RunPaper analyses a case that two runs share (same blade and overrides, e.g. Fig. 1's
// coupled validation point and the stiff baseline family at mu = 0.4) once and copies
// the result: a recompute gives the same numbers to the bit.
TEST(PaperTest, ASharedCaseRecomputedGivesTheSameResult) {
  const Case c = paper::Baseline(paper::BladeKind::kStiff,
                                 {paper::kPaperMethod, paper::kPaperBasis, "flight.mu=0.4"});
  const Structure s = BuildStructure(c);
  const AnalysisResult a = Analyze(c, s, 0.4), b = Analyze(c, s, 0.4);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (size_t i = 0; i < a.modes.size(); ++i) {
    EXPECT_EQ(a.modes[i].zeta, b.modes[i].zeta);
    EXPECT_EQ(a.modes[i].label, b.modes[i].label);
  }
  EXPECT_EQ(a.response.response.sample_matrix(), b.response.response.sample_matrix());
}

}  // namespace
}  // namespace rotoraero
