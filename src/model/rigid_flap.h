// The rigid flapping blade in forward flight [Johnson, Helicopter Theory (1980),
// Sec. 5.2 and 12.1]: a rigid blade hinged at the rotor centre (flap frequency p per
// rev accounts for hinge offset and spring), quasi-steady strip theory, uniform
// inflow, no reverse-flow correction, flap moment M_F = (gamma/2) int_0^1
// r (u_T^2 theta - u_P u_T) dr with u_T = r + mu sin psi, u_P = lambda + r beta' +
// mu beta cos psi:
//
//   beta'' + (gamma/8)(1 + (4/3) mu sin psi) beta'
//          + [p^2 + (gamma/8)((4/3) mu cos psi + mu^2 sin 2 psi)] beta = forcing(psi),
//   forcing = (gamma/8) [ theta(psi) (1 + (8/3) mu sin psi + 2 mu^2 sin^2 psi)
//                       + theta_tw (4/5 + 2 mu sin psi + (4/3) mu^2 sin^2 psi)
//                       - lambda (4/3 + 2 mu sin psi) ],
//   theta(psi) = theta0 + theta1c cos psi + theta1s sin psi (root pitch, linear twist
//   theta_tw r). q = [beta, beta'].
//
// Exact checks: in hover the exponents are -gamma/16 +- i sqrt(p^2 - (gamma/16)^2);
// for any mu, det Phi(2 pi) = exp(-gamma pi / 4) (Liouville: tr B = -(gamma/8)(1 +
// (4/3) mu sin psi)).
#pragma once

#include "system/periodic_system.h"

namespace rotoraero {

struct RigidFlapParameters {
  double lock_number = 5.5;     // gamma, >= 0 (0: vacuum, beta'' + p^2 beta = 0)
  double flap_frequency = 1.0;  // p, per rev, > 0
  double mu = 0.0;              // advance ratio, >= 0
  double theta0 = 0.0;          // collective pitch, rad
  double theta1c = 0.0;         // lateral cyclic (cos psi), rad
  double theta1s = 0.0;         // longitudinal cyclic (sin psi), rad
  double twist = 0.0;           // linear twist theta_tw (pitch at the tip minus root), rad
  double inflow = 0.0;          // lambda, positive down through the disk
};

// The controls and inflow of a rigid-flap analysis (the trim sets them).
struct RigidFlapControls {
  double theta0 = 0.0;
  double theta1c = 0.0;
  double theta1s = 0.0;
  double twist = 0.0;
  double inflow = 0.0;
};

class RigidFlap : public PeriodicSystemWithJacobians {
 public:
  explicit RigidFlap(const RigidFlapParameters& parameters);

  int size() const override { return 2; }
  // One mode "flap1" (type "flap") of frequency p.
  ModeReference Modes() const override;

  // Coefficients of beta'' + damping(psi) beta' + stiffness(psi) beta = forcing(psi).
  double Damping(double psi) const;
  double Stiffness(double psi) const;
  double Forcing(double psi) const;
  const RigidFlapParameters& parameters() const { return p_; }

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override;

 private:
  RigidFlapParameters p_;
};

}  // namespace rotoraero
