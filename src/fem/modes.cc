#include "fem/modes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "core/error.h"

namespace rotoraero {

namespace {

constexpr const char* kIllConditionedKey = "blade";
constexpr const char* kIllConditionedHint =
    "the blade's properties are too ill-conditioned for double precision; bring the "
    "stiffness, mass and inertia (blade.EI_flap, EI_lag, GJ, mass, km1, km2) and the element "
    "lengths (blade.nodes) closer together";

const char* TypeName(DofType t) {
  switch (t) {
    case DofType::kFlap:
      return "flap";
    case DofType::kLag:
      return "lag";
    default:
      return "torsion";
  }
}

std::vector<Mode> Solve(const Mesh& mesh, const LinearOperators& ops,
                        const std::vector<int>& dofs) {
  const int n = static_cast<int>(dofs.size());
  Eigen::MatrixXd k(n, n), m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      k(i, j) = ops.stiffness(dofs[i], dofs[j]);
      m(i, j) = ops.mass(dofs[i], dofs[j]);
    }
  // Symmetrize against round-off before the symmetric solver.
  k = 0.5 * (k + k.transpose()).eval();
  m = 0.5 * (m + m.transpose()).eval();
  SymmetricDefiniteSolver es = SolveSymmetricDefinite(k, m, true, kIllConditionedKey);
  const double largest = n > 0 ? es.eigenvalues().cwiseAbs().maxCoeff() : 0.0;
  if (n > 0 && es.eigenvalues()(0) < -kNegativeOmegaSqTolerance) {
    throw InputError("", kIllConditionedKey,
                     fmt::format("the structural eigenproblem gives omega^2 = {:.4g} < 0 (largest "
                                 "|omega^2| {:.4g}): {}",
                                 es.eigenvalues()(0), largest, kIllConditionedHint));
  }
  std::vector<Mode> out;
  for (int i = 0; i < n; ++i) {
    Mode mode;
    mode.omega_sq = es.eigenvalues()(i);
    mode.frequency = std::copysign(std::sqrt(std::abs(mode.omega_sq)), mode.omega_sq);
    mode.shape = Eigen::VectorXd::Zero(mesh.num_dofs());
    for (int j = 0; j < n; ++j) mode.shape(dofs[j]) = es.eigenvectors()(j, i);
    // Sign convention: the largest tip component positive.
    Eigen::Index imax;
    mode.shape.cwiseAbs().maxCoeff(&imax);
    if (mode.shape(imax) < 0) mode.shape = -mode.shape;
    Classify(mesh, ops.stiffness, &mode);
    out.push_back(std::move(mode));
  }
  return out;
}

}  // namespace

SymmetricDefiniteSolver SolveSymmetricDefinite(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m,
                                               bool vectors, const std::string& key) {
  if (!k.allFinite() || !m.allFinite()) {
    throw InputError(
        "", key, std::string("the stiffness or mass matrix is not finite: ") + kIllConditionedHint);
  }
  SymmetricDefiniteSolver es;
  es.compute(k, m, vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  if (es.info() != Eigen::Success) {
    throw InputError("", key,
                     std::string("the mass matrix is not positive definite in double "
                                 "precision (the eigenproblem failed): ") +
                         kIllConditionedHint);
  }
  if (!es.eigenvalues().allFinite() || (vectors && !es.eigenvectors().allFinite())) {
    throw InputError(
        "", key, std::string("the eigenproblem gave non-finite values: ") + kIllConditionedHint);
  }
  return es;
}

void Classify(const Mesh& mesh, const Eigen::MatrixXd& stiffness, Mode* mode) {
  double e[3] = {0, 0, 0};
  const int nd = mesh.num_dofs();
  for (int t = 0; t < 3; ++t) {
    Eigen::VectorXd part = Eigen::VectorXd::Zero(nd);
    for (int i = 0; i < nd; ++i)
      if (static_cast<int>(mesh.dof_type(i)) == t) part(i) = mode->shape(i);
    e[t] = std::max(0.0, part.dot(stiffness * part));
  }
  double sum = e[0] + e[1] + e[2];
  mode->energy_flap = e[0] / sum;
  mode->energy_lag = e[1] / sum;
  mode->energy_torsion = e[2] / sum;
  int best = int(std::max_element(e, e + 3) - e);
  mode->type = TypeName(static_cast<DofType>(best));
}

void NumberLabels(std::vector<Mode>* modes) {
  std::map<std::string, int> count;
  for (Mode& m : *modes) m.label = m.type + std::to_string(++count[m.type]);
}

ModeSet ComputeModes(const Mesh& mesh, const ModesOptions& options) {
  ModeSet set;
  set.operators = AssembleLinearOperators(mesh, options.theta);
  const int nd = mesh.num_dofs();
  if (!options.uncoupled) {
    std::vector<int> all(nd);
    for (int i = 0; i < nd; ++i) all[i] = i;
    set.modes = Solve(mesh, set.operators, all);
  } else {
    for (DofType t : {DofType::kFlap, DofType::kLag, DofType::kTorsion}) {
      std::vector<int> dofs;
      for (int i = 0; i < nd; ++i)
        if (mesh.dof_type(i) == t) dofs.push_back(i);
      auto part = Solve(mesh, set.operators, dofs);
      for (Mode& m : part) m.type = TypeName(t);  // by construction, whatever the energy
      set.modes.insert(set.modes.end(), part.begin(), part.end());
    }
    std::stable_sort(set.modes.begin(), set.modes.end(),
                     [](const Mode& a, const Mode& b) { return a.omega_sq < b.omega_sq; });
  }
  NumberLabels(&set.modes);
  return set;
}

std::vector<Mode> ModesOfType(const ModeSet& set, const std::string& type, int n) {
  std::vector<Mode> out;
  for (const Mode& m : set.modes)
    if (m.type == type && static_cast<int>(out.size()) < n) out.push_back(m);
  return out;
}

}  // namespace rotoraero
