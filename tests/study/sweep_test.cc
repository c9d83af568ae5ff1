// Sweeps: parallel runs give the same results as serial ones, failing points are kept,
// bad values stop the sweep before any work, the output files say what they should.
#include "study/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "core/error.h"
#include "io/case_reader.h"
#include "study/sweep_output.h"
#include "support/test_support.h"

namespace rotoraero {
namespace {

using ::testing::HasSubstr;
using testing_support::ReadFile;
using testing_support::TempDir;

std::string CasePath(const std::string& name) {
  return std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + name;
}

// The paper's six coupled modes (the labels these tests expect; the default is 12).
const char* const kPaperBasis = "solution.modes=6";

auto Loader(const std::string& name, std::vector<std::string> sets = {}) {
  return [path = CasePath(name), sets](const std::vector<std::string>& overrides) {
    std::vector<std::string> all = sets;
    all.insert(all.end(), overrides.begin(), overrides.end());
    return LoadCase(path, all);
  };
}

TEST(ParallelForTest, RunsEveryIndexOnceAndRethrowsTheFirstError) {
  for (int jobs : {1, 2, 4}) {
    std::vector<std::atomic<int>> hits(50);
    EXPECT_THROW(ParallelFor(50, jobs,
                             [&](int i) {
                               ++hits[i];
                               if (i == 7 || i == 30) throw std::runtime_error(std::to_string(i));
                             }),
                 std::runtime_error);
    for (auto& h : hits) EXPECT_EQ(h.load(), 1);
    try {
      ParallelFor(50, jobs, [&](int i) {
        if (i == 7 || i == 30) throw std::runtime_error(std::to_string(i));
      });
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "7");  // the lowest index, whatever the threads did
    }
  }
  ParallelFor(0, 2, [](int) { FAIL(); });
}

// Rigid flapping blade: fast, with the exact damping -gamma/16 of the hover limit.
TEST(SweepTest, ResultsDoNotDependOnTheNumberOfThreads) {
  SweepSpec spec = ParseSweepSpec("0:0.3:0.1", {"model.flap_frequency=1,1.15"});
  SweepResult one = RunSweep(Loader("rigid-flap.toml"), spec, {.jobs = 1});
  SweepResult two = RunSweep(Loader("rigid-flap.toml"), spec, {.jobs = 2});
  EXPECT_EQ(one.jobs, 1);
  EXPECT_EQ(two.jobs, 2);
  ASSERT_EQ(one.points.size(), 8u);
  EXPECT_EQ(SweepExponentTable(spec, one).ToString(), SweepExponentTable(spec, two).ToString());
  EXPECT_EQ(SweepTipTable(spec, one).ToString(), SweepTipTable(spec, two).ToString());
  for (const SweepPointResult& p : one.points) {
    ASSERT_TRUE(p.result.ok()) << p.result.failure;
    ASSERT_EQ(p.result.modes.size(), 1u);
    EXPECT_NEAR(p.result.modes[0].zeta, -5.5 / 16, 1e-6);  // Liouville, any mu
  }
  // Point order: the --vary value outermost, mu innermost.
  EXPECT_EQ(one.points[5].point.Label(), "mu=0.1 flap_frequency=1.15");
  EXPECT_DOUBLE_EQ(one.points[5].input.model.flap_frequency, 1.15);
  EXPECT_DOUBLE_EQ(one.points[5].result.mu, 0.1);
}

TEST(SweepTest, AFailingPointIsKeptWithItsReasonAndTheSweepGoesOn) {
  // One Newton step cannot trim in forward flight; 50 can.
  SweepSpec spec = ParseSweepSpec("0:0.3:0.1", {"trim.max_iterations=1,50"});
  std::atomic<int> reported{0};
  SweepResult r = RunSweep(Loader("rigid-flap.toml"), spec,
                           {.jobs = 2, .on_point = [&](const SweepPointResult&) { ++reported; }});
  EXPECT_EQ(reported.load(), 8);
  ASSERT_EQ(r.points.size(), 8u);
  EXPECT_GE(r.failed(), 1);
  EXPECT_LE(r.failed(), 3);
  for (int i = 4; i < 8; ++i) EXPECT_TRUE(r.points[i].result.ok()) << i;
  const SweepPointResult& bad = r.points[3];  // mu = 0.3 with one step
  EXPECT_FALSE(bad.result.ok());
  EXPECT_EQ(bad.result.trim.reason, TerminationReason::kIterationLimit);  // the trim failed
  EXPECT_THAT(bad.result.failure, HasSubstr("trim"));

  CsvTable t = SweepExponentTable(spec, r);
  const std::string csv = t.ToString();
  EXPECT_THAT(csv, HasSubstr("3,1,0.3,,nan,nan,0,0,0,nan,"));
  EXPECT_THAT(SweepPointTable(spec, r).ToString(), HasSubstr("3,1,0.3,0,nan"));
}

TEST(SweepTest, APointWhoseStructureFailsIsKeptAndTheOthersRun) {
  // flap1 = 0.9 is below the zero-stiffness limit (1/rev): that line's structure fails
  // (the CLI refuses it when loading; RunSweep must survive a loader that does not).
  SweepSpec spec = ParseSweepSpec("0.1", {"blade.targets.flap1=0.9,1.125"});
  int done = 0;
  SweepResult r = RunSweep(Loader("stiff-inplane.toml"), spec,
                           {.jobs = 2, .on_point = [&](const SweepPointResult&) { ++done; }});
  EXPECT_EQ(done, 2);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_FALSE(r.points[0].result.ok());
  EXPECT_THAT(r.points[0].result.failure, HasSubstr("blade.targets.flap1"));
  EXPECT_EQ(r.points[0].result.mu, 0.1);
  EXPECT_TRUE(r.points[1].result.ok()) << r.points[1].result.failure;
  EXPECT_EQ(r.failed(), 1);
}

TEST(SweepTest, AnAnalysisThatThrowsFailsItsPointOnly) {
  // Lock number 0 is refused by the trim (the CLI refuses it when loading).
  SweepSpec spec = ParseSweepSpec("0.1,0.2", {"model.lock_number=0,5.5"});
  SweepResult r = RunSweep(Loader("rigid-flap.toml"), spec, {.jobs = 2});
  ASSERT_EQ(r.points.size(), 4u);
  EXPECT_FALSE(r.points[0].result.ok());
  EXPECT_FALSE(r.points[1].result.ok());
  EXPECT_THAT(r.points[1].result.failure, HasSubstr("model.lock_number"));
  EXPECT_TRUE(r.points[2].result.ok());
  EXPECT_TRUE(r.points[3].result.ok());
}

TEST(SweepTest, AReusedDirectoryLosesTheOldPlots) {
  const TempDir tmp("rotoraero-stale");
  const std::filesystem::path& dir = tmp.path();
  for (const char* f :
       {"real_flap9.png", "real_flap9.svg", "frequencies_7.gp", "tip_torsion.png", "notes.txt"})
    std::ofstream(dir / f) << "old";
  SweepSpec spec = ParseSweepSpec("0.1", {});
  SweepResult r = RunSweep(Loader("rigid-flap.toml"), spec);
  WriteSweepOutput(dir, "rigid", spec, r, {.plots = false});
  EXPECT_FALSE(std::filesystem::exists(dir / "real_flap9.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "real_flap9.svg"));
  EXPECT_FALSE(std::filesystem::exists(dir / "frequencies_7.gp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "tip_torsion.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.txt"));  // not ours: kept
  EXPECT_TRUE(std::filesystem::exists(dir / "results.csv"));
}

TEST(SweepTest, ABadValueStopsTheSweepBeforeAnyWork) {
  SweepSpec spec = ParseSweepSpec("0:0.2:0.1", {"model.lock_number=5,-1"});
  bool started = false;
  int done = 0;
  try {
    RunSweep(Loader("rigid-flap.toml"), spec,
             {.on_start = [&](int) { started = true; },
              .on_point = [&](const SweepPointResult&) { ++done; }});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("model.lock_number"));
  }
  EXPECT_FALSE(started);
  EXPECT_EQ(done, 0);
}

TEST(SweepTest, CsvAndJsonContents) {
  SweepSpec spec = ParseSweepSpec("0,0.2", {"model.lock_number=4,6"});
  SweepResult r = RunSweep(Loader("rigid-flap.toml"), spec, {.jobs = 2});
  const TempDir tmp("rotoraero-sweep");
  const auto dir = tmp / "sweep_csv_json";
  SweepOutput out = WriteSweepOutput(dir, "rigid-flap", spec, r, {.plots = false});
  EXPECT_EQ(out.files.size(), 4u);

  const std::string csv = ReadFile(dir / "results.csv");
  EXPECT_THAT(csv, HasSubstr("point,model.lock_number,mu,mode,real,imag,primary,converged,"
                             "ambiguous,participation,failure\n"));
  // Point 3: gamma = 6 at mu = 0.2, damping -6/16.
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  int rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    if (line.rfind("3,6,0.2,flap1,", 0) == 0) {
      const double real = std::stod(line.substr(std::string("3,6,0.2,flap1,").size()));
      EXPECT_NEAR(real, -6.0 / 16, 1e-6);
    }
  }
  EXPECT_EQ(rows, 4);

  auto j = nlohmann::json::parse(ReadFile(dir / "results.json"));
  EXPECT_EQ(j["case"], "rigid-flap");
  EXPECT_EQ(j["points_total"], 4);
  EXPECT_EQ(j["points_failed"], 0);
  ASSERT_EQ(j["points"].size(), 4u);
  EXPECT_EQ(j["points"][1]["values"]["model.lock_number"], 4.0);
  EXPECT_EQ(j["points"][1]["mu"], 0.2);
  EXPECT_TRUE(j["points"][1]["analysis"]["ok"]);
  EXPECT_EQ(j["sweep"]["mu"].size(), 2u);

  const std::string tip = ReadFile(dir / "tip_response.csv");
  EXPECT_THAT(tip, HasSubstr("point,model.lock_number,mu,psi_deg,flap,lag,torsion_deg\n"));
}

TEST(SweepTest, PlotsAreWrittenFromTheCsvFiles) {
  if (!FindGnuplot()) GTEST_SKIP() << "gnuplot not installed";
  SweepSpec spec = ParseSweepSpec("0:0.2:0.1", {});
  SweepResult r = RunSweep(Loader("rigid-flap.toml"), spec, {.jobs = 2});
  const TempDir tmp("rotoraero-sweep");
  const auto dir = tmp / "sweep_plots";
  SweepOutput out = WriteSweepOutput(dir, "rigid-flap", spec, r);
  EXPECT_FALSE(out.no_gnuplot);
  EXPECT_TRUE(out.plot_warning.empty()) << out.plot_warning;
  for (const char* f : {"real_flap1.png", "real_flap1.gp", "frequencies.svg", "tip_torsion.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_THAT(ReadFile(dir / "real_flap1.gp"), HasSubstr("'results.csv'"));
}

// Elastic blade: tracking keeps one label per mode from hover to mu = 0.1.
TEST(SweepTest, ElasticBladeLabelsStayConsistentAlongMu) {
  SweepSpec spec = ParseSweepSpec("0:0.1:0.05", {});
  SweepResult r = RunSweep(Loader("stiff-inplane.toml", {kPaperBasis}), spec, {.jobs = 2});
  ASSERT_EQ(r.points.size(), 3u);
  std::vector<std::string> labels0;
  for (const auto& m : r.points[0].result.modes) labels0.push_back(m.label);
  std::sort(labels0.begin(), labels0.end());
  EXPECT_EQ(labels0,
            (std::vector<std::string>{"flap1", "flap2", "flap3", "lag1", "lag2", "torsion1"}));
  for (const SweepPointResult& p : r.points) {
    ASSERT_TRUE(p.result.ok()) << p.result.failure;
    // Every phase of Fig. 2 is timed, and the phases add up to no more than the point.
    const PhaseTimes& t = p.result.times;
    for (Phase ph : {Phase::kTrim, Phase::kModes, Phase::kStructural, Phase::kAerodynamic,
                     Phase::kProjection, Phase::kSolver})
      EXPECT_GT(t[ph], 0.0) << PhaseName(ph);
    EXPECT_LE(t.total(), p.seconds);
    std::vector<std::string> labels;
    for (const auto& m : p.result.modes) labels.push_back(m.label);
    std::sort(labels.begin(), labels.end());
    EXPECT_EQ(labels, labels0);
  }
  // A mode's frequency moves little between neighbouring points.
  auto omega = [&](int i, const std::string& l) {
    for (const auto& m : r.points[i].result.modes)
      if (m.label == l) return m.omega;
    return -1.0;
  };
  for (const std::string& l : labels0) {
    EXPECT_NEAR(omega(1, l), omega(0, l), 0.05) << l;
    EXPECT_NEAR(omega(2, l), omega(1, l), 0.05) << l;
  }
}

// Stiff blade with the CG behind the EA: flap1 and lag1 lock onto 1.5/rev in turn at
// high mu (real multiplier pairs). Tracked from hover, every point still carries each of
// the six labels exactly once as a curve (primary row), and no exponent is left unlabelled.
TEST(SweepTest, EveryLabelSurvivesFrequencyLocks) {
  SweepSpec spec = ParseSweepSpec("0:0.5:0.05", {"blade.x_I=-0.05"});
  SweepResult r = RunSweep(Loader("stiff-inplane.toml", {kPaperBasis}), spec, {.jobs = 2});
  int locked = 0;
  for (const SweepPointResult& p : r.points) {
    ASSERT_TRUE(p.result.ok()) << p.result.failure;
    std::map<std::string, int> count;
    for (const auto& m : p.result.modes) {
      EXPECT_FALSE(m.label.empty()) << "mu " << p.result.mu;
      ++count[m.label];
      locked += m.is_real;
    }
    EXPECT_EQ(count.size(), 6u) << "mu " << p.result.mu;
    for (const auto& [label, n] : count) EXPECT_LE(n, 2) << label << " at mu " << p.result.mu;
  }
  EXPECT_GT(locked, 0);  // the case does exercise the locks
}

}  // namespace
}  // namespace rotoraero
