// The model-solver contract (system/): the size checks of PeriodicSystem::Evaluate, the
// default central-difference Jacobians of a value-only model and the Jacobian checker.
#include "system/periodic_system.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/error.h"
#include "problems/textbook.h"
#include "system/finite_difference.h"
#include "system/jacobian_check.h"

namespace rotoraero {
namespace {

// A nonlinear, implicit value-only model: y'' = -sin(y) (1 + cos psi / 2) - c y'^3 - a y''
// as F = [y', -sin(y) (1 + cos psi / 2) - c y'^3 - a q'_2], whose Jacobians are known.
class ValueOnly : public PeriodicSystem {
 public:
  int size() const override { return 2; }
  static constexpr double kC = 0.3, kA = 0.5;
  // The exact Jacobians, for comparison.
  static void Exact(double psi, const Eigen::VectorXd& q, Eigen::MatrixXd* dq,
                    Eigen::MatrixXd* dqd) {
    *dq = Eigen::MatrixXd::Zero(2, 2);
    (*dq)(0, 1) = 1.0;
    (*dq)(1, 0) = -std::cos(q(0)) * (1.0 + 0.5 * std::cos(psi));
    (*dq)(1, 1) = -3.0 * kC * q(1) * q(1);
    *dqd = Eigen::MatrixXd::Zero(2, 2);
    (*dqd)(1, 1) = -kA;
  }

 protected:
  void DoEvaluate(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                  Eigen::VectorXd* F) const override {
    F->resize(2);
    (*F)(0) = q(1);
    (*F)(1) = -std::sin(q(0)) * (1.0 + 0.5 * std::cos(psi)) - kC * std::pow(q(1), 3) - kA * qdot(1);
  }
};

// Returns an F of the wrong size.
class WrongSize : public PeriodicSystem {
 public:
  int size() const override { return 2; }

 protected:
  void DoEvaluate(double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                  Eigen::VectorXd* F) const override {
    *F = Eigen::VectorXd::Zero(3);
  }
};

// The Duffing problem with its Jacobian wrong in one entry by `error`.
class WrongJacobian : public ManufacturedDuffing {
 public:
  explicit WrongJacobian(double error) : error_(error) {}

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override {
    ManufacturedDuffing::DoEvaluateJacobians(psi, q, qdot, F, dFdq, dFdqdot);
    if (dFdq) (*dFdq)(1, 0) += error_;
  }

 private:
  double error_;
};

TEST(PeriodicSystemTest, EvaluateChecksSizes) {
  const ValueOnly s;
  Eigen::VectorXd F;
  EXPECT_THROW(
      s.Evaluate(0.0, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2), &F, nullptr, nullptr),
      UsageError);
  EXPECT_THROW(
      s.Evaluate(0.0, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(1), &F, nullptr, nullptr),
      UsageError);
  try {
    s.Evaluate(0.0, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3), &F, nullptr, nullptr);
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "PeriodicSystem::Evaluate: q and q' must have the system's size 2, got 3 and 3");
  }
  const WrongSize w;
  EXPECT_THROW(
      w.Evaluate(0.0, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2), &F, nullptr, nullptr),
      std::logic_error);
}

TEST(PeriodicSystemTest, ValueOnlyModelGetsCentralDifferenceJacobians) {
  const ValueOnly s;
  for (const JacobianCheckPoint& p : JacobianCheckPoints(2, 8, 1.5)) {
    Eigen::VectorXd F, F0;
    Eigen::MatrixXd J, Jd, E, Ed;
    s.Evaluate(p.psi, p.q, p.qdot, &F, &J, &Jd);
    s.Evaluate(p.psi, p.q, p.qdot, &F0, nullptr, nullptr);
    EXPECT_EQ((F - F0).norm(), 0.0);
    ValueOnly::Exact(p.psi, p.q, &E, &Ed);
    // Central differences: truncation h^2 |F'''| / 6 ~ 1e-11, round-off eps |F| / h ~ 1e-11.
    EXPECT_LT((J - E).cwiseAbs().maxCoeff(), 1e-9) << J << "\n" << E;
    EXPECT_LT((Jd - Ed).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(JacobianCheckTest, TestProblemsPass) {
  const ManufacturedDuffing duffing;
  const MathieuSystem mathieu(1.3, 0.7);
  const CoupledOscillators oscillators(4, 0.05);
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 1.0, -2.0, -0.1;
  const ConstantCoefficientSystem constant(A, Eigen::Vector2d(0.3, -0.2));
  for (const PeriodicSystem* s :
       {static_cast<const PeriodicSystem*>(&duffing), static_cast<const PeriodicSystem*>(&mathieu),
        static_cast<const PeriodicSystem*>(&oscillators),
        static_cast<const PeriodicSystem*>(&constant)}) {
    const JacobianCheckResult r = CheckJacobians(*s, JacobianCheckPoints(s->size(), 6, 1.0));
    EXPECT_LT(r.max_relative_error, 1e-8) << r.dFdq_error << " " << r.dFdqdot_error;
    EXPECT_EQ(r.max_relative_error, std::max(r.dFdq_error, r.dFdqdot_error));
  }
}

TEST(JacobianCheckTest, FindsAWrongEntry) {
  const auto points = JacobianCheckPoints(2, 4, 1.0);
  const double base = CheckJacobians(ManufacturedDuffing(), points).dFdq_error;
  const JacobianCheckResult r = CheckJacobians(WrongJacobian(1e-3), points);
  // Relative to the largest entry of dF/dq (k0 + k1 + 3 eps x^2 = O(1) to O(10)).
  EXPECT_GT(r.dFdq_error, 1e-5);
  EXPECT_GT(r.dFdq_error, 1e3 * base);
  EXPECT_LT(r.dFdqdot_error, 1e-8);
  EXPECT_EQ(r.max_relative_error, r.dFdq_error);
  EXPECT_THROW(CheckJacobians(ManufacturedDuffing(), JacobianCheckPoints(3, 1, 1.0)), UsageError);
}

}  // namespace
}  // namespace rotoraero
