// The run table of `rotoraero paper`: which sweeps the reproduction computes, as data
// (their advance ratios, offsets and overrides, and which items need them), and the
// accessors that read a sweep's results. The paper's own numbers are in
// study/paper_claims.h.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "analysis/case.h"
#include "study/paper_claims.h"
#include "study/sweep.h"

namespace rotoraero::paper {

inline constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The advance ratios of the figures' curves (0 to 0.5 by 0.05), and of the paper's "hover
// and four values of the advance ratio" (the four are not stated; these cover its
// figures' range).
const std::vector<double>& FigureMu();
inline const std::vector<double> kProcedureMu = {0.0, 0.2, 0.3, 0.4, 0.5};
inline const std::vector<double> kOffsets = {-0.05, 0.0, 0.05};
// Figs. 4 and 8 again under the coupled trim (docs/theory.md): a coupled point costs
// several rigid ones, so a coarse advance-ratio grid and the paper's basis only.
inline const std::vector<double> kCoupledMu = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
inline constexpr const char* kCoupledTrim = "trim.type=coupled";
inline constexpr const char* kCoupledSuffix = "-coupled";
// Fig. 3: the tolerances e_R, loosest first, and the iteration limit of those runs.
inline const std::vector<double> kTolerances = {1e-3, 1e-4, 1e-5, 1e-6, 1e-8, 1e-10};
inline constexpr int kToleranceStudyIterations = 10;
inline constexpr double kToleranceStudyQlFloor = 1e-5;  // ql_tolerance = max(this, e_R)

// The paper's basis, set explicitly on every run of the reproduction; the twin runs
// ("+c") take the converged default of the case files (analysis/case.h).
inline constexpr const char* kPaperBasis = "solution.modes=6";
inline constexpr const char* kConverged = "+c";
inline constexpr const char* kPaperMethod = "solution.method=integrate";

bool Same(double a, double b);

enum class BladeKind { kStiff, kSoft };

// The shipped baseline of the blade with `overrides`.
Case Baseline(BladeKind b, const std::vector<std::string>& overrides);

// One computed sweep of the paper.
struct Run {
  std::string id;  // file stem: "stiff-x_I"
  BladeKind blade = BladeKind::kStiff;
  SweepSpec spec;
  std::vector<std::string> sets;  // fixed overrides
  bool tolerance_study = false;
  bool converged_basis = false;  // the default basis instead of the paper's six modes
  bool coupled_trim = false;     // trim.type = "coupled" instead of the paper's rigid trim
  SweepResult result;
  bool done = false;

  // "6 coupled modes", "2 uncoupled modes per degree of freedom", from the points' cases.
  std::string BasisName() const {
    for (const SweepPointResult& p : result.points) {
      const SolutionOptions& s = p.input.solution;
      return s.basis == Basis::kCoupled
                 ? fmt::format("{} coupled modes", s.modes)
                 : fmt::format("{} uncoupled modes per degree of freedom", s.modes_per_dof);
    }
    return "no basis";
  }

  std::string key() const { return spec.vary.empty() ? "" : spec.vary[0].key; }
  std::string short_key() const { return key().substr(key().rfind('.') + 1); }

  const SweepPointResult* At(double value, double mu) const {
    for (const SweepPointResult& p : result.points) {
      const bool v = p.point.values.empty() || Same(p.point.values[0].value, value);
      if (v && Same(p.result.mu, mu)) return &p;
    }
    return nullptr;
  }
  // Real part of the least damped exponent labelled `label`; nan if none or (unless
  // `any`) the analysis failed.
  double Zeta(double value, double mu, const std::string& label, bool any = false) const {
    const SweepPointResult* p = At(value, mu);
    if (!p || (!any && !p->result.ok())) return kNan;
    double z = kNan;
    for (const IdentifiedMode& m : p->result.modes)
      if (m.label == label && !(m.zeta <= z)) z = m.zeta;
    return z;
  }
  double TipPeakToPeak(double value, double mu) const {
    const SweepPointResult* p = At(value, mu);
    if (!p || p->result.tip.torsion_deg.empty()) return kNan;
    const auto& t = p->result.tip.torsion_deg;
    return *std::max_element(t.begin(), t.end()) - *std::min_element(t.begin(), t.end());
  }
  // Largest real part over the figure's mu, and the first mu where it is >= 0.
  std::pair<double, double> MaxAndOnset(double value, const std::string& label) const {
    double mx = -1e300, onset = kNan;
    for (double mu : FigureMu()) {
      double z = Zeta(value, mu, label);
      if (!std::isfinite(z)) continue;
      mx = std::max(mx, z);
      if (z >= 0 && !std::isfinite(onset)) onset = mu;
    }
    return {mx == -1e300 ? kNan : mx, onset};
  }
  // Number of figure mu where `a` is more damped than `b` (smaller real part), of those
  // where both exist.
  std::pair<int, int> CountBelow(double va, double vb, const std::string& label) const {
    int below = 0, both = 0;
    for (double mu : FigureMu()) {
      double za = Zeta(va, mu, label), zb = Zeta(vb, mu, label);
      if (!std::isfinite(za) || !std::isfinite(zb)) continue;
      ++both;
      if (za < zb) ++below;
    }
    return {below, both};
  }
};

// The four families of Figs. 4-12 ("stiff-x_I": the stiff blade with x_I = -0.05, 0,
// +0.05 c), each assembled from its blade's baseline run and its offsets run, so the
// baseline is computed once per blade.
inline constexpr const char* kFamilies[] = {"stiff-x_I", "stiff-x_A", "soft-x_I", "soft-x_A"};
inline constexpr const char* kFigureRuns[] = {"stiff-baseline",    "stiff-x_I-offsets",
                                              "stiff-x_A-offsets", "soft-baseline",
                                              "soft-x_I-offsets",  "soft-x_A-offsets"};

std::string BladeName(const std::string& family);  // "stiff"
std::string FamilyKey(const std::string& family);  // "blade.x_I"

// Values of the Table 1 case that the paper does not give, changed one at a time in a
// what-if table (the baseline keeps ours, docs/theory.md).
struct WhatIf {
  const char* key;
  std::vector<double> values;
  const char* why;
};
const std::vector<WhatIf>& WhatIfs();

// The runs each item needs (stability items: with their converged-basis twins), and
// those of a list of items, each once, in order.
std::vector<std::string> Needs(const std::string& item);
std::vector<std::string> NeededRuns(const std::vector<std::string>& items);

// Every run of the reproduction, by id, not yet computed.
std::map<std::string, Run> AllRuns();

// A family as if swept over x = -0.05, 0, +0.05 c: the offsets run's points with the
// baseline's (as x = 0) in between, renumbered in sweep order.
Run AssembleFamily(const std::string& id, const Run& baseline, const Run& offsets);

// The run `r` kept at the advance ratios `mu` only.
Run AtMu(const Run& r, const std::vector<double>& mu);

// The four families of one basis: stiff x_I, stiff x_A, soft x_I, soft x_A.
struct Families {
  const Run &si, &sa, &fi, &fa;
  bool done() const { return si.done && sa.done && fi.done && fa.done; }
  enum Which { kSi, kSa, kFi, kFa };
  const Run& Get(Which w) const { return w == kSi ? si : w == kSa ? sa : w == kFi ? fi : fa; }
};
Families FamiliesOf(const std::map<std::string, Run>& runs, const std::string& suffix);

// "x_I = -0.05 c", "x_I = 0".
std::string OffsetTitle(const Run& r, double v);

}  // namespace rotoraero::paper
