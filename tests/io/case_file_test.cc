#include "io/case_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/case_validation.h"

namespace rotoraero {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string CasePath(const std::string& file) {
  return std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + file;
}

// A blade whose stiffnesses are all targeted, so that only the keys under test matter.
constexpr const char* kTargets = R"(
[blade.targets]
flap1 = 1.125
lag1 = 1.42
torsion1 = 3.17
)";

// The InputError thrown by ParseCase(text, "cases/x.toml", overrides).
InputError ParseError(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    ParseCase(text, "cases/x.toml", overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("");
}

void ExpectDefaultsExceptBlade(const Case& c) {
  const Case d;
  EXPECT_EQ(c.description, "");
  EXPECT_EQ(c.model.type, ModelType::kElasticBlade);
  EXPECT_EQ(c.model.lock_number, d.model.lock_number);
  EXPECT_EQ(c.model.flap_frequency, d.model.flap_frequency);
  EXPECT_EQ(c.rotor.blades, 4);
  EXPECT_EQ(c.rotor.lock_number, 5.5);
  EXPECT_EQ(c.rotor.solidity, 0.07);
  EXPECT_EQ(c.rotor.thrust_coefficient, 0.005);
  EXPECT_EQ(c.rotor.lift_slope, 6.2832);
  EXPECT_EQ(c.rotor.drag_coefficient, 0.01);
  EXPECT_EQ(c.rotor.flat_plate_area, 0.01);
  EXPECT_EQ(c.rotor.moment_coefficient, 0.0);
  EXPECT_EQ(c.flight.mu, 0.0);
  EXPECT_EQ(c.solution.basis, Basis::kCoupled);
  EXPECT_EQ(c.solution.modes, 12);
  EXPECT_EQ(c.solution.modes_per_dof, 2);
  EXPECT_EQ(c.solution.coordinates, Coordinates::kModal);
  EXPECT_EQ(c.solution.jacobian, JacobianMethod::kAutomatic);
  EXPECT_EQ(c.solution.fd_step, 1e-6);
  EXPECT_EQ(c.solution.gauss_points, 5);
  EXPECT_EQ(c.solution.integrator, Integrator::kAdams);
  EXPECT_EQ(c.solution.tolerance, SolutionOptions{}.tolerance);
  EXPECT_EQ(c.solution.samples, SolutionOptions{}.samples);
  EXPECT_EQ(c.solution.rk4_steps, 720);
  EXPECT_EQ(c.solution.floquet, FloquetAlgorithm::kSinglePass);
  EXPECT_EQ(c.solution.ql_tolerance, SolutionOptions{}.ql_tolerance);
  EXPECT_EQ(c.solution.ql_max_iterations, 20);
  EXPECT_EQ(c.trim.tolerance, 1e-10);
  EXPECT_EQ(c.trim.max_iterations, 50);
}

TEST(CaseFileTest, EveryShippedCaseLoadsAndValidates) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CasePath(""))) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    Case c = LoadCase(entry.path().string());
    EXPECT_EQ(c.source, entry.path().string());
    EXPECT_EQ(c.name, entry.path().stem().string());
    EXPECT_NO_THROW(ValidateCase(c));
  }
  EXPECT_GE(count, 4);
}

TEST(CaseFileTest, StiffAndSoftInplaneAreThePaperBaselines) {
  const std::vector<std::pair<std::string, double>> baselines = {{"stiff-inplane.toml", 1.42},
                                                                 {"soft-inplane.toml", 0.732}};
  for (const auto& [file, lag1] : baselines) {
    SCOPED_TRACE(file);
    Case c = LoadCase(CasePath(file));
    EXPECT_EQ(c.model.type, ModelType::kElasticBlade);
    EXPECT_EQ(c.blade.targets.flap1, 1.125);
    EXPECT_EQ(c.blade.targets.lag1, lag1);
    EXPECT_EQ(c.blade.targets.torsion1, 3.17);
    // Targets only: uniform shapes whose level the solver sets.
    for (const Distribution* d : {&c.blade.EI_flap, &c.blade.EI_lag, &c.blade.GJ}) {
      EXPECT_TRUE(d->IsUniform());
      EXPECT_EQ((*d)(0.5), 1.0);
    }
    EXPECT_TRUE(c.blade.mass.IsUniform());
    EXPECT_EQ(c.blade.mass(0.3), 1.0);
    EXPECT_EQ(c.blade.km1(0.5), 0.0);
    EXPECT_EQ(c.blade.km2(0.5), 0.025);
    EXPECT_EQ(c.blade.x_I(0.5), 0.0);
    EXPECT_EQ(c.blade.x_A(0.5), 0.0);
    EXPECT_EQ(c.blade.precone_deg, 0.0);
    EXPECT_EQ(c.blade.root_offset, 0.0);
    EXPECT_DOUBLE_EQ(c.blade.chord, 0.05498);
    EXPECT_THAT(c.blade.nodes, ElementsAre(0.0, 0.225, 0.45, 0.675, 0.9, 1.0));
    EXPECT_EQ(c.rotor.blades, 4);
    EXPECT_EQ(c.rotor.lock_number, 5.5);
    EXPECT_EQ(c.rotor.solidity, 0.07);
    EXPECT_EQ(c.rotor.thrust_coefficient, 0.005);
    EXPECT_EQ(c.rotor.lift_slope, 6.2832);
    EXPECT_EQ(c.rotor.drag_coefficient, 0.01);
    EXPECT_EQ(c.rotor.flat_plate_area, 0.01);
    EXPECT_EQ(c.solution.basis, Basis::kCoupled);
    EXPECT_EQ(c.solution.modes, 12);  // the converged default (the paper used 6)
    // c/R = pi sigma / b.
    EXPECT_NEAR(c.blade.chord, 3.14159265358979 * c.rotor.solidity / c.rotor.blades, 1e-5);
  }
}

