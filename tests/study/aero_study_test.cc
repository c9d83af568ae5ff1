// The aero study's machinery with variants of this build's keys: each variant is run
// with its overrides, a variant the case reader rejects is reported not run, a failed
// point carries its termination and no number, the report's sentences quote the CSV's
// numbers, and an error of the reference stops the study before any work.
#include "study/aero_study.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/format.h"
#include "support/test_support.h"

namespace rotoraero {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing_support::MessageOf;
using testing_support::ReadFile;
using testing_support::TempDir;

// The rows of a CSV file (no quoted commas before the last column, as the study writes
// them), each as column -> text.
std::vector<std::map<std::string, std::string>> ReadCsv(const std::filesystem::path& p) {
  std::istringstream in(ReadFile(p));
  std::string line;
  std::vector<std::string> cols;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream ls(s);
    while (std::getline(ls, cell, ',')) out.push_back(cell);
    if (!s.empty() && s.back() == ',') out.push_back("");
    return out;
  };
  if (!std::getline(in, line)) return rows;
  cols = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < cols.size() && i < cells.size(); ++i) row[cols[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

const std::map<std::string, std::string>& Row(
    const std::vector<std::map<std::string, std::string>>& rows, const std::string& variant,
    const std::string& mu) {
  for (const auto& r : rows)
    if (r.at("variant") == variant && r.at("mu") == mu) return r;
  static const std::map<std::string, std::string> none;
  ADD_FAILURE() << "no row " << variant << " mu " << mu;
  return none;
}

std::string Get(const std::map<std::string, std::string>& row, const std::string& col) {
  auto it = row.find(col);
  return it == row.end() ? "" : it->second;
}

// The stiff baseline as the study reads it, at two advance ratios with the paper's basis.
AeroStudyOptions SmallStudy(const std::filesystem::path& out) {
  AeroStudyOptions o;
  o.output = out;
  o.mu = {0.2, 0.3};
  o.blades = {PaperBaselines().front()};
  o.sets = PaperFigureSets();
  o.jobs = 2;
  o.plots = false;
  o.variants = {
      {"reference", "reference", {}, ""},
      {"lift-slope", "lift slope 5.7", {"rotor.lift_slope=5.7"}, ""},
      {"unknown", "a key this build lacks", {"aero.no_such_key=1"}, ""},
      {"one-iteration", "one iteration", {"solution.ql_max_iterations=1"}, ""},
  };
  return o;
}

TEST(AeroStudyTest, RunsTheVariantsAndTheReportQuotesTheCsv) {
  TempDir dir("aero-study");
  const AeroStudyOptions o = SmallStudy(dir / "out");
  int points = 0, not_run_points = 0;
  std::string not_run_label;
  AeroStudyOptions with_progress = o;
  with_progress.on_point = [&](const std::string&, bool) { ++points; };
  with_progress.on_not_run = [&](const std::string& label, const std::string&, int n) {
    not_run_label = label;
    not_run_points += n;
  };
  const AeroStudySummary s = RunAeroStudy(with_progress);
  ASSERT_EQ(s.runs.size(), 4u);
  EXPECT_EQ(AeroStudyAnalysisCount(o), 8);
  EXPECT_EQ(s.analyses, 6);
  EXPECT_EQ(points, 6);
  EXPECT_EQ(s.not_run, 1);
  EXPECT_EQ(not_run_points, 2);
  EXPECT_EQ(not_run_label, "stiff-inplane unknown");
  // The override code's own message, at --set, naming the key.
  EXPECT_THAT(s.runs[2].not_run, HasSubstr("--set"));
  EXPECT_THAT(s.runs[2].not_run, HasSubstr("aero.no_such_key"));
  EXPECT_TRUE(s.runs[2].sweep.points.empty());
  // The variants' cases carry their overrides.
  ASSERT_EQ(s.runs[1].sweep.points.size(), 2u);
  EXPECT_EQ(s.runs[1].sweep.points[0].input.rotor.lift_slope, 5.7);
  EXPECT_NE(s.runs[0].sweep.points[0].input.rotor.lift_slope, 5.7);
  EXPECT_EQ(s.runs[0].sweep.points[0].input.solution.modes, 6);
  EXPECT_EQ(s.failed, 2);  // one iteration cannot converge
  for (const SweepPointResult& p : s.runs[3].sweep.points) EXPECT_FALSE(p.result.ok());

  const auto rows = ReadCsv(dir / "out" / "stiff-inplane.csv");
  ASSERT_EQ(rows.size(), 8u);  // 4 variants x 2 mu, the not-run one included
  const auto& ref = Row(rows, "reference", "0.3");
  const auto& lift = Row(rows, "lift-slope", "0.3");
  EXPECT_EQ(Get(ref, "ok"), "1");
  EXPECT_EQ(Get(ref, "termination"), "converged");
  // The CSV's numbers are the runs'; the family's least damped is its largest real part.
  const AeroStudyExponent lag = LeastDamped(s.runs[0].sweep.points[1].result, "lag");
  EXPECT_THAT(lag.mode, ::testing::StartsWith("lag"));
  EXPECT_EQ(Get(ref, "lag_mode"), lag.mode);
  EXPECT_EQ(Get(ref, "lag_real"), FormatDouble(lag.real));
  for (const IdentifiedMode& m : s.runs[0].sweep.points[1].result.modes)
    if (m.label.rfind("lag", 0) == 0) {
      EXPECT_LE(m.zeta, lag.real) << m.label;
    }
  EXPECT_EQ(Get(ref, "lag1_real"),
            FormatDouble(LeastDamped(s.runs[0].sweep.points[1].result, "lag1", true).real));
  const double a = std::strtod(Get(ref, "lag1_real").c_str(), nullptr);
  const double b = std::strtod(Get(lift, "lag1_real").c_str(), nullptr);
  ASSERT_TRUE(std::isfinite(a) && std::isfinite(b));
  EXPECT_NE(a, b);  // the lift slope changes the lag damping
  // Not run and failed rows: the termination, no number.
  const auto& unknown = Row(rows, "unknown", "0.3");
  EXPECT_EQ(Get(unknown, "termination"), "not_run");
  EXPECT_EQ(Get(unknown, "lag1_real"), "nan");
  const auto& failed = Row(rows, "one-iteration", "0.2");
  EXPECT_EQ(Get(failed, "ok"), "0");
  EXPECT_EQ(Get(failed, "termination"), "not_converged");
  EXPECT_EQ(Get(failed, "reason"), "iteration_limit");
  EXPECT_EQ(Get(failed, "lag1_real"), "nan");
  EXPECT_EQ(Get(failed, "lag_mode"), "");

  const std::string md = ReadFile(dir / "out" / "aero-study.md");
  ASSERT_FALSE(md.empty());
  EXPECT_EQ(s.files.front(), dir / "out" / "aero-study.md");
  // The sentence at mu 0.3 quotes the CSV's values, to the report's 5 decimals.
  EXPECT_THAT(md, HasSubstr(fmt::format("At μ = 0.3 it moves the real part of the lag1 exponent "
                                        "of the stiff in-plane blade from {} to {} 1/rev ({}, {})",
                                        Fixed(a, 5), Fixed(b, 5), Fixed(b - a, 5, true),
                                        b < a ? "more damped" : "less damped")));
  EXPECT_THAT(md, HasSubstr("| 0.3 | " + Fixed(a, 5) + " | " + Fixed(b, 5) + " |"));
  EXPECT_THAT(md, HasSubstr("**a key this build lacks** (`aero.no_such_key=1`). Not run: "));
  EXPECT_THAT(md, HasSubstr("At μ = 0.3 its analysis failed (not_converged (iteration_limit)"));
  EXPECT_THAT(md, HasSubstr("failed: not_converged"));
  EXPECT_THAT(md, Not(HasSubstr("nan")));
}

TEST(AeroStudyTest, AnErrorOfTheReferenceStopsTheStudyBeforeAnyWork) {
  TempDir dir("aero-study");
  AeroStudyOptions o = SmallStudy(dir / "out");
  o.variants.front().overrides = {"aero.no_such_key=1"};
  int points = 0;
  o.on_point = [&](const std::string&, bool) { ++points; };
  EXPECT_THAT(MessageOf<InputError>([&] { RunAeroStudy(o); }), HasSubstr("aero.no_such_key"));
  o = SmallStudy(dir / "out");
  o.mu = {0.3, 1.5};  // out of flight.mu's range
  EXPECT_THAT(MessageOf<InputError>([&] { RunAeroStudy(o); }), HasSubstr("flight.mu"));
  EXPECT_EQ(points, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  o.variants.clear();
  EXPECT_THAT(MessageOf<InputError>([&] { RunAeroStudy(o); }), HasSubstr("no variants"));
}

TEST(AeroStudyTest, TheDefaultVariantsAndTheAirfoilTable) {
  const std::vector<AeroVariant> v = DefaultAeroVariants();
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0].name, "quasi-steady (paper)");
  EXPECT_TRUE(v[0].overrides.empty());
  EXPECT_EQ(v[1].name, "NACA 0012, M_tip 0.6");
  EXPECT_THAT(v[1].overrides, ::testing::Contains("aero.model=table"));
  EXPECT_THAT(v[1].overrides, ::testing::Contains("rotor.tip_mach=0.6"));
  EXPECT_THAT(v[2].overrides, ::testing::Contains("aero.prandtl_glauert=true"));
  EXPECT_THAT(v[3].overrides, ::testing::ElementsAre("inflow.model=linear"));
  EXPECT_THAT(v[4].overrides, ::testing::ElementsAre("inflow.model=dynamic"));
  const std::filesystem::path shipped =
      std::filesystem::path(ROTORAERO_SOURCE_DIR) / "cases" / "airfoils" / "naca0012.c81";
  if (std::filesystem::exists(shipped)) {
    EXPECT_EQ(v[1].unavailable, "");
    EXPECT_THAT(
        v[1].overrides,
        ::testing::Contains("aero.table='" + FindAirfoilTable("naca0012.c81", {}).string() + "'"));
  } else {
    EXPECT_THAT(v[1].unavailable, HasSubstr("naca0012.c81"));
  }
  // A given cases directory: its airfoils/ table, or an error naming the option.
  TempDir dir("aero-study");
  EXPECT_THAT(MessageOf<InputError>([&] { DefaultAeroVariants(dir.path()); }),
              HasSubstr("--cases-dir"));
  std::filesystem::create_directories(dir / "airfoils");
  std::ofstream(dir / "airfoils" / "naca0012.c81") << "table\n";
  const std::vector<AeroVariant> given = DefaultAeroVariants(dir.path());
  EXPECT_EQ(given[1].unavailable, "");
  EXPECT_THAT(given[1].overrides,
              ::testing::Contains(
                  "aero.table='" +
                  std::filesystem::absolute(dir / "airfoils" / "naca0012.c81").string() + "'"));
  // The report quotes the table by its file name, the same on every machine.
  EXPECT_EQ(OverridesText(given[1].overrides),
            "`aero.model=table`, `aero.table='naca0012.c81'`, `rotor.tip_mach=0.6`");
  EXPECT_EQ(OverridesText({"aero.table=\"dir/it's.c81\""}), "`aero.table=\"it's.c81\"`");
  EXPECT_EQ(OverridesText({}), "(none)");
}

}  // namespace
}  // namespace rotoraero
