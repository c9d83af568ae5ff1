// `rotoraero paper`: the item list, and a small report written end to end.
#include "study/paper.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace rotoraero {
namespace {

using ::testing::HasSubstr;

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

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
  EXPECT_EQ(PaperAnalysisCount({"table1"}), 1);
  EXPECT_EQ(PaperAnalysisCount({"table1", "fig1"}), 2);
  EXPECT_EQ(PaperAnalysisCount({"fig4", "fig5"}), 33);  // 3 offsets x 11 mu
  EXPECT_EQ(PaperAnalysisCount({"fig10", "fig11", "fig12"}), 33);
  EXPECT_EQ(PaperAnalysisCount({"fig3"}), 60);               // 2 blades x 6 e_R x 5 mu
  EXPECT_EQ(PaperAnalysisCount({"fig4", "fig6"}), 11 + 22 + 22);  // one baseline per blade
  EXPECT_EQ(PaperAnalysisCount(ParsePaperItems("")), 1 + 1 + 2 * (11 + 22 + 22) + 60);
}

TEST(PaperTest, Table1AndFigure1Report) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "paper_table1";
  std::filesystem::remove_all(dir);
  int points = 0;
  PaperSummary s = RunPaper({.output = dir,
                             .items = {"table1", "fig1"},
                             .jobs = 2,
                             .plots = false,
                             .on_point = [&](const std::string&, bool) { ++points; }});
  EXPECT_EQ(s.analyses, 2);
  EXPECT_EQ(points, 2);
  EXPECT_EQ(s.failed, 0);
  ASSERT_FALSE(s.files.empty());
  EXPECT_EQ(s.files.front(), dir / "REPORT.md");
  const std::string md = Slurp(dir / "REPORT.md");
  EXPECT_THAT(md, HasSubstr("## Table 1"));
  EXPECT_THAT(md, HasSubstr("| flap1 | -0."));
  EXPECT_THAT(md, HasSubstr("-0.3819"));  // the paper's column (A), quoted
  EXPECT_THAT(md, HasSubstr("## Figure 1"));
  EXPECT_THAT(md, HasSubstr("| Table 1 |"));  // in the summary

  // table1.csv: every paper mode with our value beside the paper's.
  const std::string csv = Slurp(dir / "table1.csv");
  EXPECT_THAT(csv, HasSubstr("mode,ours,paper_A,paper_B,ours_vs_A,ours_vs_B\n"));
  for (const char* m : {"lag2,", "flap1,", "flap2,", "torsion1,", "torsion2,"})
    EXPECT_THAT(csv, HasSubstr(std::string("\n") + m)) << m;
  EXPECT_TRUE(std::filesystem::exists(dir / "fig01.csv"));
}

}  // namespace
}  // namespace rotoraero