TEST(CaseFileTest, UniformBeamGivesStiffnessesDirectlyAndNoAir) {
  Case c = LoadCase(CasePath("uniform-beam.toml"));
  EXPECT_EQ(c.blade.EI_flap(0.7), 0.01);
  EXPECT_EQ(c.blade.EI_lag(0.7), 0.02);
  EXPECT_EQ(c.blade.GJ(0.7), 0.005);
  EXPECT_EQ(c.blade.km1(0.7), 0.0);
  EXPECT_EQ(c.blade.km2(0.7), 0.025);
  EXPECT_FALSE(c.blade.targets.flap1.has_value());
  EXPECT_FALSE(c.blade.targets.lag1.has_value());
  EXPECT_FALSE(c.blade.targets.torsion1.has_value());
  EXPECT_EQ(c.rotor.lock_number, 0.0);
  EXPECT_EQ(c.blade.twist_deg(1.0), 0.0);
  ASSERT_EQ(c.blade.nodes.size(), 11u);
  for (size_t i = 0; i < c.blade.nodes.size(); ++i) {
    EXPECT_NEAR(c.blade.nodes[i], 0.1 * static_cast<double>(i), 1e-15);
  }
}

TEST(CaseFileTest, RigidFlapNeedsNoBladeStiffness) {
  Case c = LoadCase(CasePath("rigid-flap.toml"));
  EXPECT_EQ(c.model.type, ModelType::kRigidFlap);
  EXPECT_EQ(c.model.lock_number, 5.5);
  EXPECT_EQ(c.model.flap_frequency, 1.125);
  EXPECT_FALSE(c.blade.targets.flap1.has_value());
  EXPECT_EQ(c.blade.EI_flap(0.5), 0.0);
}

TEST(CaseFileTest, OmittedKeysTakeTheStructDefaultsAndTheNameIsTheStem) {
  Case c = ParseCase(kTargets, "some/dir/my-case.toml");
  EXPECT_EQ(c.name, "my-case");
  EXPECT_EQ(c.source, "some/dir/my-case.toml");
  ExpectDefaultsExceptBlade(c);
  const BladeProperties d;
  EXPECT_EQ(c.blade.mass(0.5), 1.0);
  EXPECT_EQ(c.blade.km2(0.5), 0.025);
  EXPECT_EQ(c.blade.chord, d.chord);
  EXPECT_EQ(c.blade.nodes, d.nodes);
}

