// Hub loads from the blade's own periodic response (model/hub_loads.h, docs/theory.md
// Eqs. (H1)-(H8)): the harmonic filter of the blade sum on synthetic samples, the
// elastic stiff blade against blade-element closed forms and an independent strip
// quadrature, and the rigid flapping blade against the rigid-blade trim's closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analysis.h"
#include "core/constants.h"
#include "core/error.h"
#include "io/case_reader.h"
#include "model/hub_loads.h"

namespace rotoraero {
namespace {

// A near-rigid elastic blade: flap and lag 8/rev, torsion 30/rev, six modes.
Case StiffBlade() {
  return LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml",
                  {"solution.modes=6", "blade.targets.flap1=8", "blade.targets.lag1=8",
                   "blade.targets.torsion1=30", "solution.ql_tolerance=1e-4"});
}

// One blade with known loads: the rotor keeps the harmonics 0 and N_b (times N_b), and
// the inertial load is -dp/dpsi.
TEST(HubLoadsTest, BladeSumKeepsMultiplesOfTheBladeNumber) {
  const int nb = 4, m = 64;
  std::vector<BladeLoadSample> s(m);
  for (int k = 0; k < m; ++k) {
    const double psi = 2 * kPi * k / m;
    s[k].force = {0.3 + std::cos(psi), 0.1 * std::sin(2 * psi), 2.0 + 0.5 * std::cos(4 * psi)};
    s[k].moment = {0.7 * std::sin(4 * psi + 0.3), -0.2, 0.0};
    s[k].momentum = {0.0, 0.0, 0.25 * std::sin(4 * psi)};   // -dp/dpsi = -cos(4 psi)
    s[k].angular_momentum = {std::cos(3 * psi), 0.0, 0.0};  // 3/rev: filtered out
  }
  const RotorHubLoads h = RotorLoadsFromSamples(s, nb, 2.0, 3.0);
  ASSERT_TRUE(h.available);
  EXPECT_NEAR(h.mean.CH, 2.0 * nb * 0.3, 1e-12);
  EXPECT_NEAR(h.mean.CY, 0.0, 1e-12);
  EXPECT_NEAR(h.mean.CT, 2.0 * nb * 2.0, 1e-12);
  EXPECT_NEAR(h.mean.CMx, 0.0, 1e-12);
  EXPECT_NEAR(h.mean.CMy, 3.0 * nb * -0.2, 1e-12);
  EXPECT_NEAR(h.vibratory.CT, 2.0 * nb * 0.5, 1e-12);  // (0.5 - 1) cos 4 psi
  EXPECT_NEAR(h.vibratory.CH, 0.0, 1e-12);
  EXPECT_NEAR(h.vibratory.CMx, 3.0 * nb * 0.7, 1e-12);
}

// Hover, stiff blade, the rigid trim's controls: C_T against the blade-element closed
// form sigma a (theta0/6 - lambda/4) [Johnson 1980 Eq. (5-14); Leishman 2006 Eq. (3.54)]
// for the loads the elastic blade's own section model gives. The closed form drops
// second-order terms (sin theta for theta, the profile drag's tilt: +0.1 % here) and
// the blade is not quite rigid (tip torsion -0.01 deg: -0.25 %), hence 0.5 %. The
// in-plane loads and moments vanish by symmetry, and so do the 4/rev loads.
TEST(HubLoadsTest, StiffBladeHoverThrustIsTheBladeElementClosedForm) {
  const Case c = StiffBlade();
  const Structure s = BuildStructure(c);
  const AnalysisResult r = Analyze(c, s, 0.0);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_TRUE(r.hub_loads.available) << r.hub_loads.note;
  const double sa = c.rotor.solidity * c.rotor.lift_slope;
  const double ct = sa * (r.trim.theta0 / 6.0 - r.trim.lambda / 4.0);
  EXPECT_NEAR(r.hub_loads.mean.CT / ct, 1.0, 5e-3);
  for (double v : {r.hub_loads.mean.CH, r.hub_loads.mean.CY, r.hub_loads.mean.CMx,
                   r.hub_loads.mean.CMy, r.hub_loads.vibratory.CT, r.hub_loads.vibratory.CMy})
    EXPECT_LT(std::abs(v), 1e-8 * ct / 5e-3);
}

// mu = 0.3 at the rigid trim's controls: the stiff elastic blade's C_T is NOT the rigid
// trim's 0.005 (its loads are forward-flow), but the strip integral of the elastic
// blade's own section model with reversed flow, L = -(rho a c / 2) |u_T| (u_P - u_T
// theta), u_T = r + mu sin psi, u_P = lambda, computed here by an independent 2-D
// quadrature of the undeformed blade (7 % below 0.005; within 1 % of the elastic blade,
// the rest being the second-order terms and the small deformation). The same quadrature
// with u_T |u_T| -> u_T^2 gives the rigid trim's 0.005.
TEST(HubLoadsTest, StiffBladeForwardFlightThrustIsTheReversedFlowStripIntegral) {
  const Case c = StiffBlade();
  const Structure s = BuildStructure(c);
  const double mu = 0.3;
  const AnalysisResult r = Analyze(c, s, mu);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_TRUE(r.hub_loads.available) << r.hub_loads.note;
  const TrimResult& t = r.trim;
  double reversed = 0.0, forward = 0.0;
  const int nr = 2000, np = 720;
  for (int i = 0; i < nr; ++i) {
    const double rr = (i + 0.5) / nr;
    for (int j = 0; j < np; ++j) {
      const double psi = 2 * kPi * j / np;
      const double ut = rr + mu * std::sin(psi);
      const double th = t.theta0 + t.theta1c * std::cos(psi) + t.theta1s * std::sin(psi);
      reversed += -0.5 * std::abs(ut) * (t.lambda - ut * th);
      forward += 0.5 * (th * ut * ut - t.lambda * ut);
    }
  }
  const double sa = c.rotor.solidity * c.rotor.lift_slope;
  reversed *= sa / (nr * np);
  forward *= sa / (nr * np);
  EXPECT_NEAR(forward / c.rotor.thrust_coefficient, 1.0, 1e-4);  // the rigid trim's model
  EXPECT_LT(reversed / c.rotor.thrust_coefficient, 0.95);
  EXPECT_NEAR(r.hub_loads.mean.CT / reversed, 1.0, 1e-2);
  // The near-rigid blade's hub moments are those of an 8/rev spring: a tilt of the tip
  // path plane by 1e-4 rad gives sigma a (p^2 - 1) 1e-4 / (2 gamma) ~ 2.5e-4: finite.
  EXPECT_TRUE(std::isfinite(r.hub_loads.mean.CMx) && std::isfinite(r.hub_loads.mean.CMy));
}

// The rigid flapping blade at its own rigid-blade trim, mu = 0.3: its mean C_T and C_H
// from the periodic response against the trim's first-harmonic closed forms (C_T, and
// the full blade-element H-force of HForceModel::kBladeElement); they differ only by
// the response's higher harmonics. Its hub moments from the spring, against the trim
// formula with the response's own first harmonics.
TEST(HubLoadsTest, RigidFlapLoadsAreTheRigidTrimClosedForms) {
  Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/rigid-flap.toml");
  const double mu = 0.3;
  const AnalysisResult r = AnalyzeRigidFlap(c, mu);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_TRUE(r.hub_loads.available) << r.hub_loads.note;
  RotorProperties rotor = c.rotor;
  rotor.lock_number = c.model.lock_number;
  RigidBladeRotor rb = RigidBladeRotorFromCase(rotor, c.model.flap_frequency);
  rb.h_force = HForceModel::kBladeElement;
  const HubLoads closed = RigidBladeHubLoads(rb, mu, r.trim.x());
  EXPECT_NEAR(r.hub_loads.mean.CT / closed.thrust, 1.0, 2e-3);
  EXPECT_NEAR(r.hub_loads.mean.CH / closed.h_force, 1.0, 2e-2);
  // First harmonics of the response's beta.
  double b1c = 0.0, b1s = 0.0;
  const int m = 256;
  for (int k = 0; k < m; ++k) {
    const double psi = 2 * kPi * k / m;
    b1c += 2.0 / m * r.response.q(psi)(0) * std::cos(psi);
    b1s += 2.0 / m * r.response.q(psi)(0) * std::sin(psi);
  }
  const double p2 = c.model.flap_frequency * c.model.flap_frequency;
  const double k =
      -c.rotor.solidity * c.rotor.lift_slope * (p2 - 1.0) / (2.0 * c.model.lock_number);
  EXPECT_NEAR(r.hub_loads.mean.CMy, k * b1c, 1e-10);
  EXPECT_NEAR(r.hub_loads.mean.CMx, k * b1s, 1e-10);
}

}  // namespace
}  // namespace rotoraero

