// Pitt-Peters dynamic inflow coupled to the elastic blade (model/dynamic_inflow.h): the
// coupled Jacobians against central differences, the inflow rows' steady state against
// the static gain, and the blade operator's inflow terms against their definition.
#include "model/dynamic_inflow.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "aero/inflow.h"
#include "core/constants.h"
#include "fem/structure.h"
#include "support/paper_blade.h"
#include "system/jacobian_check.h"

namespace rotoraero {
namespace {

struct Blade {
  Structure s;
  std::unique_ptr<BladeSystem> sys;
};

// The test blade (testing_support::PaperTestBlade) with air.
Blade MakeBlade(JacobianMethod jacobian, const OperatingPoint& op) {
  const BladeProperties blade = testing_support::PaperTestBlade();
  Blade b{BuildStructure(blade, 5), nullptr};
  BladeSystemOptions o;
  o.jacobian = jacobian;
  b.sys = MakeBladeSystem(b.s, RotorProperties{}, AeroOptions{}, {.modes = 6}, op, o);
  return b;
}

const OperatingPoint kForward{.theta0 = 8.0 * kDegToRad,
                              .theta1c = 1.0 * kDegToRad,
                              .theta1s = -3.0 * kDegToRad,
                              .mu = 0.3,
                              .lambda = 0.02,
                              .lambda_c = 0.01,
                              .lambda_s = -0.005};

DynamicInflowParameters Parameters(const OperatingPoint& op) {
  // A reference varying over psi (3 samples: mean and first harmonics).
  Eigen::Matrix3Xd ref(3, 3);
  ref << 0.005, 0.006, 0.004, 1e-4, -1e-4, 2e-4, -2e-4, 0.0, 1e-4;
  return PittPetersParameters(4, op.mu, op.lambda, op.lambda + 0.01, ref);
}

TEST(DynamicInflowTest, CoupledJacobiansMatchCentralDifferences) {
  for (JacobianMethod m : {JacobianMethod::kAutomatic, JacobianMethod::kFiniteDifference}) {
    const Blade b = MakeBlade(m, kForward);
    const DynamicInflowSystem sys(*b.sys, Parameters(kForward), b.sys->Modes());
    EXPECT_EQ(sys.size(), 2 * b.sys->num_coordinates() + 3);
    const JacobianCheckResult r = CheckJacobians(sys, JacobianCheckPoints(sys.size(), 3, 0.01));
    // AD: exact, the differences' own error (as the blade alone); the paper's forward
    // differences, step 1e-6: first order, O(h |F''|).
    const double tol = m == JacobianMethod::kAutomatic ? 1e-7 : 1e-4;
    EXPECT_LT(r.dFdq_error, tol) << r.dFdq_error;
    EXPECT_LT(r.dFdqdot_error, tol) << r.dFdqdot_error;
  }
}

// C_ref(psi) interpolates its samples, and a mean plus first harmonics exactly.
TEST(DynamicInflowTest, ReferenceLoadsInterpolate) {
  DynamicInflowParameters p;
  const int k = 7;
  p.reference_samples.resize(3, k);
  auto f = [](double psi) {
    return Eigen::Vector3d(0.005 + 1e-3 * std::cos(psi), 2e-4 * std::sin(2 * psi),
                           -1e-4 + 3e-4 * std::cos(3 * psi));
  };
  for (int j = 0; j < k; ++j) p.reference_samples.col(j) = f(2 * kPi * j / k);
  for (double psi : {0.0, 2 * kPi / 7, 0.3, 2.5, 5.9})
    EXPECT_LT((p.ReferenceLoads(psi) - f(psi)).norm(), 1e-15) << psi;
}

// The inflow rows vanish at d = L (C - C_ref): the static Pitt-Peters inflow, C held at
// its value at the state (Eq. (I8) with d' = 0).
TEST(DynamicInflowTest, SteadyStateIsTheStaticGain) {
  const Blade b = MakeBlade(JacobianMethod::kAutomatic, kForward);
  const DynamicInflowParameters p = Parameters(kForward);
  const DynamicInflowSystem sys(*b.sys, p, b.sys->Modes());
  const int n = b.sys->num_coordinates();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2 * n + 3), qdot = q;
  q.head(n).setConstant(0.01);
  const double psi = 0.7;
  // C depends on d: Newton on the inflow rows with the system's own Jacobian block.
  Eigen::VectorXd F;
  Eigen::MatrixXd J;
  for (int k = 0; k < 8; ++k) {
    sys.Evaluate(psi, q, qdot, &F, &J, nullptr);
    q.tail(3) -= J.block(2 * n, 2 * n, 3, 3).lu().solve(F.tail(3));
  }
  sys.Evaluate(psi, q, qdot, &F, nullptr, nullptr);
  // There d is the static gain times the loads held at their value there.
  const Eigen::Vector3d d_static =
      p.static_gain * (sys.LoadCoefficients(psi, q, qdot) - p.ReferenceLoads(psi));
  EXPECT_LT((q.tail(3) - d_static).norm(), 1e-12 * q.tail(3).norm())
      << q.tail(3).transpose() << " vs " << d_static.transpose();
  EXPECT_GT(q.tail(3).norm(), 1e-4);  // a real perturbation
  EXPECT_LT(F.tail(3).norm(), 1e-12 * (1.0 + q.tail(3).norm())) << F.tail(3).transpose();
}

// The operator's inflow: the perturbation d enters as d0 + r (dc cos psi + ds sin psi)
// exactly as the operating point's harmonics do, and u_P' includes the explicit psi
// dependence of both (central differences of u_P in psi about the undeformed blade).
TEST(DynamicInflowTest, OperatorInflowTermsAndTheirPsiDerivative) {
  const Blade b = MakeBlade(JacobianMethod::kAutomatic, kForward);
  const BladeOperator& op = b.sys->blade_operator();
  const std::array<Jet<double>, kNumFields> zero{};
  const Jet<double> u{};
  OperatingPoint uniform = kForward;
  uniform.lambda_c = uniform.lambda_s = 0.0;
  const std::array<double, 3> d = {0.004, kForward.lambda_c, kForward.lambda_s};
  OperatingPoint shifted = uniform;
  shifted.lambda += d[0];
  const int g = op.mesh().num_stations() - 2;
  double worst = 0.0, worst_rate = 0.0;
  for (double psi : {0.0, 0.9, 2.1, 4.0}) {
    const SectionKinematics<double> a = op.AeroKinematics(psi, shifted, g, zero, u);
    OperatingPoint both = kForward;
    both.lambda += d[0];
    const SectionKinematics<double> c = op.AeroKinematics(psi, both, g, zero, u);
    const std::array<double, 3> dh = {d[0], 0.0, 0.0};
    const SectionKinematics<double> e = op.AeroKinematics(psi, kForward, g, zero, u, &dh);
    const std::array<double, 3> dall = d;
    const SectionKinematics<double> f = op.AeroKinematics(psi, uniform, g, zero, u, &dall);
    worst = std::max(
        {worst, std::abs(c.u_P - e.u_P), std::abs(c.u_P - f.u_P), std::abs(c.u_P_dot - f.u_P_dot)});
    // The harmonics change u_P: not a no-op.
    EXPECT_GT(std::abs(c.u_P - a.u_P), 1e-4);
    const double h = 1e-5;
    const double fd = (op.AeroKinematics(psi + h, both, g, zero, u).u_P -
                       op.AeroKinematics(psi - h, both, g, zero, u).u_P) /
                      (2 * h);
    worst_rate = std::max(worst_rate, std::abs(fd - c.u_P_dot));
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_LT(worst_rate, 1e-9);
}

}  // namespace
}  // namespace rotoraero
