// Pitt & Peters (1981) dynamic inflow coupled to the elastic blade (docs/theory.md,
// "Inflow models", Eqs. (I5)-(I9)). The state is q = [y, y', d]: the blade's q of
// model/blade_system.h and three inflow perturbation states d = [d0, dc, ds] about the
// trim's inflow, the inflow at the disc point (r, psi) being that of the operating point
// plus d0 + r (dc cos psi + ds sin psi). The states obey
//   M d' + L^-1 d = C(y, y', y'', d; psi) - C_ref(psi)                       Eq. (I8)
// with M, L the Pitt-Peters matrices at the trim (aero/inflow.h) and C = [C_T, C_c, C_s]
// the disc load coefficients of the blade times the number of blades: the single-blade
// approximation (Eq. (I7)). C_ref(psi) is C along the trimmed uniform-inflow periodic
// response, so that d is a perturbation of the trim: d = 0 on the trimmed response, and
// the states enter the Floquet linearization only.
// Jacobians exact: the blade's AD Jacobian extended by the inflow columns and load rows
// (BladeSystem::InflowResidual).
#pragma once

#include <Eigen/Core>

#include "model/blade_system.h"
#include "model/hub_loads.h"
#include "system/periodic_system.h"

namespace rotoraero {

struct DynamicInflowParameters {
  int blades = 1;
  Eigen::Matrix3d apparent_mass = Eigen::Matrix3d::Identity();  // M
  Eigen::Matrix3d static_gain = Eigen::Matrix3d::Identity();    // L
  // C_ref at psi_k = 2 pi k / K, K odd (columns); one column: constant.
  Eigen::Matrix3Xd reference_samples = Eigen::Matrix3Xd::Zero(3, 1);
  // C_ref(psi), the trigonometric interpolant of the samples.
  Eigen::Vector3d ReferenceLoads(double psi) const;
};

// M and the perturbation gain L of Pitt & Peters at advance ratio mu, total inflow lambda
// and induced inflow lambda_i (aero/inflow.h), with the reference load samples
// `reference` (DiscLoadSamples).
DynamicInflowParameters PittPetersParameters(int blades, double mu, double lambda, double lambda_i,
                                             const Eigen::Matrix3Xd& reference);

class DynamicInflowSystem : public PeriodicSystemWithJacobians {
 public:
  // `blade` must outlive the system and have air. `modes`: the mode reference of the
  // coupled state (the blade's, its continuation start extended to 2n + 3).
  DynamicInflowSystem(const BladeSystem& blade, const DynamicInflowParameters& p,
                      ModeReference modes);

  int size() const override { return 2 * n_ + 3; }
  ModeReference Modes() const override { return modes_; }
  const BladeSystem& blade() const { return blade_; }
  const DynamicInflowParameters& parameters() const { return p_; }

  // C = N_b [T, M_c, M_s] / (pi rho R^2 / m0) of the coupled state (Eq. (I7)).
  Eigen::Vector3d LoadCoefficients(double psi, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qdot) const;

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override;

 private:
  const BladeSystem& blade_;
  DynamicInflowParameters p_;
  ModeReference modes_;
  int n_;
  double load_scale_;         // N_b / (pi rho R^2 / m0)
  Eigen::Matrix3d m_inv_;     // M^-1
  Eigen::Matrix3d gain_inv_;  // L^-1
};

// The disc load coefficients C (Eq. (I7)) of the blade alone (d = 0) along the periodic
// response `response` of `blade`, N_b blades, at psi_k = 2 pi k / samples (`samples` odd).
Eigen::Matrix3Xd DiscLoadSamples(const BladeSystem& blade, int blades,
                                 const PeriodicResponse& response, int samples = 63);

}  // namespace rotoraero
