// The implicit blade operator against the explicit linear operators, its own
// finite differences, and the symmetries the mechanics imply.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/constants.h"
#include "core/error.h"
#include "fem/linear_operator.h"
#include "fem/modes.h"
#include "io/case_reader.h"
#include "model/blade_system.h"

namespace rotoraero {
namespace {

double RelDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

// A blade with every coupling switched on.
Case CoupledCase(double lock_number) {
  Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml");
  c.blade.x_I = 0.05;
  c.blade.x_A = -0.05;
  c.blade.km1 = 0.008;
  c.blade.twist_deg = Distribution({0.0, 1.0}, {0.0, -8.0});
  c.blade.precone_deg = 2.5;
  c.blade.root_offset = 0.04;
  c.rotor.lock_number = lock_number;
  c.solution.coordinates = Coordinates::kNodal;
  return c;
}

struct Fixture {
  Case c;
  Structure s;
  std::unique_ptr<BladeSystem> sys;
};

Fixture Make(double lock_number, const OperatingPoint& op, BladeSystemOptions o = {}) {
  Case c = CoupledCase(lock_number);
  Structure s = BuildStructure(c);
  auto sys = MakeBladeSystem(c, s, op, o);
  return Fixture{std::move(c), std::move(s), std::move(sys)};
}

Eigen::VectorXd Random(int n, double scale, unsigned seed) {
  std::srand(seed);
  return scale * Eigen::VectorXd::Random(n);
}

// About the undeformed blade the implicit operator linearizes to the hand-derived
// explicit M and K of fem/linear_operator.h (no air, no cyclic pitch).
TEST(BladeOperatorTest, LinearPartEqualsExplicitOperators) {
  OperatingPoint op;
  op.theta0 = 9.0 * kDegToRad;
  Fixture f = Make(0.0, op);
  const int n = f.sys->num_coordinates();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd Ry, Ryd, Rydd;
  f.sys->Residual(0.3, z, z, z, nullptr, &Ry, &Ryd, &Rydd);
  LinearOperators ops = AssembleLinearOperators(f.s.mesh, op.theta0);
  EXPECT_LT(RelDiff(Rydd, ops.mass), 1e-12);
  EXPECT_LT(RelDiff(Ry, ops.stiffness), 1e-12);
  // The linear Coriolis operator is gyroscopic: skew-symmetric.
  EXPECT_LT((Ryd + Ryd.transpose()).norm(), 1e-12 * Ry.norm());
}

// With the tension-torsion term (blade.kA > 0) the explicit operators carry the trapeze
// stiffness N kA^2 in Kz(phi', phi') (docs/theory.md Eq. (S4)); untwisted, that is all
// of its linear part.
TEST(BladeOperatorTest, LinearPartWithTrapezeEqualsExplicitOperators) {
  OperatingPoint op;
  op.theta0 = 9.0 * kDegToRad;
  Case c = CoupledCase(0.0);
  c.blade.twist_deg = 0.0;
  c.blade.kA = Distribution({0.0, 1.0}, {0.045, 0.03});
  Structure s = BuildStructure(c);
  auto sys = MakeBladeSystem(c, s, op, {});
  const int n = sys->num_coordinates();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd Ry, Ryd, Rydd;
  sys->Residual(0.3, z, z, z, nullptr, &Ry, &Ryd, &Rydd);
  LinearOperators ops = AssembleLinearOperators(s.mesh, op.theta0);
  EXPECT_LT(RelDiff(Rydd, ops.mass), 1e-12);
  EXPECT_LT(RelDiff(Ry, ops.stiffness), 1e-12);
}

// Uniform blade, torsion only, in the centrifugal field with tension N = (1 - x^2)/2:
// the Rayleigh quotient of the trapeze term for the mode shape equals
// int N kA^2 phi'^2 dx (independent integration of the same shape).
TEST(BladeOperatorTest, TrapezeStiffnessIsTensionTimesKaSquared) {
  Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml");
  const double ka = 0.0375;
  Case with = c;
  with.blade.kA = ka;
  Structure s = BuildStructure(c);
  with.blade.GJ = s.targets.blade.GJ;
  with.blade.targets.torsion1.reset();
  Structure sw = BuildStructure(with);
  LinearOperators a = AssembleLinearOperators(s.mesh, 0.0),
                  b = AssembleLinearOperators(sw.mesh, 0.0);
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(s.mesh.num_dofs());
  for (int d = 0; d < s.mesh.num_dofs(); ++d)
    if (s.mesh.dof_type(d) == DofType::kTorsion) phi(d) = 0.3 + 0.01 * d;
  const double added = phi.dot((b.stiffness - a.stiffness) * phi);
  const Eigen::VectorXd p1 = s.mesh.field(kPhi1) * phi;
  double reference = 0.0;
  for (int g = 0; g < s.mesh.num_stations(); ++g) {
    const double x = s.mesh.stations()[g].x;
    reference += s.mesh.stations()[g].weight * 0.5 * (1.0 - x * x) * ka * ka * p1(g) * p1(g);
  }
  EXPECT_NEAR(added, reference, 1e-12 * reference);
}

// blade.kA from the case file: with GJ held, the trapeze term raises the torsion
// frequencies by the Rayleigh quotient of its stiffness to first order,
// omega^2 - omega0^2 = phi^T dK phi + O(dK^2) for the mass-normalized mode phi.
TEST(BladeOperatorTest, CaseKeyKaRaisesTorsionByTheTrapezeRayleighQuotient) {
  const std::string path = std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml";
  Case c = LoadCase(path);
  Structure s0 = BuildStructure(c);
  const std::string gj = "blade.GJ=" + std::to_string(s0.targets.blade.GJ(0.0));
  Case held = LoadCase(path, {gj});
  held.blade.targets.torsion1.reset();
  Case with = LoadCase(path, {"blade.kA=0.02", gj});
  with.blade.targets.torsion1.reset();
  EXPECT_EQ(with.blade.kA(0.5), 0.02);
  EXPECT_THROW(LoadCase(path, {"blade.kA=0.7"}), InputError);
  ModeSet a = ComputeModes(BuildStructure(held).mesh, {.uncoupled = true});
  Structure sw = BuildStructure(with);
  ModeSet b = ComputeModes(sw.mesh, {.uncoupled = true});
  const Mode t0 = ModesOfType(a, "torsion", 1)[0], t1 = ModesOfType(b, "torsion", 1)[0];
  const double rayleigh = t0.shape.dot((b.operators.stiffness - a.operators.stiffness) * t0.shape);
  ASSERT_GT(rayleigh, 0.0);
  const double shift = t1.omega_sq - t0.omega_sq;
  // The rest is second order in the change of shape (measured 2.6e-3 of the quotient).
  EXPECT_NEAR(shift, rayleigh, 0.01 * rayleigh);
  EXPECT_LT(shift, rayleigh);  // the lowest eigenvalue lies below the Rayleigh quotient
}

// Static structural and centrifugal loads derive from a potential: the tangent
// stiffness is symmetric at any deformed static state.
TEST(BladeOperatorTest, StaticTangentStiffnessIsSymmetric) {
  OperatingPoint op;
  op.theta0 = 6.0 * kDegToRad;
  Fixture f = Make(0.0, op);
  const int n = f.sys->num_coordinates();
  Eigen::VectorXd y = Random(n, 0.05, 3), z = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd Ry;
  f.sys->Residual(1.0, y, z, z, nullptr, &Ry, nullptr, nullptr);
  EXPECT_LT((Ry - Ry.transpose()).norm(), 1e-11 * Ry.norm());
  // Also with the tension-torsion term on a twisted blade: the trapeze work comes from
  // the inextensibility constraint (Eq. S4), so it is conservative too.
  Case c = CoupledCase(0.0);
  c.blade.kA = 0.04;
  Structure s = BuildStructure(c);
  auto sys = MakeBladeSystem(c, s, op, {});
  sys->Residual(1.0, y, z, z, nullptr, &Ry, nullptr, nullptr);
  EXPECT_LT((Ry - Ry.transpose()).norm(), 1e-11 * Ry.norm());
}

// Forward differences (Celi & Friedmann Eqs. 20-21) agree with automatic
// differentiation to their truncation error O(h), in forward flight with air.
TEST(BladeOperatorTest, FiniteDifferencesAgreeWithAutomaticDifferentiation) {
  OperatingPoint op{.theta0 = 0.15, .theta1c = 0.02, .theta1s = -0.06, .mu = 0.35, .lambda = 0.03};
  Fixture f = Make(5.5, op);
  const int n = f.sys->num_coordinates();
  Eigen::VectorXd y = Random(n, 0.03, 5), yd = Random(n, 0.03, 6), ydd = Random(n, 0.03, 7);
  Eigen::MatrixXd J[3];
  f.sys->Residual(2.0, y, yd, ydd, nullptr, &J[0], &J[1], &J[2]);
  double err_prev = 0;
  for (double h : {1e-4, 1e-5}) {
    BladeSystemOptions o;
    o.jacobian = JacobianMethod::kFiniteDifference;
    o.fd_step = h;
    Fixture g = Make(5.5, op, o);
    Eigen::MatrixXd K[3];
    g.sys->Residual(2.0, y, yd, ydd, nullptr, &K[0], &K[1], &K[2]);
    double err = 0;
    for (int i = 0; i < 3; ++i) err = std::max(err, RelDiff(K[i], J[i]));
    EXPECT_LT(err, 50 * h) << "h = " << h;
    if (err_prev > 0) {
      EXPECT_LT(err, 0.3 * err_prev);  // first order in h
    }
    err_prev = err;
  }
}

// Modal and nodal coordinates give the same generalized loads for the same field:
// R_modal(a) = Phi^T R_nodal(Phi a).
TEST(BladeOperatorTest, ModalAndNodalCoordinatesAgree) {
  OperatingPoint op{.theta0 = 0.14, .theta1c = 0.01, .theta1s = -0.05, .mu = 0.3, .lambda = 0.02};
  Fixture nodal = Make(5.5, op);
  Case c = nodal.c;
  c.solution.coordinates = Coordinates::kModal;
  auto modal = MakeBladeSystem(c, nodal.s, op, {});
  const Eigen::MatrixXd& phi = modal->basis();
  const int m = modal->num_coordinates();
  Eigen::VectorXd a = Random(m, 0.05, 11), ad = Random(m, 0.05, 12), add = Random(m, 0.05, 13);
  Eigen::VectorXd rm, rn;
  modal->Residual(0.7, a, ad, add, &rm, nullptr, nullptr, nullptr);
  nodal.sys->Residual(0.7, phi * a, phi * ad, phi * add, &rn, nullptr, nullptr, nullptr);
  EXPECT_LT((rm - phi.transpose() * rn).norm(), 1e-12 * rm.norm());
}

// No air, no aerodynamic load: lock number 0 equals switching the term off.
TEST(BladeOperatorTest, ZeroAirDensityGivesZeroAerodynamicLoad) {
  OperatingPoint op{.theta0 = 0.14, .mu = 0.3, .lambda = 0.02};
  Fixture air = Make(5.5, op), none = Make(0.0, op);
  const int n = air.sys->num_coordinates();
  Eigen::VectorXd y = Random(n, 0.02, 21), z = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd r_air, r_none;
  air.sys->Residual(0.5, y, z, z, &r_air, nullptr, nullptr, nullptr);
  none.sys->Residual(0.5, y, z, z, &r_none, nullptr, nullptr, nullptr);
  EXPECT_GT((r_air - r_none).norm(), 1e-4 * r_none.norm());  // air does something
  BladeSystemOptions off;
  off.terms.aerodynamic = false;
  Fixture air_off = Make(5.5, op, off);
  Eigen::VectorXd r_off;
  air_off.sys->Residual(0.5, y, z, z, &r_off, nullptr, nullptr, nullptr);
  EXPECT_LT((r_off - r_none).norm(), 1e-14 * r_none.norm());
}

}  // namespace
}  // namespace rotoraero