TEST(CaseFileTest, EveryKeyIsReadIntoItsField) {
  Case c = ParseCase(R"(
[case]
name = "all"
description = "every key"
[model]
type = "rigid-flap"
lock_number = 8
flap_frequency = 1.15
[blade]
mass = 1.1
EI_flap = 0.011
EI_lag = 0.021
GJ = 0.0051
km1 = 0.01
km2 = 0.03
x_I = 0.05
x_A = -0.05
twist_deg = -8
chord = 0.06
root_offset = 0.05
precone_deg = 2.5
nodes = [0, 0.5, 1]
[blade.targets]
flap1 = 1.1
lag1 = 0.7
torsion1 = 3.5
[rotor]
blades = 3
lock_number = 6
solidity = 0.08
thrust_coefficient = 0.006
lift_slope = 5.7
drag_coefficient = 0.012
flat_plate_area = 0.02
moment_coefficient = -0.01
[flight]
mu = 0.35
[solution]
basis = "uncoupled"
modes = 5
modes_per_dof = 1
coordinates = "nodal"
jacobian = "fd"
fd_step = 1e-5
gauss_points = 7
integrator = "rk4"
tolerance = 1e-7
rk4_steps = 360
floquet = "n-pass"
ql_tolerance = 2e-5
ql_max_iterations = 10
samples = 0
[trim]
tolerance = 1e-9
max_iterations = 30
)",
                     "all.toml");
  EXPECT_EQ(c.name, "all");
  EXPECT_EQ(c.description, "every key");
  EXPECT_EQ(c.model.type, ModelType::kRigidFlap);
  EXPECT_EQ(c.model.lock_number, 8.0);
  EXPECT_EQ(c.model.flap_frequency, 1.15);
  EXPECT_EQ(c.blade.mass(0.5), 1.1);
  EXPECT_EQ(c.blade.EI_flap(0.5), 0.011);
  EXPECT_EQ(c.blade.EI_lag(0.5), 0.021);
  EXPECT_EQ(c.blade.GJ(0.5), 0.0051);
  EXPECT_EQ(c.blade.km1(0.5), 0.01);
  EXPECT_EQ(c.blade.km2(0.5), 0.03);
  EXPECT_EQ(c.blade.x_I(0.5), 0.05);
  EXPECT_EQ(c.blade.x_A(0.5), -0.05);
  EXPECT_EQ(c.blade.twist_deg(0.5), -8.0);
  EXPECT_EQ(c.blade.chord, 0.06);
  EXPECT_EQ(c.blade.root_offset, 0.05);
  EXPECT_EQ(c.blade.precone_deg, 2.5);
  EXPECT_THAT(c.blade.nodes, ElementsAre(0.0, 0.5, 1.0));
  EXPECT_EQ(c.blade.targets.flap1, 1.1);
  EXPECT_EQ(c.blade.targets.lag1, 0.7);
  EXPECT_EQ(c.blade.targets.torsion1, 3.5);
  EXPECT_EQ(c.rotor.blades, 3);
  EXPECT_EQ(c.rotor.lock_number, 6.0);
  EXPECT_EQ(c.rotor.solidity, 0.08);
  EXPECT_EQ(c.rotor.thrust_coefficient, 0.006);
  EXPECT_EQ(c.rotor.lift_slope, 5.7);
  EXPECT_EQ(c.rotor.drag_coefficient, 0.012);
  EXPECT_EQ(c.rotor.flat_plate_area, 0.02);
  EXPECT_EQ(c.rotor.moment_coefficient, -0.01);
  EXPECT_EQ(c.flight.mu, 0.35);
  EXPECT_EQ(c.solution.basis, Basis::kUncoupled);
  EXPECT_EQ(c.solution.modes, 5);
  EXPECT_EQ(c.solution.modes_per_dof, 1);
  EXPECT_EQ(c.solution.coordinates, Coordinates::kNodal);
  EXPECT_EQ(c.solution.jacobian, JacobianMethod::kFiniteDifference);
  EXPECT_EQ(c.solution.fd_step, 1e-5);
  EXPECT_EQ(c.solution.gauss_points, 7);
  EXPECT_EQ(c.solution.integrator, Integrator::kRk4);
  EXPECT_EQ(c.solution.tolerance, 1e-7);
  EXPECT_EQ(c.solution.samples, 0);
  EXPECT_EQ(c.solution.rk4_steps, 360);
  EXPECT_EQ(c.solution.floquet, FloquetAlgorithm::kNPass);
  EXPECT_EQ(c.solution.ql_tolerance, 2e-5);
  EXPECT_EQ(c.solution.ql_max_iterations, 10);
  EXPECT_EQ(c.trim.tolerance, 1e-9);
  EXPECT_EQ(c.trim.max_iterations, 30);
}

TEST(CaseFileTest, DistributionTableIsPiecewiseLinear) {
  Case c = ParseCase(std::string(kTargets) + R"(
[blade]
mass = {x = [0, 0.5, 1], value = [2, 1, 0.5]}
x_I = {x = [0.0, 0.9, 1.0], value = [0.0, 0.0, -0.05]}
)",
                     "x.toml");
  EXPECT_THAT(c.blade.mass.x(), ElementsAre(0.0, 0.5, 1.0));
  EXPECT_THAT(c.blade.mass.f(), ElementsAre(2.0, 1.0, 0.5));
  EXPECT_FALSE(c.blade.mass.IsUniform());
  EXPECT_DOUBLE_EQ(c.blade.mass(0.25), 1.5);
  EXPECT_DOUBLE_EQ(c.blade.mass(0.75), 0.75);
  EXPECT_DOUBLE_EQ(c.blade.x_I(0.5), 0.0);
  EXPECT_NEAR(c.blade.x_I(0.95), -0.025, 1e-15);
}

