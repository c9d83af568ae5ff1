#include "study/paper_verdicts.h"

#include <cmath>
#include <limits>

namespace rotoraero {

std::string Verdict(bool full, bool part) {
  return full ? "reproduced" : part ? "partly reproduced" : "not reproduced";
}

std::string InstabilityVerdict(double max_zeta, double band) {
  return Verdict(max_zeta > 0, max_zeta > -band);
}

std::string RatioVerdict(double ratio) { return Verdict(ratio >= kLargeRatio, ratio > kPartRatio); }

std::string Table1Verdict(double worst_relative) {
  return Verdict(worst_relative <= kTable1Spread, worst_relative <= kTable1Partly);
}

std::string CostVerdict(double solver_share) {
  return solver_share < kMinusculeShare ? "reproduced" : "not reproduced";
}

ToleranceVerdictResult ToleranceVerdict(const std::vector<ToleranceStat>& s) {
  ToleranceVerdictResult r;
  if (s.size() < 2) {
    r.verdict = Verdict(false, false);
    return r;
  }
  // Falls steeply: the loosest needs at most half the evaluations of the tightest, and no
  // relaxation step raises the count by more than 5 % (round-off of the step control).
  r.falls = s.front().evaluations <= 0.5 * s.back().evaluations;
  for (size_t i = 0; i + 1 < s.size(); ++i)
    if (!(s[i].evaluations <= 1.05 * s[i + 1].evaluations)) r.falls = false;
  const ToleranceStat& loose = s.front();
  r.acceptable = 2 * loose.converged > loose.runs && std::isfinite(loose.max_dzeta) &&
                 loose.max_dzeta <= kAcceptableDzeta;
  r.verdict = Verdict(r.falls && r.acceptable, r.falls || r.acceptable);
  return r;
}

std::string Survival(const std::string& a, const std::string& b) {
  if (b.empty()) return "";
  return a == b ? "survives" : "changes: " + a + " -> " + b;
}

FamilySums SumByFamily(const std::vector<std::pair<std::string, double>>& label_zeta) {
  FamilySums f;
  for (const auto& [label, zeta] : label_zeta) {
    if (!std::isfinite(zeta)) continue;
    if (label.rfind("flap", 0) == 0) {
      f.flap += zeta;
      ++f.n_flap;
    } else if (label.rfind("lag", 0) == 0) {
      f.lag += zeta;
      ++f.n_lag;
    } else if (label.rfind("torsion", 0) == 0) {
      f.torsion += zeta;
      ++f.n_torsion;
    }
  }
  return f;
}

TrimChange CompareTrims(const std::vector<double>& a, const std::vector<double>& b) {
  TrimChange c;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i])) continue;
    const double y = i < b.size() ? b[i] : std::numeric_limits<double>::quiet_NaN();
    if (!std::isfinite(y)) {
      ++c.missing;
      continue;
    }
    ++c.compared;
    const double d = std::abs(y - a[i]);
    if (c.at < 0 || d > c.largest) {
      c.largest = d;
      c.at = static_cast<int>(i);
    }
  }
  return c;
}

}  // namespace rotoraero
