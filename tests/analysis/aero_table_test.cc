// The airfoil-table model in the whole analysis (issue 14, section 1): the case keys
// aero.model = "table", aero.table, aero.prandtl_glauert and rotor.tip_mach; the shipped
// thin-airfoil table reproduces the exact-angle quasi-steady model's exponents; the NACA
// 0012 table runs; Prandtl-Glauert at tip Mach 0 changes nothing.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "analysis/analysis.h"
#include "core/error.h"
#include "io/case_reader.h"
#include "support/test_support.h"

namespace rotoraero {
namespace {

const std::string kCases = std::string(ROTORAERO_SOURCE_DIR) + "/cases/";

// Six coupled modes (the paper's): the comparison is between section models, not bases.
Case Baseline(const std::string& name, std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), "solution.modes=6");
  return LoadCase(kCases + name + ".toml", overrides);
}

AnalysisResult AnalyzeAt(const Case& c, double mu) {
  const Structure s = BuildStructure(c);
  AnalysisResult r = Analyze(c, s, mu);
  EXPECT_TRUE(r.ok()) << r.failure;
  return r;
}

// Largest difference of the labelled exponents (zeta and omega) of two analyses.
double MaxDifference(const AnalysisResult& a, const AnalysisResult& b) {
  EXPECT_EQ(a.modes.size(), b.modes.size());
  double d = 0.0;
  for (size_t i = 0; i < a.modes.size() && i < b.modes.size(); ++i) {
    EXPECT_EQ(a.modes[i].label, b.modes[i].label);
    d = std::max({d, std::abs(a.modes[i].zeta - b.modes[i].zeta),
                  std::abs(a.modes[i].omega - b.modes[i].omega)});
  }
  return d;
}

// The thin-airfoil table is the exact-angle quasi-steady model (docs/theory.md
// Eq. (T9)), so their exponents agree to the table's 5 digits; the default small-angle
// form differs by the second-order terms it drops (reported, not asserted). Both with the
// plain interpolant (solution.locate_jumps = false): at u_T = 0 the quasi-steady loads
// jump cleanly, while the table's angle of attack turns through +-90 deg within 1e-5 rad
// of the crossing, which the jump location leaves to the plain interpolant
// (docs/solvers.md Eq. P6), so with it on the two would differ by the tabulation, 1.4e-5.
TEST(AeroTableTest, ThinAirfoilTableReproducesTheExactAngleQuasiSteadyExponents) {
  Case exact = Baseline("stiff-inplane", {"solution.locate_jumps=false"});
  exact.aero.angles = AngleForm::kExact;
  const Case table =
      Baseline("stiff-inplane", {"solution.locate_jumps=false", "aero.model=table",
                                 "aero.table=" + kCases + "airfoils/thin-airfoil.c81"});
  const AnalysisResult re = AnalyzeAt(exact, 0.3), rt = AnalyzeAt(table, 0.3);
  const double d = MaxDifference(re, rt);
  EXPECT_LT(d, 1e-5);
  const AnalysisResult rs = AnalyzeAt(Baseline("stiff-inplane"), 0.3);
  const double d_small = MaxDifference(rs, rt);
  RecordProperty("table_vs_exact", std::to_string(d));
  RecordProperty("table_vs_small_angle", std::to_string(d_small));
  std::printf("thin-airfoil table vs quasi-steady at mu 0.3: exact-angle %.3g, small-angle %.3g\n",
              d, d_small);
  for (size_t i = 0; i < rt.modes.size(); ++i)
    std::printf("  %-8s table %+.7f %+.7f  exact %+.7f %+.7f  small %+.7f %+.7f\n",
                rt.modes[i].label.c_str(), rt.modes[i].zeta, rt.modes[i].omega, re.modes[i].zeta,
                re.modes[i].omega, rs.modes[i].zeta, rs.modes[i].omega);
}

TEST(AeroTableTest, Naca0012TableRunsAtMu03) {
  const Case c = Baseline(
      "stiff-inplane",
      {"aero.model=table", "aero.table=" + kCases + "airfoils/naca0012.c81", "rotor.tip_mach=0.6"});
  const AnalysisResult r = AnalyzeAt(c, 0.3);
  ASSERT_FALSE(r.modes.empty());
  for (const IdentifiedMode& m : r.modes) {
    EXPECT_TRUE(std::isfinite(m.zeta) && std::isfinite(m.omega)) << m.label;
    std::printf("  naca0012 M_tip 0.6 %-8s %+.6f %+.6f\n", m.label.c_str(), m.zeta, m.omega);
  }
}

TEST(AeroTableTest, PrandtlGlauertAtTipMachZeroChangesNothing) {
  const AnalysisResult a = AnalyzeAt(Baseline("stiff-inplane"), 0.3);
  const AnalysisResult b = AnalyzeAt(Baseline("stiff-inplane", {"aero.prandtl_glauert=true"}), 0.3);
  EXPECT_EQ(MaxDifference(a, b), 0.0);
}

TEST(AeroTableTest, TheCaseKeysReadTheTable) {
  // Relative to the case file's directory.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "aero_table_test";
  std::filesystem::create_directories(dir / "sub");
  std::filesystem::copy_file(kCases + "airfoils/thin-airfoil.c81", dir / "sub" / "t.c81",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string text = testing_support::ReadFile(kCases + "stiff-inplane.toml") +
                           "\n[aero]\nmodel = \"table\"\ntable = \"sub/t.c81\"\n";
  std::ofstream(dir / "case.toml") << text;
  const Case c = LoadCase((dir / "case.toml").string());
  ASSERT_NE(c.aero.table, nullptr);
  EXPECT_EQ(c.aero.table->name, "THIN AIRFOIL a=6.2832 Cd0=0.01");
  // Without a table: the key is named.
  ROTORAERO_EXPECT_THROW_WITH(LoadCase(kCases + "stiff-inplane.toml", {"aero.model=table"}),
                              InputError, "--set: 'aero.model': \"table\" needs aero.table");
  // A bad table: its file and line.
  std::ofstream(dir / "bad.c81")
      << "BAD                            2 5 1 2 1 2\n       0.000  x.500\n";
  ROTORAERO_EXPECT_THROW_WITH(
      LoadCase(kCases + "stiff-inplane.toml",
               {"aero.model=table", "aero.table=" + (dir / "bad.c81").string()}),
      InputError,
      (dir / "bad.c81").string() + ":2: 'aero.table': CL Mach number 2 is not a number");
  // Prandtl-Glauert is the quasi-steady model's.
  ROTORAERO_EXPECT_THROW_WITH(
      LoadCase((dir / "case.toml").string(), {"aero.prandtl_glauert=true"}), InputError,
      "'aero.prandtl_glauert': applies to aero.model = \"quasi-steady\" only");
  ROTORAERO_EXPECT_THROW_WITH(LoadCase(kCases + "stiff-inplane.toml", {"rotor.tip_mach=0.95"}),
                              InputError, "'rotor.tip_mach'");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rotoraero