TEST(CaseFileTest, DistributionMayBeAStandardTable) {
  Case c = ParseCase(std::string(kTargets) + R"(
[blade.twist_deg]
x = [0, 1]
value = [0, -10]
)",
                     "x.toml");
  EXPECT_DOUBLE_EQ(c.blade.twist_deg(0.5), -5.0);
}

TEST(CaseFileTest, IntegersAreAcceptedForFloats) {
  Case c = ParseCase(std::string(kTargets) + R"(
[blade]
precone_deg = 2
nodes = [0, 1]
[rotor]
lock_number = 6
)",
                     "x.toml");
  EXPECT_EQ(c.blade.precone_deg, 2.0);
  EXPECT_THAT(c.blade.nodes, ElementsAre(0.0, 1.0));
  EXPECT_EQ(c.rotor.lock_number, 6.0);
}

TEST(CaseFileTest, DocumentedExampleParses) {
  std::ifstream in(std::string(ROTORAERO_SOURCE_DIR) + "/docs/case-file.md");
  ASSERT_TRUE(in) << "docs/case-file.md";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  size_t begin = doc.find("```toml\n");
  ASSERT_NE(begin, std::string::npos);
  begin += 8;
  size_t end = doc.find("```", begin);
  ASSERT_NE(end, std::string::npos);
  Case c = ParseCase(doc.substr(begin, end - begin), "example.toml");
  EXPECT_EQ(c.name, "example");
  EXPECT_EQ(c.flight.mu, 0.3);
  EXPECT_EQ(c.blade.targets.lag1, 1.42);
  EXPECT_THAT(c.blade.EI_lag.f(), ElementsAre(0.03, 0.02));
  EXPECT_DOUBLE_EQ(c.blade.x_I(1.0), -0.05);
}

// Overrides.

TEST(CaseFileTest, OverrideSetsANumber) {
  Case c = LoadCase(CasePath("stiff-inplane.toml"), {"blade.x_I=-0.05"});
  EXPECT_TRUE(c.blade.x_I.IsUniform());
  EXPECT_EQ(c.blade.x_I(0.5), -0.05);
}

TEST(CaseFileTest, OverrideSetsAnEnumWithOrWithoutQuotes) {
  Case c = LoadCase(
      CasePath("stiff-inplane.toml"),
      {"solution.basis=uncoupled", "solution.integrator=\"rk4\"", " solution.floquet = 'n-pass' "});
  EXPECT_EQ(c.solution.basis, Basis::kUncoupled);
  EXPECT_EQ(c.solution.integrator, Integrator::kRk4);
  EXPECT_EQ(c.solution.floquet, FloquetAlgorithm::kNPass);
}

TEST(CaseFileTest, OverrideSetsAStringUnquoted) {
  Case c = LoadCase(CasePath("stiff-inplane.toml"), {"case.name=my run", "case.description=2024"});
  EXPECT_EQ(c.name, "my run");
  EXPECT_EQ(c.description, "2024");
}

TEST(CaseFileTest, OverrideSetsATarget) {
  Case c = LoadCase(CasePath("stiff-inplane.toml"), {"blade.targets.lag1=0.732"});
  EXPECT_EQ(c.blade.targets.lag1, 0.732);
  EXPECT_EQ(c.blade.targets.flap1, 1.125);
}

TEST(CaseFileTest, OverrideSetsAStiffnessDirectly) {
  Case c = LoadCase(CasePath("uniform-beam.toml"), {"blade.EI_flap=0.02"});
  EXPECT_EQ(c.blade.EI_flap(0.5), 0.02);
  EXPECT_EQ(c.blade.EI_lag(0.5), 0.02);
}

TEST(CaseFileTest, OverrideSetsADistributionTableAndAnArray) {
  Case c = LoadCase(CasePath("stiff-inplane.toml"),
                    {"blade.x_A={x=[0,1], value=[0,0.05]}", "blade.nodes=[0,0.25,0.5,0.75,1]",
                     "solution.modes=8"});
  EXPECT_DOUBLE_EQ(c.blade.x_A(0.5), 0.025);
  EXPECT_THAT(c.blade.nodes, ElementsAre(0.0, 0.25, 0.5, 0.75, 1.0));
  EXPECT_EQ(c.solution.modes, 8);
}

