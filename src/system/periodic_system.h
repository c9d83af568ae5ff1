// The model-solver contract: the only view the solvers (solve/) have of a model,
// Celi & Friedmann (1988) Eq. (1),
//   q' = F(q, q'; psi),   F periodic in psi with period 2 pi,
// its value and its Jacobians dF/dq and dF/dq' (Eqs. 4-5, 18-19). A model that is
// explicit in q' returns dF/dq' = 0.
//
// Non-virtual interface (as Drake's System): the solvers call Evaluate, which checks the
// sizes and dispatches to the model's protected DoEvaluate (value) or
// DoEvaluateJacobians (value and Jacobians). A model that implements only DoEvaluate gets
// its Jacobians by central differences (system/finite_difference.h); a model with
// analytic or AD Jacobians derives from PeriodicSystemWithJacobians, overrides
// DoEvaluateJacobians only and is checked against the differences with
// system/jacobian_check.h (docs/architecture.md).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace rotoraero {

// What the mode identification needs from a model: each of the m "displacement"
// components q[0..m) (q = [y, y']) maps onto labelled reference modes through
// `projection` (rows: reference modes, columns: the m displacement components);
// in modal coordinates it is the identity.
struct ModeReference {
  std::vector<std::string> labels;  // "flap1", "lag1", "torsion1", ...
  std::vector<std::string> types;   // "flap", "lag", "torsion"
  std::vector<double> frequencies;  // rotating natural frequency, per rev
  Eigen::MatrixXd projection;
  // Where the label continuation starts (solve/mode_continuation.h): an n x n system
  // matrix whose eigenvectors are the clean labelled modes (the vacuum structure about
  // the undeflected blade). Empty: built from `frequencies` when the projection is
  // square and invertible (modal coordinates).
  Eigen::MatrixXd start;
  // Shapes of the reference modes in the displacement components (m x rows), y ~ shapes a:
  // the share |shapes P y|^2 / |y|^2 tells whether y lies in the labelled subspace. Empty:
  // the projection is square and every y does.
  Eigen::MatrixXd shapes;
};

class PeriodicSystem {
 public:
  virtual ~PeriodicSystem() = default;

  // n, the size of q.
  virtual int size() const = 0;

  // F(q, q'; psi) (n) and, where non-null, dF/dq and dF/dq' (n x n); any of the three
  // may be null. Throws UsageError (core/error.h) unless q and q' have size n, and
  // std::logic_error if the model returns outputs of the wrong size.
  void Evaluate(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                Eigen::VectorXd* F, Eigen::MatrixXd* dFdq, Eigen::MatrixXd* dFdqdot) const;

  // Labels of the modes, for the Floquet mode identification. Default: none.
  virtual ModeReference Modes() const { return {}; }

  // Switching functions s(psi, q, q'), as CVODE's root functions: along a smooth q(psi),
  // F and its Jacobians are smooth in psi except where some s_i changes sign (there they
  // may jump). The tabulated linearization removes those jumps from its interpolation
  // and the propagators end intervals there (docs/solvers.md Eq. P6). Default: none.
  virtual int num_switches() const { return 0; }
  // s (num_switches()) at (psi, q, q'); throws UsageError as Evaluate.
  void Switches(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                Eigen::VectorXd* s) const;

 protected:
  // F(q, q'; psi) into *F (non-null); q and q' have size n.
  virtual void DoEvaluate(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                          Eigen::VectorXd* F) const = 0;
  // F (may be null) and the Jacobians (at least one non-null; a null one is not wanted).
  // Default: DoEvaluate for F, central differences of DoEvaluate for the Jacobians.
  virtual void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qdot, Eigen::VectorXd* F,
                                   Eigen::MatrixXd* dFdq, Eigen::MatrixXd* dFdqdot) const;
  // s into *s (size num_switches()); called only if num_switches() > 0.
  virtual void DoSwitches(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                          Eigen::VectorXd* s) const;
};

// A model with analytic or AD Jacobians: its DoEvaluateJacobians, called with both
// Jacobians null, also gives the value alone.
class PeriodicSystemWithJacobians : public PeriodicSystem {
 protected:
  void DoEvaluate(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                  Eigen::VectorXd* F) const final {
    DoEvaluateJacobians(psi, q, qdot, F, nullptr, nullptr);
  }
  void DoEvaluateJacobians(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                           Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                           Eigen::MatrixXd* dFdqdot) const override = 0;
};

}  // namespace rotoraero
