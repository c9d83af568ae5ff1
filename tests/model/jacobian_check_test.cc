// The models' Jacobians against central differences of their values
// (system/jacobian_check.h): the elastic blade's AD and forward-difference Jacobians, in
// modal and nodal coordinates, with air and cyclic pitch, and the rigid flapping blade.
#include "system/jacobian_check.h"

#include <gtest/gtest.h>

#include "core/constants.h"
#include "fem/structure.h"
#include "model/blade_system.h"
#include "model/rigid_flap.h"
#include "support/paper_blade.h"

namespace rotoraero {
namespace {

struct Blade {
  Structure s;
  std::unique_ptr<BladeSystem> sys;
};

// A uniform hingeless blade of the paper's frequencies (1.125, 1.42, 3.17 per rev), with
// offsets, twist and air, at a trimmed-like operating point in forward flight.
Blade MakeBlade(Coordinates coordinates, JacobianMethod jacobian) {
  const BladeProperties blade = testing_support::PaperTestBlade();
  Blade b{BuildStructure(blade, 5), nullptr};
  const OperatingPoint op{.theta0 = 8.0 * kDegToRad,
                          .theta1c = 1.0 * kDegToRad,
                          .theta1s = -3.0 * kDegToRad,
                          .mu = 0.3,
                          .lambda = 0.02};
  BladeSystemOptions o;
  o.jacobian = jacobian;
  b.sys = MakeBladeSystem(b.s, RotorProperties{}, AeroOptions{},
                          {.modes = 6, .coordinates = coordinates}, op, o);
  return b;
}

TEST(ModelJacobianTest, ElasticBladeAutomaticDifferentiation) {
  for (Coordinates coordinates : {Coordinates::kModal, Coordinates::kNodal}) {
    const Blade b = MakeBlade(coordinates, JacobianMethod::kAutomatic);
    const JacobianCheckResult r =
        CheckJacobians(*b.sys, JacobianCheckPoints(b.sys->size(), 3, 0.01));
    // Exact Jacobians: the difference is the central differences' own error. dF/dq' has
    // entries O(1) while in nodal coordinates F carries the stiff degrees of freedom's
    // large accelerations, so its differences have the round-off eps |F| / h ~ 1e-6
    // (measured 1.1e-6; dF/dq, with entries as large as F / q, 5e-13).
    EXPECT_LT(r.dFdq_error, 1e-7) << r.dFdq_error;
    EXPECT_LT(r.dFdqdot_error, coordinates == Coordinates::kModal ? 1e-7 : 1e-5) << r.dFdqdot_error;
  }
}

TEST(ModelJacobianTest, ElasticBladeForwardDifferences) {
  const Blade b = MakeBlade(Coordinates::kModal, JacobianMethod::kFiniteDifference);
  const JacobianCheckResult r = CheckJacobians(*b.sys, JacobianCheckPoints(b.sys->size(), 3, 0.01));
  // Celi & Friedmann's forward differences (h = 1e-6): first order, error ~ h |F''|.
  EXPECT_LT(r.max_relative_error, 1e-4);
  EXPECT_GT(r.max_relative_error, 0.0);
}

TEST(ModelJacobianTest, RigidFlap) {
  const RigidFlap blade({.lock_number = 8.0,
                         .flap_frequency = 1.1,
                         .mu = 0.35,
                         .theta0 = 8.0 * kDegToRad,
                         .theta1c = 1.5 * kDegToRad,
                         .theta1s = -4.0 * kDegToRad,
                         .twist = -8.0 * kDegToRad,
                         .inflow = 0.04});
  const JacobianCheckResult r = CheckJacobians(blade, JacobianCheckPoints(2, 8, 0.2));
  EXPECT_LT(r.max_relative_error, 1e-9);
}

}  // namespace
}  // namespace rotoraero