TEST(CaseFileTest, OverrideCreatesAMissingSectionAndTheLastOneWins) {
  Case c = LoadCase(CasePath("rigid-flap.toml"),
                    {"trim.max_iterations=10", "flight.mu=0.2", "flight.mu=0.4"});
  EXPECT_EQ(c.trim.max_iterations, 10);
  EXPECT_EQ(c.flight.mu, 0.4);
}

TEST(CaseFileTest, OverrideCanRemoveTheNeedForAStiffness) {
  // uniform-beam without EI_lag would be an error; the override supplies a target.
  EXPECT_NO_THROW(
      ParseCase("[blade]\nEI_flap = 0.01\nGJ = 0.005\n", "x.toml", {"blade.targets.lag1=0.732"}));
}

// Stiffnesses and targets.

TEST(CaseFileTest, TargetWinsButKeepsTheDistributionShape) {
  Case c = ParseCase(std::string(kTargets) + R"(
[blade]
EI_flap = {x = [0, 1], value = [0.02, 0.01]}
)",
                     "x.toml");
  EXPECT_EQ(c.blade.targets.flap1, 1.125);
  EXPECT_THAT(c.blade.EI_flap.f(), ElementsAre(0.02, 0.01));
}

TEST(CaseFileTest, TargetAloneGivesAUniformShape) {
  Case c = ParseCase(kTargets, "x.toml");
  EXPECT_TRUE(c.blade.EI_lag.IsUniform());
  EXPECT_GT(c.blade.EI_lag(0.5), 0.0);
}

TEST(CaseFileTest, ExplicitZeroStiffnessIsAllowed) {
  Case c = ParseCase("[blade]\nEI_flap = 0.01\nEI_lag = 0\nGJ = 0.0\n", "x.toml");
  EXPECT_EQ(c.blade.EI_lag(0.5), 0.0);
  EXPECT_EQ(c.blade.GJ(0.5), 0.0);
}

TEST(CaseFileTest, StiffnessNeitherGivenNorTargetedIsAnError) {
  InputError e = ParseError("[case]\nname = \"n\"\n[blade]\nEI_flap = 0.01\nGJ = 0.005\n");
  EXPECT_EQ(e.key(), "blade.EI_lag");
  EXPECT_EQ(e.where(), "cases/x.toml:3");  // the [blade] header
  EXPECT_THAT(e.what(), AllOf(HasSubstr("not given"), HasSubstr("blade.targets.lag1")));

  InputError no_blade = ParseError("[flight]\nmu = 0.1\n");
  EXPECT_EQ(no_blade.key(), "blade.EI_flap");
  EXPECT_EQ(no_blade.where(), "cases/x.toml");
}

TEST(CaseFileTest, TargetOnAZeroShapeScalesAUniformOne) {
  Case c = ParseCase(std::string(kTargets) + "[blade]\nGJ = 0\n", "x.toml");
  EXPECT_EQ(c.blade.targets.torsion1, 3.17);
  EXPECT_TRUE(c.blade.GJ.IsUniform());
  EXPECT_EQ(c.blade.GJ(0.5), 1.0);
}

TEST(CaseFileTest, TargetMustBePositive) {
  InputError e = ParseError("[blade.targets]\nflap1 = 1.1\nlag1 = -0.7\ntorsion1 = 3\n");
  EXPECT_STREQ(e.what(),
               "cases/x.toml:3: 'blade.targets.lag1': must be in (0, 100] per rev, got -0.7");
}

// Errors in the file.

TEST(CaseFileTest, OutOfRangeNamesFileLineKeyRangeAndValue) {
  InputError e = ParseError(std::string(kTargets) + "[blade]\nchord = 0.06\nx_I = 0.9\n");
  EXPECT_STREQ(e.what(), "cases/x.toml:8: 'blade.x_I': must be in [-0.5, 0.5] chords, got 0.9");
  EXPECT_EQ(e.where(), "cases/x.toml:8");
  EXPECT_EQ(e.key(), "blade.x_I");
}

