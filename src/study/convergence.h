// Basis convergence of the Floquet exponents (`rotoraero analyze CASE --convergence`):
// the same analysis (trim, response, Floquet) with growing modal bases, the least damped
// exponent of every mode label in each, its change from the previous basis and its
// difference from the largest basis, and whether the case's own basis is converged to a
// stated tolerance (docs/user-guide.md, "Basis convergence").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/case.h"
#include "study/sweep.h"

namespace rotoraero {

// The growing bases tried for a case: coupled, solution.modes = 6 ... max(12, modes + 3);
// uncoupled, solution.modes_per_dof = 2 ... max(4, modes_per_dof + 1); both capped at what
// the mesh allows and always including the case's own basis. The axis is the key varied
// ("solution.modes" or "solution.modes_per_dof"). Throws InputError for nodal coordinates
// (there is no basis to grow).
SweepAxis ConvergenceBases(const Case& c);

struct ConvergenceRow {
  std::string label;          // mode label; "least damped" for the largest real part of all
  std::vector<double> zeta;   // per basis: real part of its least damped exponent (nan: absent)
  std::vector<double> omega;  // per basis: its frequency
  bool judged = false;        // a mode of the smallest basis: counted in the changes below
};

struct BasisConvergence {
  std::string case_name;
  double mu = 0.0;
  double tolerance = 1e-3;           // on the real parts, per rev
  SweepAxis axis;                    // the bases (values: modes or modes per dof)
  int own = -1;                      // index of the case's own basis in axis.values
  SweepResult sweep;                 // one point per basis, in axis order
  std::vector<ConvergenceRow> rows;  // "least damped" first, then the labels in natural order
  // Per basis: largest |change| of a judged real part from the previous basis, and from
  // the largest basis (nan for none or a failed analysis).
  std::vector<double> change, difference;
  // Row with the largest difference from the largest basis, per basis.
  std::vector<std::string> worst;
  // First basis from which every basis differs from the largest by less than the
  // tolerance (-1: none before the largest; the largest itself is not judged).
  int converged_from = -1;
  bool failed() const { return sweep.failed() > 0; }
  // The case's own basis is within the tolerance of the largest.
  bool own_converged() const;
  // The last step changed the real parts by less than the tolerance (the largest basis
  // itself looks converged).
  bool last_step_converged() const;
};

// Runs the analyses (in parallel, `jobs` threads, 0 all cores). `load(overrides)` gives
// the case with the overrides applied (the point's "flight.mu=...", "solution.modes=...").
BasisConvergence RunBasisConvergence(
    const std::function<Case(const std::vector<std::string>&)>& load, const Case& c, double mu,
    double tolerance, int jobs = 0);

// Fills rows, change, difference, worst and converged_from from `sweep` (one point per
// basis of `axis`, in order) and the tolerance.
void EvaluateBasisConvergence(BasisConvergence* b);

// The terminal table and its verdict lines; and the JSON document.
std::string ConvergenceTable(const BasisConvergence& b);
nlohmann::json ConvergenceJson(const BasisConvergence& b);

}  // namespace rotoraero
