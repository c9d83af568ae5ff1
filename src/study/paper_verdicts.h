// The verdict rules of `rotoraero paper` (REPORT.md, "How the verdicts are decided"), as
// functions of the computed numbers alone, so that each is unit-tested on synthetic
// inputs (tests/study/paper_test.cc) and no verdict is fixed text.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace rotoraero {

// "reproduced" if `full`, else "partly reproduced" if `part`, else "not reproduced".
std::string Verdict(bool full, bool part);

// A predicted instability: reproduced if the largest real part is positive, partly if
// it comes within `band` of neutral.
inline constexpr double kNeutralBand = 0.005;  // per rev
std::string InstabilityVerdict(double max_zeta, double band = kNeutralBand);

// An instability the paper places at the edge of its range (Fig. 8, mu > 0.4): partly
// reproduced when it stays within this of neutral.
inline constexpr double kNearNeutral = 0.01;  // per rev

// A "large" or "sharp" increase of the tip torsion: peak-to-peak ratio >= kLargeRatio,
// partly > kPartRatio.
inline constexpr double kLargeRatio = 1.5, kPartRatio = 1.1;
std::string RatioVerdict(double ratio);

// Table 1: largest relative difference from the paper's column (A); reproduced within
// the paper's own 11 % spread between its two programs, partly within 25 %.
inline constexpr double kTable1Spread = 0.112, kTable1Partly = 0.25;
std::string Table1Verdict(double worst_relative);

// Fig. 2: the integrator and bookkeeping ("ODE overhead") take a minuscule share
// (< kMinusculeShare) of the CPU time.
inline constexpr double kMinusculeShare = 0.1;
std::string CostVerdict(double solver_share);

// Fig. 3, one entry per tolerance e_R from the loosest to the tightest.
struct ToleranceStat {
  double tolerance;    // e_R
  double evaluations;  // mean function evaluations per iteration
  int converged, runs;
  double max_dzeta;  // largest change of a real part against the tightest tolerance
};
struct ToleranceVerdictResult {
  // The evaluations per iteration fall steeply as e_R is relaxed: the loosest needs at
  // most half of the tightest's, and no step of relaxation raises them by over 5 %.
  bool falls = false;
  bool acceptable = false;  // the loosest: most runs converge, |dzeta| <= kAcceptableDzeta
  std::string verdict;      // Verdict(falls && acceptable, falls || acceptable)
};
inline constexpr double kAcceptableDzeta = 1e-3;  // per rev
ToleranceVerdictResult ToleranceVerdict(const std::vector<ToleranceStat>& loosest_first);

// Whether a verdict survives the converged basis: "survives", "changes: A -> B", or ""
// when there is no converged value.
std::string Survival(const std::string& paper_basis, const std::string& converged);

// Sums of the real parts by family ("flap1", "flap2" -> flap), of the labels given.
struct FamilySums {
  double flap = 0, lag = 0, torsion = 0;
  int n_flap = 0, n_lag = 0, n_torsion = 0;
};
FamilySums SumByFamily(const std::vector<std::pair<std::string, double>>& label_zeta);

// One exponent at the same points under two trims (the paper's rigid trim `a`, the
// coupled trim `b`; NaN: no value, b NaN where a is finite: a point whose analysis
// failed). `largest` is the largest |b - a| over the points where both are finite, at
// index `at` (-1: none); `compared` counts those points, `missing` the points with a
// value of `a` and none of `b`.
struct TrimChange {
  double largest = std::numeric_limits<double>::quiet_NaN();
  int at = -1;
  int compared = 0, missing = 0;
};
TrimChange CompareTrims(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace rotoraero
