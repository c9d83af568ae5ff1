// Test problems: textbook periodic systems with known answers, for testing and
// benchmarking the generic solvers (solve/); a test-only library (rotoraero::problems),
// not shipped. Each is a PeriodicSystem q' = F(q, q'; psi) with period 2 pi and
// q = [y, y'].
#pragma once

#include <Eigen/Core>

#include "system/periodic_system.h"

namespace rotoraero {

// Mathieu's equation x_tt + (a - 2 q cos 2t) x = 0 (period pi in t), written in
// psi = 2t so that the period is 2 pi:  x'' = -(a - 2 q cos psi) x / 4.
// Exponents in psi are half those in t. Boundaries of stability are the
// characteristic numbers a_r(q), b_r(q) [Abramowitz & Stegun, Table 20.1]: there
// tr Phi(2 pi) = +2 (a_0, b_2, a_2, ...: period pi in t) or -2 (b_1, a_1, ...: period
// 2 pi in t).
class MathieuSystem : public PeriodicSystemWithJacobians {
 public:
  MathieuSystem(double a, double q) : a_(a), q_(q) {}
  int size() const override { return 2; }
  // Stiffness -dF_2/dx = (a - 2 q cos psi) / 4.
  double Stiffness(double psi) const;

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override;

 private:
  double a_;
  double q_;
};

// q' = A q + c, constant coefficients: the Floquet exponents are the eigenvalues of A
// (imaginary parts mod 1), and the periodic solution is the constant q = -A^{-1} c.
// Modes: for A = [0 I; -K -C] (n = 2m), one reference mode per coordinate with the
// frequency sqrt(K_ii), labels "mode1", "mode2", ...
class ConstantCoefficientSystem : public PeriodicSystemWithJacobians {
 public:
  explicit ConstantCoefficientSystem(Eigen::MatrixXd A, Eigen::VectorXd c = Eigen::VectorXd());
  int size() const override { return static_cast<int>(A_.rows()); }
  ModeReference Modes() const override;

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override;

 private:
  Eigen::MatrixXd A_;
  Eigen::VectorXd c_;
};

// A manufactured nonlinear periodic system with an exact periodic solution:
//   (1 + alpha) x'' + c x' + k(psi) x + eps x^3 = g(psi),  k(psi) = k0 + k1 cos 2 psi,
// with g chosen so that x = a cos psi + b sin psi solves it exactly. The alpha x''
// term is kept implicit, F_2 = g - c x' - k x - eps x^3 - alpha q'_2, so that
// dF/dq' = [0 0; 0 -alpha] exercises [I - dF/dq']^{-1} of Celi & Friedmann Eqs. (7)-(8).
struct DuffingParameters {
  double alpha = 0.5;
  double c = 0.3;
  double k0 = 2.0;
  double k1 = 0.4;
  double eps = 0.8;
  double a = 0.7;  // exact solution x = a cos psi + b sin psi
  double b = -0.4;
};

class ManufacturedDuffing : public PeriodicSystemWithJacobians {
 public:
  explicit ManufacturedDuffing(const DuffingParameters& p = {}) : p_(p) {}
  int size() const override { return 2; }
  ModeReference Modes() const override;
  // [x, x'] of the exact periodic solution.
  Eigen::VectorXd Exact(double psi) const;
  const DuffingParameters& parameters() const { return p_; }

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override;

 private:
  double Forcing(double psi) const;
  DuffingParameters p_;
};

// m coupled oscillators with periodic stiffness and damping (n = 2m states):
//   y'' + (C0 + C1 sin psi) y' + (K0 + K1 cos psi + K2 sin 2 psi) y = 0,
// K0 = diag(w_i^2) with w_i = 0.7, 1.15, 1.6, 2.3, 3.1, 4.2, 5.3, ... per rev, light
// symmetric couplings of size `coupling` (relative). A stand-in for a blade with m
// modes, for the Floquet benchmark and the mode identification tests. Modes "mode1"..
// with frequencies w_i.
class CoupledOscillators : public PeriodicSystemWithJacobians {
 public:
  explicit CoupledOscillators(int modes, double coupling = 0.05, double damping = 0.04);
  int size() const override { return 2 * m_; }
  ModeReference Modes() const override;
  // dF/dq at psi (the system is linear: F = B(psi) q).
  void Matrix(double psi, Eigen::MatrixXd* B) const;
  const Eigen::VectorXd& frequencies() const { return w_; }

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override;

 private:
  int m_;
  Eigen::VectorXd w_;
  Eigen::MatrixXd C0_, C1_, K0_, K1_, K2_;
};

}  // namespace rotoraero
