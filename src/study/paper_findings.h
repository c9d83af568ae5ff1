// The findings of `rotoraero paper` as pure functions of the computed runs: each tests
// one statement of the paper (study/paper_claims.h) on our numbers and returns what we
// get, with the numbers, and the verdict (study/paper_verdicts.h). Unit-tested on
// synthetic runs in tests/study/paper_findings_test.cc.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "study/paper_runs.h"
#include "study/paper_verdicts.h"

namespace rotoraero::paper {

// A finding of the paper tested on one set of runs.
struct Claim {
  std::string paper;    // the paper's statement
  std::string ours;     // what we get, with numbers
  std::string verdict;  // "reproduced", "partly reproduced", "not reproduced", ...
};

// "≥ 0 from μ = 0.35", "never ≥ 0": where a real part first reaches zero (NaN: nowhere).
std::string OnsetText(double onset);
// "0.1, 0.2" ("none" for no values).
std::string MuList(const std::vector<double>& mu);

// The findings of the paper's text on figure `f` (4-12), tested on the family run `r`,
// one per statement of `f`.
std::vector<Claim> FigureClaims(const Run& r, const Figure& f);

// The paper's conclusions 1-3 tested on the four families of one basis.
std::vector<std::pair<std::string, Claim>> ConclusionClaims(const Families& f);

// The advance ratios of the figures where `va` is less damped than `vb` (label `mode`).
std::vector<double> MuWhereAbove(const Run& r, double va, double vb, const std::string& mode);

// Table 1 on one run (at the what-if `value` of its varied key, 0 without): our real
// parts of the paper's modes, their relative differences from column (A), family sums.
struct Table1Values {
  std::vector<double> zeta, diff;    // per kTable1 entry
  double worst = kNan, best = kNan;  // largest, smallest |relative difference| from (A)
  double mean = kNan;                // mean |relative difference| (nan: a mode missing)
  FamilySums sums;
};
Table1Values Table1Of(const Run& r, double value = 0);
FamilySums PaperTable1Sums();
// "3 to 40 % (mean 20 %)".
std::string PctRange(const Table1Values& t);
Claim Table1Claim(const Table1Values& t);
// "1.92" (the paper's family sum over ours), "-" if either is missing or zero.
std::string Ratio(double paper, double ours);

// The complete quasilinearization procedures against the paper's (kConvergence).
struct ConvergenceStats {
  int runs = 0, converged = 0, min_iterations = 0, max_iterations = 0, total = 0;
  double mean() const { return runs ? static_cast<double>(total) / runs : kNan; }
};
// "more iterations", "fewer iterations" or "as many iterations" on average as the paper.
std::string IterationComparison(double mean);
// "reproduced (more iterations)" when every procedure converges, "not reproduced" else.
Claim ConvergenceClaim(const ConvergenceStats& s);

}  // namespace rotoraero::paper
