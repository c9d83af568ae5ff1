// The implicit operator of the elastic blade: the Galerkin residual
//   R(y, y', y''; psi) = -(virtual work coefficients of structure, inertia, aerodynamics)
// evaluated numerically at the spanwise Gauss stations from the deformed blade's
// kinematics (Celi & Friedmann 1988, "implicit" formulation, extended to structure and
// inertia as the paper suggests). The equations of motion are R = 0; about the
// undeformed blade R linearizes to M y'' + C y' + K y - Z (fem/linear_operator.h).
//
// Kinematics (docs/theory.md, "Blade kinematics"): moderate deflections of an
// inextensional Bernoulli-Euler beam (Hodges & Dowell 1974); the section frame is the
// rotation R = Rz(v') Ry(-w') Rx(theta + phi) of the undeformed one; the elastic axis
// point is (x + u, v, w) with foreshortening u = -1/2 int_0^x (v'^2 + w'^2); the hub
// frame rotates at Omega = 1 about Z, the blade is preconed and offset from the axis.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "aero/section_model.h"
#include "core/autodiff.h"
#include "fem/mesh.h"
#include "model/jet.h"

namespace rotoraero {

// The local inputs of one station's terms (BladeOperator::CoefficientJacobian): the jets
// of v, w, v', w', phi (value, rate, second rate), the values of v'', w'', phi', the jet of
// the foreshortening u and the three inflow states.
inline constexpr int kNumLocalInputs = 24;

// Elastic twist rate of the section frame R = Rz(v') Ry(-w') Rx(theta + phi):
// e_eta' . e_zeta - theta_tw' = phi' + v'' sin w' (docs/theory.md Eq. (S3)).
template <class T>
T ElasticTwistRate(const T& phi1, const T& v2, const T& w1) {
  using std::sin;
  return phi1 + v2 * sin(w1);
}

// Pitch controls and flight condition at which the operator is evaluated.
struct OperatingPoint {
  double theta0 = 0.0, theta1c = 0.0, theta1s = 0.0;  // radians
  double mu = 0.0;                                    // advance ratio
  double lambda = 0.0;  // total inflow ratio through the disc (positive down), its mean
  // First-harmonic variation of the inflow over the disc (docs/theory.md Eq. (I1)):
  // lambda(r, psi) = lambda + r (lambda_c cos psi + lambda_s sin psi), r the radius of the
  // undeformed section in the hub plane. Zero for uniform inflow.
  double lambda_c = 0.0, lambda_s = 0.0;
};

// Terms of the residual, for profiling (Celi & Friedmann Fig. 2) and tests.
struct OperatorTerms {
  bool inertia = true;
  bool elastic = true;
  bool aerodynamic = true;
};

// A section's state for output (hub loads, model/hub_loads.h): in hub (rotating) axes,
// the elastic-axis position (root offset included) and the deformed section frame as
// jets in psi, and the aerodynamic loads on the section (section frame, SectionLoads).
struct SectionState {
  std::array<Jet<double>, 3> position, e_xi, e_eta, e_zeta;
  SectionLoads<double> aero;  // zero without air
};

class BladeOperator {
 public:
  // `aero` may be null (no air). air_density = rho R^2 / m0.
  BladeOperator(const Mesh& mesh, std::shared_ptr<const SectionModel> aero, double air_density);

  const Mesh& mesh() const { return mesh_; }

  // Virtual-work coefficients c[g][f] at every station g for field f such that the
  // generalized force is Q_j = sum_g w_g sum_f c[g][f] S_f(g, j); the residual is -Q.
  // `fields[g][f]` are the jets of field f at station g.
  // Dynamic inflow (docs/theory.md Eqs. (I5)-(I8)): `inflow`, if non-null, is a perturbation
  // [d0, dc, ds] of the inflow, added as d0 + r (dc cos psi + ds sin psi) to that of `op`;
  // `disc_loads`, if non-null, receives the blade's disc loads [T, M_c, M_s]: the sum over
  // the stations of w_g F_z, w_g r F_z cos psi and w_g r F_z sin psi, F_z the aerodynamic
  // section force along the shaft (operator units; zero without air).
  template <class T>
  void Coefficients(double psi, const OperatingPoint& op,
                    const std::vector<std::array<Jet<T>, kNumFields>>& fields,
                    std::vector<std::array<T, kNumFields>>* coeffs, const OperatorTerms& terms = {},
                    const std::array<T, 3>* inflow = nullptr,
                    std::array<T, 3>* disc_loads = nullptr) const;

  // The coefficients of Coefficients (`coeffs`, and `disc_loads` if non-null) and the
  // Jacobians, with respect to z = [y, y', y''] (and the inflow states d, appended, when
  // `inflow` is non-null), of the generalized forces Q = sum_g w_g S_g^T c_g (`dforces`,
  // n x nz) and of the disc loads (`ddisc`, 3 x nz, if `disc_loads` is non-null), where
  // S_g, the rows g * kNumFields .. of `s`, maps y to the fields at station g (and y', y''
  // to their rates); `fields` are the jets of those fields. Each station's terms depend only
  // on kNumLocalInputs local inputs (its fields' jets, its foreshortening's jet, the inflow
  // states): they are differentiated in those inputs (forward AD in the jets of v', w', phi
  // and the air velocity, two passes; the others in closed form), and the chain rule
  // through S_g, the foreshortening (an inboard integral) and the tension (an outboard
  // integral) gives the Jacobians.
  void CoefficientJacobian(double psi, const OperatingPoint& op,
                           const std::vector<std::array<Jet<double>, kNumFields>>& fields,
                           const Eigen::MatrixXd& s, const OperatorTerms& terms,
                           const std::array<double, 3>* inflow,
                           std::vector<std::array<double, kNumFields>>* coeffs,
                           Eigen::MatrixXd* dforces, std::array<double, 3>* disc_loads = nullptr,
                           Eigen::MatrixXd* ddisc = nullptr) const;

  // Section aerodynamic kinematics at station g (for output and tests); `inflow` as in
  // Coefficients.
  template <class T>
  SectionKinematics<T> AeroKinematics(double psi, const OperatingPoint& op, int g,
                                      const std::array<Jet<T>, kNumFields>& f, const Jet<T>& u,
                                      const std::array<T, 3>* inflow = nullptr) const;

  // The state of every station for the fields `fields` (BladeSystem::FieldJets).
  std::vector<SectionState> SectionStates(
      double psi, const OperatingPoint& op,
      const std::vector<std::array<Jet<double>, kNumFields>>& fields) const;

  // u_T at every station (SectionKinematics, no inflow states): where one changes sign
  // the section enters or leaves reversed flow and its loads jump (docs/theory.md
  // Eq. (A15r)); the blade's switching functions (system/periodic_system.h).
  std::vector<double> TangentialVelocities(
      double psi, const OperatingPoint& op,
      const std::vector<std::array<Jet<double>, kNumFields>>& fields) const;

  double air_density() const { return air_density_; }
  const SectionModel* aero() const { return aero_.get(); }

 private:
  Mesh mesh_;
  std::shared_ptr<const SectionModel> aero_;
  double air_density_;
};

}  // namespace rotoraero
