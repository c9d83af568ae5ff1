// The elastic blade as the solvers see it: Celi & Friedmann (1988) Eq. (1),
// q' = F(q, q'; psi), q = [y, y'], in modal coordinates (rotating coupled or uncoupled
// modes at the collective pitch) or in full nodal coordinates. With R(y, y', y''; psi)
// the Galerkin residual (model/blade_operator.h) and M0 = dR/dy'' about y = 0:
//   F = [ y' ;  y'' - M0^{-1} R(y, y', y'') ],
// which is the paper's L q + N + Z + A with the q' dependence of N and A kept.
// Jacobians by forward-mode AD (exact) or by the paper's forward differences
// (Eqs. 20-21, step h).
#pragma once

#include <memory>

#include <Eigen/Core>

#include "aero/factory.h"
#include "blade/blade.h"
#include "fem/modes.h"
#include "fem/structure.h"
#include "model/blade_operator.h"
#include "system/periodic_system.h"

namespace rotoraero {

enum class JacobianMethod { kAutomatic, kFiniteDifference };

struct BladeSystemOptions {
  JacobianMethod jacobian = JacobianMethod::kAutomatic;
  double fd_step = 1e-6;  // h of Celi & Friedmann Eqs. (20)-(21)
  OperatorTerms terms;
};

class BladeSystem : public PeriodicSystemWithJacobians {
 public:
  // `basis`: nodal dofs = basis * y (num_dofs x n).
  BladeSystem(BladeOperator op, const OperatingPoint& point, Eigen::MatrixXd basis,
              ModeReference modes, const BladeSystemOptions& options);

  int size() const override { return 2 * n_; }
  int num_coordinates() const { return n_; }
  ModeReference Modes() const override { return modes_; }
  // u_T at every station with air (BladeOperator::TangentialVelocities), none without.
  int num_switches() const override;

  // R(y, y', y''; psi) and, if non-null, dR/dy, dR/dy', dR/dy''.
  void Residual(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                const Eigen::VectorXd& ydd, Eigen::VectorXd* R, Eigen::MatrixXd* Ry,
                Eigen::MatrixXd* Ryd, Eigen::MatrixXd* Rydd) const;

  // Dynamic inflow (model/dynamic_inflow.h): R and the blade's disc loads D = [T, M_c, M_s]
  // (BladeOperator::Coefficients) with the inflow perturbation d = [d0, dc, ds] and, if J
  // is non-null, their Jacobian, (n + 3) x (3n + 3), rows [R; D], columns [y, y', y'', d]:
  // by AD, or by the paper's forward differences (options().jacobian).
  void InflowResidual(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                      const Eigen::VectorXd& ydd, const Eigen::Vector3d& d, Eigen::VectorXd* R,
                      Eigen::Vector3d* D, Eigen::MatrixXd* J) const;

  const Eigen::MatrixXd& basis() const { return basis_; }
  const Eigen::MatrixXd& mass() const { return m0_; }
  const Eigen::MatrixXd& mass_inverse() const { return m0_inv_; }
  const BladeSystemOptions& options() const { return options_; }
  const BladeOperator& blade_operator() const { return op_; }
  const OperatingPoint& operating_point() const { return point_; }
  void set_operating_point(const OperatingPoint& p) { point_ = p; }

  // Field f at station g of the displacement y (for output).
  double FieldAt(Field f, int g, const Eigen::VectorXd& y) const;
  // Section fields at every station as jets, from y, y', y''.
  template <class T>
  void FieldJets(const Eigen::VectorXd& y, const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                 std::vector<std::array<Jet<T>, kNumFields>>* jets) const;

 protected:
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override;
  void DoSwitches(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                  Eigen::VectorXd* s) const override;

 private:
  void ResidualValue(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                     const Eigen::VectorXd& ydd, Eigen::VectorXd* R) const;
  void ResidualJacobianAd(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                          const Eigen::VectorXd& ydd, const OperatorTerms& terms,
                          Eigen::MatrixXd* J, Eigen::VectorXd* R = nullptr) const;
  void InflowResidualValue(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                           const Eigen::VectorXd& ydd, const Eigen::Vector3d& d, Eigen::VectorXd* R,
                           Eigen::Vector3d* D) const;

  BladeOperator op_;
  OperatingPoint point_;
  Eigen::MatrixXd basis_;
  ModeReference modes_;
  BladeSystemOptions options_;
  int n_;
  int ns_;
  Eigen::MatrixXd s_;  // (ns*8) x n: row g*8+f is field f at station g
  Eigen::MatrixXd g_;  // n x (ns*8): Q = g_ * c
  Eigen::MatrixXd m0_;
  Eigen::MatrixXd m0_inv_;
};

enum class Basis { kCoupled, kUncoupled };
enum class Coordinates { kModal, kNodal };

// The coordinates of the blade system ([solution] basis, modes, modes_per_dof,
// coordinates of a case).
struct BasisOptions {
  Basis basis = Basis::kCoupled;
  // Coupled basis: number of rotating coupled modes. 12 (not the paper's 6) so the least
  // damped exponents are converged: the basis convergence study in docs/user-guide.md.
  int modes = 12;
  int modes_per_dof = 2;  // uncoupled basis: modes per degree of freedom (flap, lag, torsion)
  Coordinates coordinates = Coordinates::kModal;
};

// The basis and mode labels: coupled or uncoupled rotating modes computed at root pitch
// `theta0` (the paper: the collective), or the identity (nodal), with the mode reference
// used to label Floquet exponents.
struct BasisChoice {
  Eigen::MatrixXd basis;
  ModeReference modes;
  std::vector<Mode> chosen;  // the modes of the basis, increasing frequency
};
BasisChoice ChooseBasis(const Structure& s, const BasisOptions& o, double theta0);

// The blade system at an operating point: the section model of `aero` (aero/factory.h)
// with the airfoil constants and the air (Lock number) of `rotor`, no air for a zero Lock
// number, the basis of ChooseBasis at the point's collective; `chosen`, if given,
// receives the basis's modes.
std::unique_ptr<BladeSystem> MakeBladeSystem(const Structure& s, const RotorProperties& rotor,
                                             const AeroOptions& aero, const BasisOptions& basis,
                                             const OperatingPoint& point,
                                             const BladeSystemOptions& options,
                                             std::vector<Mode>* chosen = nullptr);

}  // namespace rotoraero
