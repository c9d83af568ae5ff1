// Hostile input of issue 12 that used to pass validation and crash or mislead later:
// each is refused by ParseCase with the key named (docs/case-file.md, bounds).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

using ::testing::HasSubstr;

std::string BeamText() {
  std::ifstream in(std::string(ROTORAERO_SOURCE_DIR) + "/cases/uniform-beam.toml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string StiffText() {
  std::ifstream in(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

InputError Refused(const std::string& text, const std::vector<std::string>& sets,
                   const CaseCheck& check = nullptr) {
  try {
    ParseCase(text, "cases/x.toml", sets, check);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << (sets.empty() ? text : sets.back());
  return InputError("");
}

struct Hostile {
  const char* set;
  const char* key;
  const char* says;
};

class BoundsTest : public ::testing::TestWithParam<Hostile> {};

TEST_P(BoundsTest, RefusedWithTheKey) {
  const Hostile& h = GetParam();
  InputError e = Refused(BeamText(), {h.set});
  EXPECT_EQ(e.key(), h.key) << e.what();
  EXPECT_THAT(e.what(), HasSubstr(h.says));
}

INSTANTIATE_TEST_SUITE_P(
    Issue12, BoundsTest,
    ::testing::Values(
        Hostile{"blade.mass=1e-300", "blade.mass", "[0.001, 1000]"},
        Hostile{"blade.mass=1e308", "blade.mass", "[0.001, 1000]"},
        Hostile{"blade.mass={x=[0,1],value=[1e308,1e-308]}", "blade.mass", "at x = 0"},
        Hostile{"blade.GJ=1e308", "blade.GJ", "[0, 1000000]"},
        Hostile{"blade.EI_flap=1e12", "blade.EI_flap", "[0, 1000000]"},
        Hostile{"blade.km2=1e-160", "blade.GJ", "stiffness / inertia ratio"},
        Hostile{"blade.km2=1e-10", "blade.GJ", "stiffness / inertia ratio"},
        Hostile{"blade.nodes=[0,1e-300,1]", "blade.nodes", "at least 0.0001"},
        Hostile{"blade.nodes=[0,0.0002,1]", "blade.EI_flap", "shortest element (0.0002"},
        Hostile{"blade.targets.flap1=1e6", "blade.targets.flap1", "(0, 100]"}));

TEST(BoundsTest, StiffnessOnATargetedCaseIsBoundedAsAShape) {
  InputError e = Refused(StiffText(), {"blade.EI_flap=1e300"});
  EXPECT_EQ(e.key(), "blade.EI_flap");
}

TEST(BoundsTest, AtMostAThousandElements) {
  std::string nodes = "blade.nodes=[0";
  // append, not "," + std::string: GCC 12 at -O3 reports a false -Wrestrict on that.
  for (int i = 1; i <= 1001; ++i) nodes.append(",").append(std::to_string(i / 1001.0));
  nodes += "]";
  InputError e = Refused(BeamText(), {"blade.GJ=0.001", nodes});
  EXPECT_EQ(e.key(), "blade.nodes");
  EXPECT_THAT(e.what(), HasSubstr("at most 1000 elements"));
}

TEST(BoundsTest, ShippedCasesAndModerateValuesPass) {
  for (const char* set :
       {"blade.mass=0.001", "blade.km2=1e-4", "blade.EI_flap=1e4", "blade.nodes=[0,0.01,0.5,1]"})
    EXPECT_NO_THROW(ParseCase(BeamText(), "cases/x.toml", {set})) << set;
  EXPECT_NO_THROW(ParseCase(StiffText(), "cases/x.toml"));
}

TEST(TextTest, InvalidUtf8InAnOverrideIsAnInputError) {
  InputError e = Refused(BeamText(), {"case.name=\"a\xff\""});
  EXPECT_EQ(e.where(), "--set");
  EXPECT_EQ(e.key(), "case.name");
  EXPECT_THAT(e.what(), HasSubstr("UTF-8"));
  EXPECT_EQ(Refused(BeamText(), {"case.description=\xc3"}).key(), "case.description");
}

TEST(TextTest, ControlCharactersOfTheNameAreRefused) {
  InputError e = Refused(BeamText(), {"case.name=\"red\\u001b[31m\""});
  EXPECT_EQ(e.key(), "case.name");
  EXPECT_THAT(e.what(), HasSubstr("control characters"));
}

TEST(TextTest, ANameFromTheFileNameIsMadePrintable) {
  Case c = ParseCase("[model]\ntype = \"rigid-flap\"\n", "dir/bad\xff\x1bname.toml");
  EXPECT_EQ(c.name, "bad??name");
  c = ParseCase("[model]\ntype = \"rigid-flap\"\n", "caf\xc3\xa9.toml");
  EXPECT_EQ(c.name, "caf\xc3\xa9");
}

TEST(CaseCheckTest, ALaterCheckIsReportedAtTheKeysLine) {
  auto check = [](const Case&) { throw InputError("", "blade.targets.lag1", "cannot be reached"); };
  InputError e = Refused(StiffText(), {}, check);
  EXPECT_EQ(e.key(), "blade.targets.lag1");
  EXPECT_THAT(e.where(), ::testing::StartsWith("cases/x.toml:"));
  EXPECT_THAT(e.what(), HasSubstr("cannot be reached"));
  e = Refused(StiffText(), {"blade.targets.lag1=0.5"}, check);
  EXPECT_EQ(e.where(), "--set");
}

}  // namespace
}  // namespace rotoraero
