// The model checks of study/case_check.h that the CLI and the Python package share: input
// a command cannot honour is an InputError naming the key, before any work.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "study/case_check.h"

namespace rotoraero {
namespace {

const std::string kRigid = std::string(ROTORAERO_SOURCE_DIR) + "/cases/rigid-flap.toml";
const std::string kStiff = std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml";

// The message of the InputError that loading `path` with `sets` under `check` throws.
std::string ErrorOf(const std::string& path, const std::vector<std::string>& sets,
                    const CaseCheck& check) {
  try {
    LoadCase(path, sets, check);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelCheckTest, TheTrimCommandRefusesTheTrimsOfAnAnalysis) {
  const std::vector<std::vector<std::string>> others = {
      {"trim.type=coupled"}, {"trim.type=wind-tunnel", "controls.shaft_deg=-3"}};
  for (const auto& sets : others) {
    const std::string e = ErrorOf(kStiff, sets, ModelCheck(CaseUse::kTrim));
    EXPECT_NE(e.find("'trim.type'"), std::string::npos) << sets[0] << ": " << e;
    EXPECT_NE(e.find("analyze"), std::string::npos) << e;
  }
  EXPECT_EQ(ErrorOf(kStiff, {}, ModelCheck(CaseUse::kTrim)), "");
  EXPECT_EQ(ErrorOf(kStiff, {"trim.type=coupled"}, ModelCheck(CaseUse::kAnalysis)), "");
}

TEST(ModelCheckTest, ACoupledRigidFlapTrimNeedsAFlapSpringAtValidation) {
  const std::string e = ErrorOf(kRigid, {"trim.type=coupled", "model.flap_frequency=1"},
                                ModelCheck(CaseUse::kAnalysis));
  EXPECT_NE(e.find("'model.flap_frequency'"), std::string::npos) << e;
  EXPECT_NE(e.find("--set"), std::string::npos) << e;  // where the value came from
  EXPECT_EQ(ErrorOf(kRigid, {"trim.type=coupled"}, ModelCheck(CaseUse::kAnalysis)), "");
}

TEST(ModelCheckTest, TheAdvanceRatioRangeDependsOnTheTrimType) {
  const Case propulsive = LoadCase(kRigid);
  EXPECT_THROW(CheckAnalysisMu(propulsive, 1.5, "--mu"), InputError);
  EXPECT_NO_THROW(CheckAnalysisMu(propulsive, 1.0, "--mu"));
  Case fixed = propulsive;
  fixed.trim.type = TrimType::kFixed;
  EXPECT_NO_THROW(CheckAnalysisMu(fixed, 3.0, "--mu"));
  EXPECT_THROW(CheckAnalysisMu(fixed, 3.01, "--mu"), InputError);
}

}  // namespace
}  // namespace rotoraero