TEST(CaseFileTest, OutOfRangeForEachKindOfRange) {
  struct Bad {
    std::string text;
    std::string key;
    std::string range;
    std::string got;
  };
  const std::vector<Bad> bad = {
      {"[blade]\nmass = 0", "blade.mass", "in [0.001, 1000]", "got 0"},
      {"[blade]\nmass = {x=[0,0.5,1], value=[1,-1,1]}", "blade.mass", "in [0.001, 1000]",
       "got -1 at x = 0.5"},
      {"[blade]\nEI_lag = -0.01", "blade.EI_lag", "in [0, 1000000]", "got -0.01"},
      {"[blade]\nkm2 = -0.01", "blade.km2", "[0, 0.5]", "got -0.01"},
      {"[blade]\nchord = 0", "blade.chord", "in (0, 0.5]", "got 0"},
      {"[blade]\nroot_offset = 0.5", "blade.root_offset", "in [0, 0.5)", "got 0.5"},
      {"[blade]\nprecone_deg = 20", "blade.precone_deg", "[-15, 15] deg", "got 20"},
      {"[blade]\ntwist_deg = nan", "blade.twist_deg", "[-45, 45] deg", "got nan"},
      {"[rotor]\nblades = 0", "rotor.blades", ">= 1", "got 0"},
      {"[rotor]\nlock_number = -1", "rotor.lock_number", ">= 0", "got -1"},
      {"[rotor]\nsolidity = 1.5", "rotor.solidity", "(0, 1]", "got 1.5"},
      {"[rotor]\nthrust_coefficient = 0", "rotor.thrust_coefficient", "> 0", "got 0"},
      {"[rotor]\nlift_slope = -6", "rotor.lift_slope", "> 0 per rad", "got -6"},
      {"[flight]\nmu = 1.2", "flight.mu", "[0, 1]", "got 1.2"},
      {"[flight]\nmu = inf", "flight.mu", "[0, 1]", "got inf"},
      {"[solution]\ngauss_points = 2", "solution.gauss_points", "[3, 10]", "got 2"},
      {"[solution]\nmodes = 0", "solution.modes", ">= 1", "got 0"},
      {"[solution]\ntolerance = 0.5", "solution.tolerance", "(0, 0.1]", "got 0.5"},
      {"[solution]\nql_max_iterations = 0", "solution.ql_max_iterations", "in [1, 1000]", "got 0"},
      {"[trim]\nmax_iterations = 2147483647", "trim.max_iterations", "in [1, 1000]",
       "got 2147483647"},
      {"[solution]\nrk4_steps = 2000000", "solution.rk4_steps", "in [1, 1000000]", "got 2000000"},
      {"[trim]\ntolerance = 0", "trim.tolerance", "(0, 0.1]", "got 0"},
      {"[model]\nflap_frequency = 0", "model.flap_frequency", "> 0 per rev", "got 0"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.text);
    InputError e = ParseError(std::string(kTargets) + b.text + "\n");
    EXPECT_EQ(e.key(), b.key);
    EXPECT_EQ(e.where(), "cases/x.toml:7");
    EXPECT_THAT(e.what(), AllOf(HasSubstr("cases/x.toml:7: '" + b.key + "': must be"),
                                HasSubstr(b.range), HasSubstr(b.got)));
  }
}

TEST(CaseFileTest, BadDistributionTables) {
  struct Bad {
    std::string text;
    std::string key;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {"x_I = {x=[0,0.7,0.5,1], value=[0,0,0,0]}", "blade.x_I.x",
       "strictly increasing from 0 to 1 with at least 2 entries, got [0, 0.7, 0.5, 1]"},
      {"x_I = {x=[0.1,1], value=[0,0]}", "blade.x_I.x", "got [0.1, 1]"},
      {"x_I = {x=[0,0.9], value=[0,0]}", "blade.x_I.x", "got [0, 0.9]"},
      {"x_I = {x=[0,1], value=[0,0,0]}", "blade.x_I.value",
       "must have as many entries as x (2), got 3"},
      {"x_I = {x=[0,1]}", "blade.x_I", "needs both 'x' and 'value'"},
      {"x_I = {x=[0,1], value=[0,0], y=[1,1]}", "blade.x_I.y", "unknown key"},
      {"x_I = {x=[0,1], value=[0,\"a\"]}", "blade.x_I.value", "expected a number"},
      {"x_I = [0, 0.1]", "blade.x_I", "expected a number or a table"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.text);
    InputError e = ParseError(std::string(kTargets) + "[blade]\n" + b.text + "\n");
    EXPECT_EQ(e.key(), b.key);
    EXPECT_EQ(e.where(), "cases/x.toml:7");
    EXPECT_THAT(e.what(), HasSubstr(b.message));
  }
}

TEST(CaseFileTest, BadNodes) {
  for (std::string nodes : {"[0, 0.5, 0.5, 1]", "[0, 0.9]", "[1]", "[]"}) {
    SCOPED_TRACE(nodes);
    InputError e = ParseError(std::string(kTargets) + "[blade]\nnodes = " + nodes + "\n");
    EXPECT_EQ(e.key(), "blade.nodes");
    EXPECT_EQ(e.where(), "cases/x.toml:7");
    EXPECT_THAT(e.what(), HasSubstr("strictly increasing from 0 to 1"));
  }
}

