// The command-line program as a user runs it: exit status, output formats, errors.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct CliRun {
  int status;
  std::string out;
};

// Runs the rotoraero binary with `args` (stdout captured, stderr merged if asked).
CliRun Rotoraero(const std::string& args, bool merge_stderr = false) {
  std::string cmd =
      std::string(ROTORAERO_BINARY) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe.get())) > 0) out.append(buf.data(), n);
  int status = pclose(pipe.release());
  return {WEXITSTATUS(status), out};
}

std::string Case(const std::string& name) {
  return std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + name;
}

TEST(CliTest, ModesJsonGivesTheTargets) {
  CliRun r = Rotoraero("modes " + Case("stiff-inplane.toml") + " --uncoupled --format json");
  ASSERT_EQ(r.status, 0);
  auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["modes"].size(), 3u);
  std::map<std::string, double> f;
  for (const auto& m : j["modes"]) f[m["label"]] = m["frequency"];
  EXPECT_NEAR(f["flap1"], 1.125, 1e-3);
  EXPECT_NEAR(f["lag1"], 1.42, 1e-3);
  EXPECT_NEAR(f["torsion1"], 3.17, 3e-3);
  const auto& m0 = j["modes"][0];
  EXPECT_EQ(m0["index"], 1);
  EXPECT_TRUE(m0.contains("energy"));
  EXPECT_EQ(m0["shape"]["x"].size(), m0["shape"]["flap"].size());
}

TEST(CliTest, ModesTableAndSet) {
  CliRun r =
      Rotoraero("modes " + Case("soft-inplane.toml") + " --count 3 --set blade.targets.lag1=0.8");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("lag1"), std::string::npos);
  EXPECT_NE(r.out.find("0.80"), std::string::npos);
}

TEST(CliTest, BadInputExitsWithStatusTwoAndNamesTheKey) {
  CliRun r = Rotoraero("modes " + Case("stiff-inplane.toml") + " --set blade.x_I=0.9", true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("blade.x_I"), std::string::npos);
  CliRun missing = Rotoraero("modes /nonexistent.toml", true);
  EXPECT_EQ(missing.status, 2);
  CliRun unknown =
      Rotoraero("modes " + Case("stiff-inplane.toml") + " --set blade.nonsense=1", true);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.out.find("blade.nonsense"), std::string::npos);
  CliRun badopt = Rotoraero("modes " + Case("stiff-inplane.toml") + " --format xml", true);
  EXPECT_EQ(badopt.status, 2);
}

// The rigid flapping blade through the same command and solvers: in hover the
// exponents are -gamma/16 +- i sqrt(p^2 - (gamma/16)^2) (gamma 5.5, p 1.125).
TEST(CliTest, AnalyzeRigidFlapGivesTheTextbookExponents) {
  CliRun r = Rotoraero("analyze " + Case("rigid-flap.toml") + " --mu 0 --format json");
  ASSERT_EQ(r.status, 0);
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["stability"]["exponents"].size(), 1u);
  const auto& e = j["stability"]["exponents"][0];
  EXPECT_EQ(e["mode"], "flap1");
  EXPECT_NEAR(e["real"].get<double>(), -5.5 / 16, 1e-7);
  EXPECT_NEAR(e["imag"].get<double>(), std::sqrt(1.125 * 1.125 - std::pow(5.5 / 16, 2)), 1e-7);
  EXPECT_TRUE(j["trim"]["converged"].get<bool>());
}

TEST(CliTest, AnalyzeJsonHasTheDocumentedFields) {
  std::string dir = ::testing::TempDir() + "/rotoraero-analyze";
  CliRun r = Rotoraero("analyze " + Case("soft-inplane.toml") +
                       " --mu 0.2 --set solution.modes=6 --format json --output " + dir);
  ASSERT_EQ(r.status, 0);
  auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"mu", "trim", "response", "stability", "history"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["response"]["converged"].get<bool>());
  EXPECT_EQ(j["response"]["psi_deg"].size(), j["response"]["tip"]["torsion_deg"].size());
  EXPECT_EQ(j["stability"]["exponents"].size(), 6u);
  EXPECT_EQ(j["history"].size(), j["response"]["iterations"].get<size_t>());
  std::ifstream tip(dir + "/tip_response.csv"), ex(dir + "/exponents.csv");
  std::string header;
  ASSERT_TRUE(std::getline(tip, header));
  EXPECT_EQ(header, "psi_deg,flap,lag,torsion_deg");
  ASSERT_TRUE(std::getline(ex, header));
  EXPECT_EQ(header, "mode,real,imag,participation,ambiguous");
}