namespace rotoraero {
namespace {

// R1-R5 of the propulsive trim (A18) with the analysed blade's own mean hub loads.
double CoupledResidual(const Case& c, const AnalysisResult& r) {
  const PropulsiveTrimTarget target{r.mu, c.rotor.thrust_coefficient, c.rotor.flat_plate_area};
  const HubLoads h{.thrust = r.hub_loads.mean.CT,
                   .h_force = r.hub_loads.mean.CH,
                   .pitch_moment = r.hub_loads.mean.CMy,
                   .roll_moment = r.hub_loads.mean.CMx};
  return PropulsiveTrimResidual(target, r.trim.x(), h).cwiseAbs().maxCoeff();
}

// The rigid flapping blade trimmed with its own hub loads (trim.type = "coupled"): the
// reported response meets the targets, and the controls are those of the rigid-blade
// trim with the full blade-element H-force (A23), the same loads to first harmonics.
// Any number of blades the case accepts gets its N_b/rev harmonic resolved (at least
// 4 N_b samples), so the hub loads never reach the sampling assertion.
TEST(HubLoadsTest, ManyBladesAreSampledEnough) {
  const Case c =
      LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/rigid-flap.toml", {"rotor.blades=64"});
  const AnalysisResult r = AnalyzeRigidFlap(c, 0.3);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_TRUE(r.hub_loads.available) << r.hub_loads.note;
  EXPECT_EQ(r.hub_loads.blades, 64);
  EXPECT_TRUE(std::isfinite(r.hub_loads.vibratory.CT));
}

TEST(CoupledTrimTest, RigidFlapMeetsTheTargetsWithItsOwnLoads) {
  const Case c =
      LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/rigid-flap.toml", {"trim.type=coupled"});
  const double mu = 0.3;
  const AnalysisResult r = AnalyzeRigidFlap(c, mu);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_TRUE(r.hub_loads.available);
  EXPECT_LT(CoupledResidual(c, r), 2e-9);  // the trim tolerance floor 1e-9, Eq. (A25)
  EXPECT_FALSE(r.rigid_trim.residual_history.empty());
  EXPECT_GE(r.trim.iterations, 1);
  RotorProperties rotor = c.rotor;
  rotor.lock_number = c.model.lock_number;
  RigidBladeRotor rb = RigidBladeRotorFromCase(rotor, c.model.flap_frequency);
  rb.h_force = HForceModel::kBladeElement;
  const TrimResult full = TrimRigidBlade(rb, mu);
  ASSERT_TRUE(full.converged());
  EXPECT_NEAR(r.trim.theta0 * kRadToDeg, full.theta0 * kRadToDeg, 0.02);
  EXPECT_NEAR(r.trim.theta1s * kRadToDeg, full.theta1s * kRadToDeg, 0.05);
  EXPECT_NEAR(r.trim.alpha_R * kRadToDeg, full.alpha_R * kRadToDeg, 0.05);
}

TEST(CoupledTrimTest, TrimTypeIsACaseKey) {
  const std::string path = std::string(ROTORAERO_SOURCE_DIR) + "/cases/rigid-flap.toml";
  EXPECT_EQ(LoadCase(path).trim.type, TrimType::kPropulsive);
  EXPECT_EQ(LoadCase(path, {"trim.type=coupled"}).trim.type, TrimType::kCoupled);
  try {
    LoadCase(path, {"trim.type=sideways"});
    FAIL() << "accepted trim.type = sideways";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trim.type"), std::string::npos) << e.what();
  }
  // A coupled trim of hub moments needs a flap spring.
  const Case hinged = LoadCase(path, {"trim.type=coupled", "model.flap_frequency=1"});
  EXPECT_THROW(AnalyzeRigidFlap(hinged, 0.3), InputError);
}

}  // namespace
}  // namespace rotoraero
