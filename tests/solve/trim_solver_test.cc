// SolveTrim (solve/trim.h) on textbook systems with known roots: full Newton and
// Broyden's updates between Jacobians, and a search that stops after failed evaluations.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "solve/trim.h"

namespace rotoraero {
namespace {

// Two nonlinear pairs and a cubic with analytic roots, counted:
//   R1 = x1 + x2 - 3, R2 = x1^2 + x2^2 - 9 (a line through a circle): roots (0, 3) and
//     (3, 0), from (1, 5) the first;
//   R3 = x3^2 + x4^2 - 2, R4 = exp(x3 - 1) + x4^3 - 2: root (1, 1), from (1.5, 1.5);
//   R5 = x5^3 + x5 - 2 = (x5 - 1)(x5^2 + x5 + 2): the only real root 1.
// The Jacobian is the default central differences (10 residuals), as for the response trims.
class Textbook : public TrimEquations {
 public:
  TrimVector Residual(const TrimVector& x) const override {
    ++calls;
    TrimVector r;
    r << x(0) + x(1) - 3.0, x(0) * x(0) + x(1) * x(1) - 9.0, x(2) * x(2) + x(3) * x(3) - 2.0,
        std::exp(x(2) - 1.0) + x(3) * x(3) * x(3) - 2.0, x(4) * x(4) * x(4) + x(4) - 2.0;
    return r;
  }
  mutable int calls = 0;
};

TrimVector Start() {
  TrimVector x;
  x << 1.0, 5.0, 1.5, 1.5, 0.5;
  return x;
}

TrimVector Root() {
  TrimVector x;
  x << 0.0, 3.0, 1.0, 1.0, 1.0;
  return x;
}

TEST(TrimSolverTest, NewtonAndBroydenFindTheTextbookRoot) {
  for (TrimJacobian jac : {TrimJacobian::kNewton, TrimJacobian::kBroyden}) {
    const Textbook eq;
    const TrimResult t = SolveTrim(eq, Start(), {.tolerance = 1e-12, .jacobian = jac});
    ASSERT_TRUE(t.converged()) << t.message;
    EXPECT_LT((t.x() - Root()).cwiseAbs().maxCoeff(), 1e-11) << t.x().transpose();
    EXPECT_EQ(t.residual_evaluations + 10 * t.jacobian_evaluations, eq.calls);
  }
}

// Broyden's updates save Jacobians (10 residuals each here), hence residuals overall.
TEST(TrimSolverTest, BroydenNeedsFewerEvaluationsThanNewton) {
  const Textbook newton_eq, broyden_eq;
  const TrimResult n = SolveTrim(newton_eq, Start(), {.tolerance = 1e-12});
  const TrimResult b =
      SolveTrim(broyden_eq, Start(), {.tolerance = 1e-12, .jacobian = TrimJacobian::kBroyden});
  ASSERT_TRUE(n.converged() && b.converged());
  RecordProperty("newton_residuals", newton_eq.calls);
  RecordProperty("broyden_residuals", broyden_eq.calls);
  RecordProperty("newton_steps", n.iterations);
  RecordProperty("broyden_steps", b.iterations);
  RecordProperty("broyden_jacobians", b.jacobian_evaluations);
  EXPECT_EQ(n.jacobian_evaluations, n.iterations);  // one per Newton step
  EXPECT_LT(b.jacobian_evaluations, n.jacobian_evaluations);
  EXPECT_LT(broyden_eq.calls, newton_eq.calls)
      << "Broyden " << b.iterations << " steps, " << b.jacobian_evaluations << " Jacobians";
  EXPECT_NE(b.message.find("(Broyden, "), std::string::npos) << b.message;
}

// The solver hands JacobianAt the residual it already has at x (for forward differences):
// equations that difference forward from it converge as central ones do, with 5 instead
// of 10 residuals per Jacobian.
TEST(TrimSolverTest, JacobianAtGetsTheResidualAtX) {
  class Forward : public Textbook {
   public:
    TrimMatrix JacobianAt(const TrimVector& x, const TrimVector& r) const override {
      EXPECT_EQ(r, Residual(x));
      --calls;  // the check's own call
      TrimMatrix j;
      for (int c = 0; c < kTrimSize; ++c) {
        TrimVector xp = x;
        xp(c) += 1e-7;
        j.col(c) = (Residual(xp) - r) / 1e-7;
      }
      return j;
    }
  };
  for (TrimJacobian jac : {TrimJacobian::kNewton, TrimJacobian::kBroyden}) {
    const Forward eq;
    const TrimResult t = SolveTrim(eq, Start(), {.tolerance = 1e-12, .jacobian = jac});
    ASSERT_TRUE(t.converged()) << t.message;
    EXPECT_LT((t.x() - Root()).cwiseAbs().maxCoeff(), 1e-11) << t.x().transpose();
    EXPECT_EQ(t.residual_evaluations + 5 * t.jacobian_evaluations, eq.calls);
  }
}

// A linear system: Newton and Broyden take the exact step at once.
TEST(TrimSolverTest, LinearSystemInOneStep) {
  class Linear : public TrimEquations {
   public:
    TrimVector Residual(const TrimVector& x) const override {
      TrimMatrix a = TrimMatrix::Identity() * 3.0;
      a(0, 4) = 1.0;
      a(2, 1) = -2.0;
      return a * x - TrimVector::Ones();
    }
  };
  const TrimResult t =
      SolveTrim(Linear{}, TrimVector::Zero(), {.jacobian = TrimJacobian::kBroyden});
  ASSERT_TRUE(t.converged()) << t.message;
  EXPECT_EQ(t.iterations, 1);
  EXPECT_EQ(t.jacobian_evaluations, 1);
}

// Evaluations that fail (non-finite residual) everywhere but at the start: the search
// stops after kTrimMaxFailedEvaluations of them instead of halving the step 30 times.
TEST(TrimSolverTest, FailedEvaluationsStopTheSearchQuickly) {
  class FailsAwayFromTheStart : public TrimEquations {
   public:
    TrimVector Residual(const TrimVector& x) const override {
      ++calls;
      // Fails beyond 1e-3 of the start x = 0; the Jacobian's steps (1e-6) stay inside.
      if (x.cwiseAbs().maxCoeff() > 1e-3)
        return TrimVector::Constant(std::numeric_limits<double>::quiet_NaN());
      return x - TrimVector::Ones();
    }
    mutable int calls = 0;
  };
  for (TrimJacobian jac : {TrimJacobian::kNewton, TrimJacobian::kBroyden}) {
    const FailsAwayFromTheStart eq;
    const TrimResult t = SolveTrim(eq, TrimVector::Zero(), {.jacobian = jac});
    EXPECT_EQ(t.termination, Termination::kNotConverged);
    EXPECT_EQ(t.reason, TerminationReason::kStalled);
    EXPECT_EQ(t.iterations, 0);
    // The start, one Jacobian, and the failed steps 1, 1/2, 1/4.
    EXPECT_EQ(eq.calls, 1 + 10 + kTrimMaxFailedEvaluations);
    EXPECT_NE(t.message.find("the evaluations failed down to step 0.25"), std::string::npos)
        << t.message;
  }
}

}  // namespace
}  // namespace rotoraero