TEST(CliTest, TrimJson) {
  CliRun r = Rotoraero("trim " + Case("stiff-inplane.toml") + " --mu 0.3 --format json");
  ASSERT_EQ(r.status, 0);
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_LT(j["residual"].get<double>(), 1e-10);
  EXPECT_LT(j["alpha_deg"].get<double>(), 0.0);  // propulsive: nose down
}

TEST(CliTest, HelpExplainsOptions) {
  CliRun r = Rotoraero("modes --help");
  EXPECT_EQ(r.status, 0);
  for (const char* opt : {"--count", "--uncoupled", "--collective", "--set", "--format"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

}  // namespace

namespace {

TEST(CliSweepTest, WritesResultsAndSummary) {
  const std::string dir = testing::TempDir() + "/cli_sweep";
  std::system(("rm -rf " + dir).c_str());
  CliRun r =
      Rotoraero("sweep " + Case("rigid-flap.toml") +
                " --mu 0:0.2:0.1 --vary model.lock_number=5,6 --jobs 2 --no-plots -o " + dir);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("6 points on 2 threads"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("flap1"), std::string::npos);
  for (const char* f : {"results.csv", "points.csv", "tip_response.csv", "results.json"})
    EXPECT_TRUE(std::ifstream(dir + "/" + f).good()) << f;
}

TEST(CliSweepTest, BadSpecificationExitsTwoAndWritesNothing) {
  const std::string dir = testing::TempDir() + "/cli_sweep_bad";
  std::system(("rm -rf " + dir).c_str());
  CliRun r = Rotoraero("sweep " + Case("rigid-flap.toml") + " --mu 0:0.5 -o " + dir, true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--mu '0:0.5': expected start:stop:step"), std::string::npos) << r.out;
  r = Rotoraero("sweep " + Case("rigid-flap.toml") + " --vary model.lock_number=5,-1 -o " + dir,
                true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("model.lock_number"), std::string::npos) << r.out;
  EXPECT_FALSE(std::ifstream(dir + "/results.csv").good());
}

TEST(CliSweepTest, FailingPointsGiveStatusOne) {
  const std::string dir = testing::TempDir() + "/cli_sweep_fail";
  CliRun r = Rotoraero("sweep " + Case("rigid-flap.toml") +
                           " --mu 0.3 --set trim.max_iterations=1 --no-plots -o " + dir,
                       true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("FAILED: trim"), std::string::npos) << r.out;
  EXPECT_TRUE(std::ifstream(dir + "/results.csv").good());
}

TEST(CliPaperTest, UnknownItemExitsTwo) {
  CliRun r = Rotoraero("paper --only fig13 -o " + testing::TempDir() + "/cli_paper", true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown item 'fig13'"), std::string::npos) << r.out;
}

}  // namespace

namespace {

TEST(CliSweepTest, WithoutGnuplotTheDataIsWrittenWithOneWarning) {
  const std::string dir = testing::TempDir() + "/cli_sweep_nognuplot";
  std::system(("rm -rf " + dir).c_str());
  // Run with an empty PATH: no gnuplot can be found.
  const std::string cmd = "env PATH=/nonexistent " + std::string(ROTORAERO_BINARY) + " sweep " +
                          Case("rigid-flap.toml") + " --mu 0,0.1 -o " + dir + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe.get())) > 0) out.append(buf.data(), n);
  const int status = WEXITSTATUS(pclose(pipe.release()));
  EXPECT_EQ(status, 0) << out;
  size_t count = 0;
  for (size_t p = out.find("gnuplot not found"); p != std::string::npos;
       p = out.find("gnuplot not found", p + 1))
    ++count;
  EXPECT_EQ(count, 1u) << out;
  EXPECT_TRUE(std::ifstream(dir + "/results.csv").good());
  EXPECT_TRUE(std::ifstream(dir + "/real_flap1.gp").good());
  EXPECT_FALSE(std::ifstream(dir + "/real_flap1.png").good());
}

}  // namespace
