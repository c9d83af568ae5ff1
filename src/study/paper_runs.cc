#include "study/paper_runs.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/format.h"
#include "io/case_reader.h"
#include "study/baseline_cases.h"

namespace rotoraero::paper {

const std::vector<double>& FigureMu() {
  static const std::vector<double> mu = ParseSweepValues("--mu", "0:0.5:0.05");
  return mu;
}

bool Same(double a, double b) { return std::abs(a - b) < 1e-12; }

Case Baseline(BladeKind b, const std::vector<std::string>& overrides) {
  Case c = b == BladeKind::kStiff ? ParseCase(kStiffInplaneToml, "stiff-inplane.toml", overrides)
                                  : ParseCase(kSoftInplaneToml, "soft-inplane.toml", overrides);
  c.solution.start = ResponseStart::kRigid;  // the paper's start, q^0 = 0 (issue 11)
  return c;
}

std::string BladeName(const std::string& family) { return family.substr(0, family.find('-')); }
std::string FamilyKey(const std::string& family) {
  return "blade." + family.substr(family.find('-') + 1);
}

const std::vector<WhatIf>& WhatIfs() {
  static const std::vector<WhatIf> w = {
      {"blade.chord", {0.0733}, "c/R = π σ / b with three blades instead of four"},
      {"blade.km2", {0.0177, 0.035}, "mass radius of gyration k_m2 / R"},
      {"rotor.flat_plate_area", {0.005, 0.02}, "f / (π R²), half and double ours"},
  };
  return w;
}

// The runs each item needs (stability items: with their converged-basis twins).
std::vector<std::string> Needs(const std::string& item) {
  if (item == "table1") {
    std::vector<std::string> ids = {"validation", std::string("validation") + kConverged};
    for (const WhatIf& w : WhatIfs()) ids.push_back(std::string("whatif-") + w.key);
    return ids;
  }
  if (item == "fig1") return {"validation", "validation-coupled"};
  if (item == "fig2") return {std::begin(kFigureRuns), std::end(kFigureRuns)};
  if (item == "fig3") return {"tolerance-stiff", "tolerance-soft"};
  for (const Figure& f : Figures())
    if (item == fmt::format("fig{}", f.number)) {
      const std::string base = BladeName(f.run) + "-baseline", off = f.run + "-offsets";
      std::vector<std::string> ids = {base, off, base + kConverged, off + kConverged};
      if (f.coupled_trim) ids.push_back(f.run + kCoupledSuffix);
      return ids;
    }
  return {};
}

std::map<std::string, Run> AllRuns() {
  std::map<std::string, Run> runs;
  for (const char* id : kFigureRuns) {
    Run r;
    r.id = id;
    const std::string s = id;
    r.blade = BladeName(s) == "stiff" ? BladeKind::kStiff : BladeKind::kSoft;
    r.spec.mu = FigureMu();
    if (s.find("offsets") != std::string::npos)
      r.spec.vary = {{FamilyKey(s.substr(0, s.rfind('-'))), {kOffsets.front(), kOffsets.back()}}};
    runs[id] = r;
  }
  for (const char* id : kFigureRuns) {
    Run c = runs.at(id);
    c.id += kConverged;
    c.converged_basis = true;
    runs[c.id] = c;
  }
  for (const Figure& f : Figures()) {
    if (!f.coupled_trim) continue;
    Run r;
    r.id = f.run + kCoupledSuffix;
    r.blade = BladeName(f.run) == "stiff" ? BladeKind::kStiff : BladeKind::kSoft;
    r.spec.mu = kCoupledMu;
    r.spec.vary = {{FamilyKey(f.run), kOffsets}};
    r.sets = {kCoupledTrim};
    r.coupled_trim = true;
    runs[r.id] = r;
  }
  Run v;
  v.id = "validation";
  v.spec.mu = {0.4};
  v.sets = {"solution.basis=uncoupled", "solution.modes_per_dof=2"};
  runs[v.id] = v;
  Run vc;
  vc.id = "validation-coupled";
  vc.spec.mu = {0.4};
  runs[vc.id] = vc;
  Run vcc = vc;  // Table 1 with the converged (coupled) basis
  vcc.id = std::string("validation") + kConverged;
  vcc.converged_basis = true;
  runs[vcc.id] = vcc;
  // Table 1 with values the paper does not give changed one at a time (its basis).
  for (const WhatIf& w : WhatIfs()) {
    Run r = v;
    r.id = std::string("whatif-") + w.key;
    r.spec.vary = {{w.key, w.values}};
    runs[r.id] = r;
  }
  for (BladeKind b : {BladeKind::kStiff, BladeKind::kSoft}) {
    Run t;
    t.id = b == BladeKind::kStiff ? "tolerance-stiff" : "tolerance-soft";
    t.blade = b;
    t.spec.mu = kProcedureMu;
    t.spec.vary = {{"solution.tolerance", kTolerances}};
    t.tolerance_study = true;
    runs[t.id] = t;
  }
  return runs;
}

// A family as if swept over x = -0.05, 0, +0.05 c: the offsets run's points with the
// baseline's (as x = 0) in between, renumbered in sweep order.
Run AssembleFamily(const std::string& id, const Run& baseline, const Run& offsets) {
  Run f;
  f.id = id;
  f.blade = baseline.blade;
  f.spec.mu = FigureMu();
  f.spec.vary = {{FamilyKey(id), kOffsets}};
  f.done = true;
  f.result.jobs = offsets.result.jobs;
  f.result.seconds = baseline.result.seconds + offsets.result.seconds;
  const int nmu = static_cast<int>(FigureMu().size());
  for (int vi = 0; vi < static_cast<int>(kOffsets.size()); ++vi) {
    const double v = kOffsets[vi];
    for (int m = 0; m < nmu; ++m) {
      SweepPointResult p =
          v == 0.0 ? baseline.result.points[m] : offsets.result.points[(v < 0 ? 0 : 1) * nmu + m];
      p.point.index = vi * nmu + m;
      p.point.values = {{FamilyKey(id), FormatOverrideValue(v), v, vi}};
      f.result.points.push_back(std::move(p));
    }
  }
  return f;
}

std::vector<std::string> NeededRuns(const std::vector<std::string>& items) {
  std::vector<std::string> ids;
  for (const auto& item : items)
    for (const auto& id : Needs(item))
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  return ids;
}

// The family run `r` kept at the advance ratios `mu` only.
Run AtMu(const Run& r, const std::vector<double>& mu) {
  Run c = r;
  c.result.points.clear();
  for (const SweepPointResult& p : r.result.points)
    if (std::any_of(mu.begin(), mu.end(), [&](double m) { return Same(m, p.result.mu); }))
      c.result.points.push_back(p);
  return c;
}

Families FamiliesOf(const std::map<std::string, Run>& runs, const std::string& suffix) {
  return {runs.at("stiff-x_I" + suffix), runs.at("stiff-x_A" + suffix),
          runs.at("soft-x_I" + suffix), runs.at("soft-x_A" + suffix)};
}

std::string OffsetTitle(const Run& r, double v) {
  return v == 0.0 ? r.short_key() + " = 0" : fmt::format("{} = {:+.2f} c", r.short_key(), v);
}

}  // namespace rotoraero::paper