TEST(CaseFileTest, TooManyModesForTheElements) {
  InputError e = ParseError(std::string(kTargets) + "[blade]\nnodes = [0, 0.5, 1]\n" +
                            "[solution]\nmodes = 13\n");
  EXPECT_EQ(e.key(), "solution.modes");
  EXPECT_EQ(e.where(), "cases/x.toml:9");
  EXPECT_THAT(e.what(), HasSubstr("must be <= 12"));
  // Not checked when the coupled modes are not used.
  EXPECT_NO_THROW(ParseCase(std::string(kTargets) + "[blade]\nnodes = [0, 0.5, 1]\n" +
                                "[solution]\nmodes = 13\nbasis = \"uncoupled\"\n",
                            "x.toml"));
  InputError per_dof = ParseError(std::string(kTargets) + "[blade]\nnodes = [0, 1]\n" +
                                  "[solution]\nbasis = \"uncoupled\"\nmodes_per_dof = 3\n");
  EXPECT_EQ(per_dof.key(), "solution.modes_per_dof");
  EXPECT_THAT(per_dof.what(), HasSubstr("must be <= 2"));
}

TEST(CaseFileTest, TorsionNeedsInertia) {
  InputError e = ParseError(std::string(kTargets) + "[blade]\nkm1 = 0\nkm2 = 0\n");
  EXPECT_EQ(e.key(), "blade.km2");
  EXPECT_THAT(e.what(), HasSubstr("no inertia"));
}

TEST(CaseFileTest, UnknownKeyNamesItsSectionAndSuggests) {
  InputError e = ParseError(std::string(kTargets) + "[blade]\nchord = 0.05\nx_i = 0.1\n");
  EXPECT_EQ(e.key(), "blade.x_i");
  EXPECT_EQ(e.where(), "cases/x.toml:8");
  EXPECT_THAT(e.what(), AllOf(HasSubstr("unknown key in [blade]"), HasSubstr("x_I"),
                              HasSubstr("did you mean 'blade.x_I'?")));

  InputError target = ParseError("[blade.targets]\nflap = 1.1\n");
  EXPECT_EQ(target.key(), "blade.targets.flap");
  EXPECT_EQ(target.where(), "cases/x.toml:2");
}

TEST(CaseFileTest, UnknownSectionAndTopLevelKey) {
  InputError e = ParseError(std::string(kTargets) + "[rotors]\nblades = 4\n");
  EXPECT_EQ(e.key(), "rotors");
  EXPECT_EQ(e.where(), "cases/x.toml:6");
  EXPECT_THAT(e.what(), AllOf(HasSubstr("unknown section"), HasSubstr("did you mean 'rotor'?")));

  InputError top = ParseError("mu = 0.3\n" + std::string(kTargets));
  EXPECT_EQ(top.key(), "mu");
  EXPECT_EQ(top.where(), "cases/x.toml:1");
}

TEST(CaseFileTest, WrongTypes) {
  struct Bad {
    std::string text;
    std::string key;
    std::string message;
    int line = 2;
  };
  const std::vector<Bad> bad = {
      {"[rotor]\nblades = 4.5", "rotor.blades", "expected an integer, got float 4.5"},
      {"[flight]\nmu = \"fast\"", "flight.mu", "expected a number, got string \"fast\""},
      {"[flight]\nmu = true", "flight.mu", "expected a number, got boolean true"},
      {"[solution]\nbasis = 3", "solution.basis", "expected a string, got integer 3"},
      {"[solution]\nbasis = \"mixed\"", "solution.basis",
       "must be one of \"coupled\", \"uncoupled\", got \"mixed\""},
      {"[model]\ntype = \"rigid\"", "model.type", "must be one of \"elastic-blade\""},
      {"[case]\nname = 1", "case.name", "expected a string"},
      {"[blade]\nnodes = 0.5", "blade.nodes", "expected an array of numbers"},
      {"[blade]\nchord = [0.05]", "blade.chord", "expected a number, got an array"},
      {"flight = 0.3", "flight", "expected a table [flight], got float 0.3", 1},
      {"[solution]\nrk4_steps = 9999999999", "solution.rk4_steps", "out of range"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.text);
    InputError e = ParseError(b.text + "\n" + kTargets);
    EXPECT_EQ(e.key(), b.key);
    EXPECT_EQ(e.where(), "cases/x.toml:" + std::to_string(b.line));
    EXPECT_THAT(e.what(), AllOf(HasSubstr("'" + b.key + "'"), HasSubstr(b.message)));
  }
}

