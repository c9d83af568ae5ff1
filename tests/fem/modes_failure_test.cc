// A blade built in code, past the case-file bounds, makes the eigenproblem fail
// numerically: ComputeModes and the target solve report it as an InputError naming
// the key, never an assertion or negative "frequencies" (issue 12).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "fem/mesh.h"
#include "fem/modes.h"
#include "fem/targets.h"

namespace rotoraero {
namespace {

using ::testing::HasSubstr;

BladeProperties Beam() {
  BladeProperties b;
  b.EI_flap = 0.01;
  b.EI_lag = 0.02;
  b.GJ = 0.005;
  b.km1 = 0.0;
  b.km2 = 0.025;
  b.nodes.clear();
  for (int i = 0; i <= 10; ++i) b.nodes.push_back(i / 10.0);
  return b;
}

InputError ModesError(const BladeProperties& b) {
  try {
    ComputeModes(Mesh(b, 5), {});
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("");
}

TEST(ModesFailureTest, NegativeOmegaSquaredIsAFailure) {
  // km2 = 1e-10 gave flap1 = -350/rev; EI_flap = 1e12 gave lag1 = -23.6/rev.
  BladeProperties b = Beam();
  b.km2 = 1e-10;
  InputError e = ModesError(b);
  EXPECT_EQ(e.key(), "blade");
  EXPECT_THAT(e.what(), HasSubstr("omega^2"));
  b = Beam();
  b.EI_flap = 1e12;
  EXPECT_EQ(ModesError(b).key(), "blade");
}

TEST(ModesFailureTest, MassNotPositiveDefiniteIsAFailure) {
  BladeProperties b = Beam();
  b.mass = 1e308;
  EXPECT_EQ(ModesError(b).key(), "blade");
  b = Beam();
  b.nodes = {0.0, 1e-300, 1.0};
  EXPECT_EQ(ModesError(b).key(), "blade");
}

TEST(ModesFailureTest, TargetSolveNamesTheTarget) {
  BladeProperties b = Beam();
  b.EI_flap = 1e300;  // the shape of a targeted stiffness
  b.targets.flap1 = 1.125;
  try {
    ResolveTargets(b, 5);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "blade.targets.flap1");
  }
}

TEST(ModesFailureTest, ASpinningStringIsNotAFailure) {
  // No bending stiffness: the lowest lag omega^2 is near 0 (lag^2 = flap^2 - 1 for the
  // spinning string, both within the mesh's error: cubic elements represent a string
  // poorly, 10 elements give flap1 = 1.009 for 1).
  BladeProperties b = Beam();
  b.EI_lag = 0.0;
  b.EI_flap = 0.0;
  ModeSet set = ComputeModes(Mesh(b, 5), {.uncoupled = true});
  const double flap = ModesOfType(set, "flap", 1).at(0).frequency;
  const double lag = ModesOfType(set, "lag", 1).at(0).frequency;
  EXPECT_NEAR(flap, 1.0, 2e-2);
  EXPECT_NEAR(lag * lag, flap * flap - 1.0, 1e-4);
  EXPECT_GT(lag * lag, -kNegativeOmegaSqTolerance);
}

}  // namespace
}  // namespace rotoraero
