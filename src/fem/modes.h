// Rotating natural modes of the blade: the generalized symmetric eigenproblem
// K phi = omega^2 M phi of the linear operators at a root pitch (Celi & Friedmann
// compute them at the collective pitch). Coupled modes use all degrees of freedom;
// uncoupled modes solve the flap, lag and torsion diagonal blocks separately.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "fem/linear_operator.h"
#include "fem/mesh.h"

namespace rotoraero {

struct Mode {
  std::string label;  // "flap1", "lag2", "torsion1", ...
  std::string type;   // "flap", "lag", "torsion"
  double frequency;   // per rev; sqrt(|omega^2|), negative if omega^2 < 0 (round-off only:
                      // ComputeModes refuses one below -kNegativeOmegaSqTolerance)
  double omega_sq;
  // Strain-energy fractions U_type / sum(U_type) with the diagonal blocks of K (sum to 1).
  double energy_flap, energy_lag, energy_torsion;
  Eigen::VectorXd shape;  // nodal dofs, mass-normalized: shape^T M shape = 1
};

struct ModesOptions {
  bool uncoupled = false;
  double theta = 0.0;  // root pitch, radians
};

struct ModeSet {
  std::vector<Mode> modes;  // increasing frequency (uncoupled: merged and sorted)
  LinearOperators operators;
};

// Throws InputError (key "blade") when the eigenproblem fails numerically (mass matrix
// not positive definite, a non-finite result, or an omega^2 below
// -kNegativeOmegaSqTolerance): with stiffnesses >= 0 the rotating blade has no negative
// omega^2, so one is round-off of an ill-conditioned problem, and its output would not
// be frequencies.
ModeSet ComputeModes(const Mesh& mesh, const ModesOptions& options);

// Negative omega^2 (per rev^2) accepted as round-off of a zero frequency (the lag mode
// of a spinning string): 1e-6, a frequency of 1e-3i per rev.
inline constexpr double kNegativeOmegaSqTolerance = 1e-6;

using SymmetricDefiniteSolver = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>;

// K x = lambda M x with K symmetric and M symmetric positive definite (ascending
// eigenvalues). Throws InputError naming `key` if M is not positive definite or a
// matrix or result is not finite.
SymmetricDefiniteSolver SolveSymmetricDefinite(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m,
                                               bool vectors, const std::string& key);

// The n lowest modes of one type ("flap", "lag" or "torsion") of an uncoupled set.
std::vector<Mode> ModesOfType(const ModeSet& set, const std::string& type, int n);

// Energy fractions and type of a shape from the stiffness's diagonal blocks.
void Classify(const Mesh& mesh, const Eigen::MatrixXd& stiffness, Mode* mode);
// Labels type + running count per type ("flap1", "flap2", ...) in the given order.
void NumberLabels(std::vector<Mode>* modes);

}  // namespace rotoraero