TEST(CaseFileTest, SyntaxErrorHasTheLine) {
  InputError e = ParseError("[case]\nname = \"x\"\n[blade\nmass = 1\n");
  EXPECT_EQ(e.where(), "cases/x.toml:3");
  EXPECT_THAT(e.what(), HasSubstr("cases/x.toml:3: TOML syntax error"));

  InputError value = ParseError("[flight]\nmu = 0.3.1\n");
  EXPECT_EQ(value.where(), "cases/x.toml:2");
}

TEST(CaseFileTest, EmptyNameIsAnError) {
  InputError e = ParseError(std::string(kTargets) + "[case]\nname = \"\"\n");
  EXPECT_EQ(e.key(), "case.name");
  EXPECT_EQ(e.where(), "cases/x.toml:7");
}

TEST(CaseFileTest, MissingFile) {
  try {
    LoadCase("/nonexistent/nope.toml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/nonexistent/nope.toml");
    EXPECT_THAT(e.what(), HasSubstr("no such file"));
  }
}

// Errors in overrides.

TEST(CaseFileTest, OverrideOutOfRangeIsReportedAtSet) {
  InputError e = ParseError(kTargets, {"blade.x_I=0.9"});
  EXPECT_STREQ(e.what(), "--set: 'blade.x_I': must be in [-0.5, 0.5] chords, got 0.9");
  InputError type = ParseError(kTargets, {"rotor.blades=4.5"});
  EXPECT_EQ(type.where(), "--set");
  EXPECT_EQ(type.key(), "rotor.blades");
  EXPECT_THAT(type.what(), HasSubstr("expected an integer"));
  InputError target = ParseError(kTargets, {"blade.targets.lag1=0"});
  EXPECT_EQ(target.where(), "--set");
  EXPECT_EQ(target.key(), "blade.targets.lag1");
}

TEST(CaseFileTest, MalformedOverrides) {
  struct Bad {
    std::string set;
    std::string key;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {"blade.x_I", "", "malformed override 'blade.x_I': expected section.key=value"},
      {"=0.1", "", "malformed override '=0.1'"},
      {"blade.x_I=", "blade.x_I", "malformed override 'blade.x_I='"},
      {"blade.xI=0.1", "blade.xI", "override 'blade.xI=0.1': unknown key in [blade]"},
      {"rotors.blades=3", "rotors.blades", "override 'rotors.blades=3': unknown key"},
      {"blade.targets={lag1=0.7}", "blade.targets", "is a section"},
      {"blade.x_I=abc", "blade.x_I", "override 'blade.x_I=abc': cannot parse the value"},
      {"blade.nodes=[0, 1", "blade.nodes", "cannot parse the value"},
      {"flight.mu=0.1\nflight = 3", "flight.mu", "must be a single TOML value"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.set);
    InputError e = ParseError(kTargets, {b.set});
    EXPECT_EQ(e.where(), "--set");
    EXPECT_EQ(e.key(), b.key);
    EXPECT_THAT(e.what(), HasSubstr(b.message));
  }
}

TEST(CaseFileTest, OverrideEnumMustStillBeValid) {
  InputError e = ParseError(kTargets, {"solution.basis=mixed"});
  EXPECT_STREQ(e.what(),
               "--set: 'solution.basis': must be one of \"coupled\", \"uncoupled\", got \"mixed\"");
}

// ValidateCase on cases built in code.

TEST(CaseFileTest, ValidateCaseAcceptsDefaultsAndRejectsOutOfRange) {
  Case c;
  EXPECT_NO_THROW(ValidateCase(c));
  c.source = "built.toml";
  c.blade.x_A = Distribution({0.0, 1.0}, {0.0, -0.6});
  try {
    ValidateCase(c);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "built.toml");
    EXPECT_EQ(e.key(), "blade.x_A");
    EXPECT_THAT(e.what(), HasSubstr("must be in [-0.5, 0.5] chords, got -0.6 at x = 1"));
  }
}

TEST(CaseFileTest, ValidateCaseChecksDistributionGridAndTargets) {
  Case grid;
  grid.blade.mass = Distribution({0.0, 0.5}, {1.0, 1.0});
  EXPECT_THROW(ValidateCase(grid), InputError);

  Case target;
  target.blade.targets.flap1 = 1.1;  // on the default zero EI_flap: uniform (fem/targets.h)
  EXPECT_NO_THROW(ValidateCase(target));
  target.blade.targets.flap1 = 0.0;
  try {
    ValidateCase(target);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "blade.targets.flap1");
    EXPECT_THAT(e.what(), HasSubstr("must be in (0, 100] per rev, got 0"));
  }

  Case rigid;
  rigid.model.type = ModelType::kRigidFlap;
  rigid.blade.targets.flap1 = 1.1;
  EXPECT_NO_THROW(ValidateCase(rigid));
}

}  // namespace
}  // namespace rotoraero
