// The elastic blade's switching functions (system/periodic_system.h): u_T at every
// station, whose sign changes are where reversed flow begins or ends (docs/theory.md
// Eq. (A15r)), against the rigid blade's closed form.
#include <cmath>

#include <gtest/gtest.h>

#include "core/constants.h"
#include "core/error.h"
#include "fem/structure.h"
#include "model/blade_system.h"

namespace rotoraero {
namespace {

std::unique_ptr<BladeSystem> MakeBlade(const Structure& s, double lock_number) {
  const OperatingPoint op{.theta0 = 8.0 * kDegToRad,
                          .theta1c = 1.0 * kDegToRad,
                          .theta1s = -3.0 * kDegToRad,
                          .mu = 0.3,
                          .lambda = 0.0};
  RotorProperties rotor;
  rotor.lock_number = lock_number;
  return MakeBladeSystem(s, rotor, AeroOptions{}, {.modes = 6}, op, BladeSystemOptions{});
}

// Undeformed, untwisted, no inflow: the section frame is the pitch rotation alone and
// u_T = (x + mu sin psi) cos(theta(psi)).
TEST(BladeSwitchesTest, UndeformedBladeGivesTheRigidTangentialVelocity) {
  BladeProperties blade;
  const Structure s = BuildStructure(blade, 5);
  const auto sys = MakeBlade(s, RotorProperties{}.lock_number);
  const Mesh& mesh = sys->blade_operator().mesh();
  ASSERT_EQ(sys->num_switches(), mesh.num_stations());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(sys->size());
  Eigen::VectorXd u_T;
  int reversed = 0;
  for (double psi : {0.0, 1.0, 3.5, 1.5 * kPi, 5.5}) {
    sys->Switches(psi, zero, zero, &u_T);
    const double theta = (8.0 + 1.0 * std::cos(psi) - 3.0 * std::sin(psi)) * kDegToRad;
    for (int g = 0; g < mesh.num_stations(); ++g) {
      const double x = mesh.root_offset() + mesh.stations()[g].x;
      EXPECT_NEAR(u_T(g), (x + 0.3 * std::sin(psi)) * std::cos(theta), 1e-14) << psi << " " << g;
      if (u_T(g) < 0.0) ++reversed;
    }
  }
  EXPECT_GT(reversed, 0);  // stations inside the reversed-flow circle at psi = 3 pi / 2
  // No air: no reversed flow to switch at.
  EXPECT_EQ(MakeBlade(s, 0.0)->num_switches(), 0);
  EXPECT_THROW(sys->Switches(0.0, Eigen::VectorXd::Zero(2), zero, &u_T), UsageError);
}

}  // namespace
}  // namespace rotoraero
