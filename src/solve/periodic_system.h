// The only view the solvers (integrators, quasilinearization, Floquet, trim of the
// textbook models) have of a model: Celi & Friedmann (1988) Eq. (1),
//   q' = F(q, q'; psi),   F periodic in psi with period 2 pi,
// its value and its Jacobians dF/dq and dF/dq' (Eqs. 4-5, 18-19). A model that is
// explicit in q' returns dF/dq' = 0.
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

  // F(q, q'; psi). `dFdq` and `dFdqdot` may be null (value only).
  virtual void Evaluate(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                        Eigen::VectorXd* F, Eigen::MatrixXd* dFdq,
                        Eigen::MatrixXd* dFdqdot) const = 0;

  // Labels of the modes, for the Floquet mode identification. Default: none.
  virtual ModeReference Modes() const { return {}; }
};

}  // namespace rotoraero
