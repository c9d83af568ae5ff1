#include "study/paper.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "core/constants.h"
#include "core/error.h"
#include "io/case_reader.h"
#include "io/plot.h"
#include "io/table_writer.h"
#include "study/baseline_cases.h"
#include "study/paper_verdicts.h"
#include "study/sweep.h"
#include "study/sweep_output.h"

namespace rotoraero {

namespace {

namespace fs = std::filesystem;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Celi & Friedmann Table 1: real parts, (A) present work (their finite elements) and
// (B) Ref. 22 (global Galerkin).
struct PaperExponent {
  const char* mode;
  double a, b;
};
constexpr PaperExponent kTable1[] = {{"lag2", -0.01376, -0.01550},
                                     {"flap1", -0.3819, -0.3807},
                                     {"flap2", -0.2116, -0.2081},
                                     {"torsion1", -0.3943, -0.3959},
                                     {"torsion2", -0.2226, -0.2207}};

// The advance ratios of the figures' curves, and of the paper's "hover and four values
// of the advance ratio" (the four are not stated; these cover its figures' range).
const std::vector<double>& FigureMu() {
  static const std::vector<double> mu = ParseSweepValues("--mu", "0:0.5:0.05");
  return mu;
}
const std::vector<double> kProcedureMu = {0.0, 0.2, 0.3, 0.4, 0.5};
const std::vector<double> kOffsets = {-0.05, 0.0, 0.05};
// Figs. 4 and 8 again under the coupled trim (docs/theory.md): a coupled point costs
// several rigid ones, so a coarse advance-ratio grid and the paper's basis only.
const std::vector<double> kCoupledMu = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
const char* const kCoupledTrim = "trim.type=coupled";
const char* const kCoupledSuffix = "-coupled";
const std::vector<double> kTolerances = {1e-3, 1e-4, 1e-5, 1e-6, 1e-8, 1e-10};
constexpr int kToleranceStudyIterations = 10;

bool Same(double a, double b) { return std::abs(a - b) < 1e-12; }

std::string Pct(double x) { return std::isfinite(x) ? fmt::format("{:+.0f} %", 100 * x) : "-"; }
std::string F4(double x) { return std::isfinite(x) ? fmt::format("{:.4f}", x) : "-"; }
std::string F5(double x) { return std::isfinite(x) ? fmt::format("{:.5f}", x) : "-"; }

// Where a real part first reaches zero along mu (NaN: nowhere).
std::string OnsetText(double onset) {
  return std::isfinite(onset) ? "≥ 0 from μ = " + FormatDouble(onset) : "never ≥ 0";
}

// The paper's basis, set explicitly on every run of the reproduction; the twin runs
// ("+c") take the converged default of the case files (analysis/case.h).
const char* const kPaperBasis = "solution.modes=6";
const char* const kConverged = "+c";
const char* const kPaperMethod = "solution.method=integrate";

enum class BladeKind { kStiff, kSoft };

Case Baseline(BladeKind b, const std::vector<std::string>& overrides) {
  return b == BladeKind::kStiff ? ParseCase(kStiffInplaneToml, "stiff-inplane.toml", overrides)
                                : ParseCase(kSoftInplaneToml, "soft-inplane.toml", overrides);
}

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

struct Figure {
  int number;
  std::string run;    // Run id
  std::string mode;   // exponent figure: the mode; empty: tip torsion
  double tip_mu = 0;  // tip torsion figure
  std::string caption;
  bool coupled_trim = false;  // also computed under the coupled trim (run + kCoupledSuffix)
};

const std::vector<Figure>& Figures() {
  static const std::vector<Figure> f = {
      {4, "stiff-x_I", "lag1", 0, "Stiff in-plane configuration stability; first lag mode; real part of characteristic exponent vs μ", true},
      {5, "stiff-x_I", "", 0.3, "Stiff in-plane blade configuration; torsional response of the blade tip; μ = 0.3"},
      {6, "stiff-x_A", "lag1", 0, "Stiff in-plane configuration stability; first lag mode; real part of characteristic exponent vs μ"},
      {7, "stiff-x_A", "", 0.3, "Stiff in-plane blade configuration; torsional response of the blade tip; μ = 0.3"},
      {8, "soft-x_I", "torsion1", 0, "Soft in-plane configuration stability; first torsion mode; real part of characteristic exponent vs μ", true},
      {9, "soft-x_I", "", 0.4, "Soft in-plane blade configuration; torsional response of the blade tip; μ = 0.4"},
      {10, "soft-x_A", "torsion1", 0, "Soft in-plane configuration stability; first torsion mode; real part of characteristic exponent vs μ"},
      {11, "soft-x_A", "flap1", 0, "Soft in-plane configuration stability; first flap mode; real part of characteristic exponent vs μ"},
      {12, "soft-x_A", "", 0.4, "Soft in-plane blade configuration; torsional response of the blade tip; μ = 0.4"},
  };
  return f;
}

// The four families of Figs. 4-12 ("stiff-x_I": the stiff blade with x_I = -0.05, 0,
// +0.05 c), each assembled from its blade's baseline run and its offsets run, so the
// baseline is computed once per blade.
const char* kFamilies[] = {"stiff-x_I", "stiff-x_A", "soft-x_I", "soft-x_A"};
const char* kFigureRuns[] = {"stiff-baseline", "stiff-x_I-offsets", "stiff-x_A-offsets",
                             "soft-baseline",  "soft-x_I-offsets",  "soft-x_A-offsets"};

std::string BladeName(const std::string& family) { return family.substr(0, family.find('-')); }
std::string FamilyKey(const std::string& family) {
  return "blade." + family.substr(family.find('-') + 1);
}

// Values of the Table 1 case that the paper does not give, changed one at a time in a
// what-if table (the baseline keeps ours, docs/theory.md).
struct WhatIf {
  const char* key;
  std::vector<double> values;
  const char* why;
};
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
      SweepPointResult p = v == 0.0 ? baseline.result.points[m]
                                    : offsets.result.points[(v < 0 ? 0 : 1) * nmu + m];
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

// A finding of the paper tested on one set of runs.
struct Claim {
  std::string paper;    // the paper's statement
  std::string ours;     // what we get, with numbers
  std::string verdict;  // "reproduced", "partly reproduced", "not reproduced", ...
};

struct Finding {
  std::string item;  // "Fig. 4"
  Claim claim;       // with the paper's basis
  std::string basis;
  Claim converged;   // with the converged basis (ours, verdict empty: not run)
  std::string converged_basis;
};

class Report {
 public:
  explicit Report(const PaperOptions& o) : opt_(o) {}

  void Plot(const std::string& data, const PlotSpec& spec, const std::string& name) {
    if (!opt_.plots) return;
    PlotResult r = WritePlot(opt_.output / data, spec, name);
    if (r.status == PlotStatus::kNoGnuplot) summary_.no_gnuplot = true;
    else if (r.status == PlotStatus::kFailed && summary_.plot_warning.empty())
      summary_.plot_warning = r.message;
  }
  void Csv(const std::string& name, const CsvTable& t) {
    WriteCsv(opt_.output / name, t);
    summary_.files.push_back(opt_.output / name);
  }
  void Image(const std::string& name, const std::string& alt) {
    md_ += fmt::format("![{}]({}.png)\n\n", alt, name);
  }

  // Records a finding and writes it as a list item: ours with the paper's basis and, when
  // computed, with the converged basis and whether the verdict survives.
  void Add(const std::string& item, const Claim& a, const std::string& basis, const Claim* c,
           const std::string& converged_basis, bool item_title = false) {
    findings_.push_back({item, a, basis, c ? *c : Claim{}, c ? converged_basis : ""});
    md_ += item_title ? fmt::format("- **{}.** *{}*\n", item, a.paper)
                      : fmt::format("- **Paper:** {}\n", a.paper);
    md_ += fmt::format("  **Ours ({}):** {} **Verdict: {}.**\n", basis, a.ours, a.verdict);
    if (c && !c->ours.empty())
      md_ += fmt::format("  **With {}:** {} **Verdict: {}** (the verdict {}).\n",
                         converged_basis, c->ours, c->verdict,
                         Survival(a.verdict, c->verdict));
  }

  const PaperOptions& opt_;
  PaperSummary summary_;
  std::string md_;
  std::vector<Finding> findings_;
  std::string table1_closest_;  // the what-if closest to Table 1 ("" none)
  // "6 coupled modes" and "12 coupled modes", from the case files.
  std::string paper_basis_, converged_basis_;
};

// "x_I = -0.05 c", "x_I = 0".
std::string OffsetTitle(const Run& r, double v) {
  return v == 0.0 ? r.short_key() + " = 0" : fmt::format("{} = {:+.2f} c", r.short_key(), v);
}

void ExponentFigure(Report& rep, const Run& run, const Figure& f) {
  const std::string name = fmt::format("fig{:02d}", f.number);
  PlotSpec ps{.title = fmt::format("Fig. {}: {}, {}", f.number,
                                   run.blade == BladeKind::kStiff ? "stiff in-plane" : "soft in-plane",
                                   f.mode),
              .x = "mu", .x_axis = {"advance ratio μ", ""},
              .y_axis = {"real part of the exponent ζ (" + f.mode + ")", "1/rev"},
              .zero_line = true, .shade_unstable = true};
  for (double v : kOffsets)
    ps.series.push_back({"real",
                         {{run.key(), FormatOverrideValue(v)}, {"mode", f.mode}, {"primary", "1"}},
                         OffsetTitle(run, v)});
  rep.Plot(run.id + ".csv", ps, name);
  rep.md_ += fmt::format("### Figure {}\n\n*{}* (data: `{}.csv`, rows with mode = {} and "
                         "primary = 1)\n\n",
                         f.number, f.caption, run.id, f.mode);
  rep.Image(name, fmt::format("Fig. {}", f.number));
  rep.md_ += fmt::format("| μ | {} | {} | {} |\n| --- | --- | --- | --- |\n",
                         OffsetTitle(run, -0.05), OffsetTitle(run, 0), OffsetTitle(run, 0.05));
  for (double mu : FigureMu())
    rep.md_ += fmt::format("| {} | {} | {} | {} |\n", FormatDouble(mu),
                           F5(run.Zeta(-0.05, mu, f.mode)), F5(run.Zeta(0, mu, f.mode)),
                           F5(run.Zeta(0.05, mu, f.mode)));
  rep.md_ += "\n";
}

void TipFigure(Report& rep, const Run& run, const Figure& f) {
  const std::string name = fmt::format("fig{:02d}", f.number);
  PlotSpec ps{.title = fmt::format("Fig. {}: {}, tip torsion at μ = {}", f.number,
                                   run.blade == BladeKind::kStiff ? "stiff in-plane" : "soft in-plane",
                                   FormatDouble(f.tip_mu)),
              .x = "psi_deg", .x_axis = {"azimuth ψ", "deg"},
              .y_axis = {"elastic torsion at the tip φ", "deg"}, .x_min = 0.0, .x_max = 360.0,
              .x_tic = 45.0, .zero_line = true};
  for (double v : kOffsets)
    ps.series.push_back({"torsion_deg",
                         {{run.key(), FormatOverrideValue(v)}, {"mu", FormatDouble(f.tip_mu)}},
                         OffsetTitle(run, v), SeriesStyle::kLines});
  rep.Plot(run.id + "_tip.csv", ps, name);
  rep.md_ += fmt::format("### Figure {}\n\n*{}* (data: `{}_tip.csv`, rows with mu = {})\n\n",
                         f.number, f.caption, run.id, FormatDouble(f.tip_mu));
  rep.Image(name, fmt::format("Fig. {}", f.number));
  rep.md_ += "| configuration | tip torsion min (deg) | max (deg) | peak to peak (deg) |\n"
             "| --- | --- | --- | --- |\n";
  for (double v : kOffsets) {
    const SweepPointResult* p = run.At(v, f.tip_mu);
    if (!p || p->result.tip.torsion_deg.empty()) continue;
    const auto& t = p->result.tip.torsion_deg;
    rep.md_ += fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} |\n", OffsetTitle(run, v),
                           *std::min_element(t.begin(), t.end()),
                           *std::max_element(t.begin(), t.end()), run.TipPeakToPeak(v, f.tip_mu));
  }
  rep.md_ += "\n";
  for (double v : kOffsets) {
    const SweepPointResult* p = run.At(v, f.tip_mu);
    const IdentifiedMode* m = p ? LeastStable(p->result) : nullptr;
    if (m && m->zeta > 0)
      rep.md_ += fmt::format(
          "*At {} the blade is unstable at this advance ratio ({} real part {:+.4f}/rev): the "
          "periodic response exists and is what quasilinearization finds, but a perturbed "
          "blade would not settle on it.*\n\n",
          OffsetTitle(run, v), m->label.empty() ? "?" : m->label, m->zeta);
  }
}

// The findings of the paper's text on figure `f`, tested on the family run `r`.
std::vector<Claim> FigureClaims(const Run& r, const Figure& f) {
  std::vector<Claim> claims;
  auto add = [&](std::string paper, std::string ours, std::string verdict) {
    claims.push_back({paper, ours, verdict});
  };
  auto ratio_finding = [&](double v, const std::string& paper) {
    const double pp0 = r.TipPeakToPeak(0, f.tip_mu), pp = r.TipPeakToPeak(v, f.tip_mu);
    const double q = pp / pp0;
    add(paper,
        fmt::format("peak-to-peak tip torsion {:.2f} deg at {} against {:.2f} deg with no offset "
                    "(x{:.2f}); at the opposite offset {:.2f} deg.",
                    pp, OffsetTitle(r, v), pp0, q, r.TipPeakToPeak(-v, f.tip_mu)),
        RatioVerdict(q));
  };
  switch (f.number) {
    case 4: {
      auto [mx0, on0] = r.MaxAndOnset(0, "lag1");
      add("with coincident CG and EA (x_I = 0) the first lag mode becomes unstable within the "
          "range of advance ratios considered.",
          fmt::format("largest ζ_L1 over μ ≤ 0.5 is {} ({}).", F5(mx0), OnsetText(on0)),
          InstabilityVerdict(mx0));
      auto [mxp, onp] = r.MaxAndOnset(0.05, "lag1");
      auto [bp, np] = r.CountBelow(0.05, 0, "lag1");
      add("moving the CG ahead of the EA (x_I > 0) is stabilizing and eliminates the lag "
          "instability (Conclusion 1).",
          fmt::format("at x_I = +0.05 c the largest ζ_L1 is {} (no instability: {}); ζ_L1 is "
                      "below the x_I = 0 value at {} of {} advance ratios (ζ_L1 at μ = 0.5: {} "
                      "against {}).",
                      F5(mxp), mxp < 0 ? "yes" : "no", bp, np, F5(r.Zeta(0.05, 0.5, "lag1")),
                      F5(r.Zeta(0, 0.5, "lag1"))),
          Verdict(mxp < 0 && bp == np, mxp < 0 || bp > 0));
      auto [bn, nn] = r.CountBelow(-0.05, 0, "lag1");
      auto [mxt, ont] = r.MaxAndOnset(-0.05, "torsion1");
      add("with x_I < 0 the stability of the first lag mode increases, but the blade becomes "
          "unstable in torsion.",
          fmt::format("at x_I = -0.05 c ζ_L1 is below the x_I = 0 value at {} of {} advance "
                      "ratios; ζ_T1 reaches {} ({}).",
                      bn, nn, F5(mxt), OnsetText(ont)),
          Verdict(bn == nn && mxt > 0, bn > 0 || mxt > 0));
      break;
    }
    case 5:
      ratio_finding(-0.05, "moving the CG behind the EA (x_I < 0) drastically increases the "
                           "torsional response (Conclusion 2).");
      break;
    case 6: {
      auto [mxn, onn] = r.MaxAndOnset(-0.05, "lag1");
      auto [bn, nn] = r.CountBelow(-0.05, 0, "lag1");
      add("(through Conclusion 3) moving the AC behind the EA (x_A < 0) acts like moving the "
          "CG ahead: it should stabilize the first lag mode and remove its instability.",
          fmt::format("at x_A = -0.05 c the largest ζ_L1 is {}; ζ_L1 is below the x_A = 0 "
                      "value at {} of {} advance ratios. At x_A = +0.05 c ζ_L1 at μ = 0.5 is {}.",
                      F5(mxn), bn, nn, F5(r.Zeta(0.05, 0.5, "lag1"))),
          Verdict(mxn < 0 && bn == nn, mxn < 0 || bn > 0));
      break;
    }
    case 7:
      ratio_finding(0.05, "moving the AC ahead of the EA (x_A > 0) produces large torsional "
                          "responses, much as moving the CG behind the EA.");
      break;
    case 8: {
      auto [bn, nn] = r.CountBelow(0, -0.05, "torsion1");
      auto [mxn, onn] = r.MaxAndOnset(-0.05, "torsion1");
      add("a negative x_I reduces the torsional stability and triggers an instability for "
          "μ > 0.4.",
          fmt::format("ζ_T1 at x_I = -0.05 c is above (less damped than) the x_I = 0 value at "
                      "{} of {} advance ratios; its largest value is {} (at μ = 0.45: {}, 0.5: "
                      "{}; {}).",
                      bn, nn, F5(mxn), F5(r.Zeta(-0.05, 0.45, "torsion1")),
                      F5(r.Zeta(-0.05, 0.5, "torsion1")), OnsetText(onn)),
          Verdict(bn == nn && mxn > 0, bn == nn && mxn > -0.01));
      auto [bp, np] = r.CountBelow(0, 0.05, "torsion1");
      add("a nonzero CG offset of either sign degrades the torsional stability (mild "
          "coalescence of torsion1, 3.14/rev, and flap2, 3.46/rev).",
          fmt::format("at x_I = +0.05 c ζ_T1 is above the x_I = 0 value at {} of {} advance "
                      "ratios (μ = 0.4: {} against {}).",
                      bp, np, F5(r.Zeta(0.05, 0.4, "torsion1")), F5(r.Zeta(0, 0.4, "torsion1"))),
          Verdict(bp == np, bp > 0));
      break;
    }
    case 9:
      ratio_finding(-0.05, "as for the stiff blade, moving the CG behind the EA sharply "
                           "increases the torsional response (Conclusion 2).");
      break;
    case 10: {
      auto [mxn, onn] = r.MaxAndOnset(-0.05, "torsion1");
      auto [mxp, onp] = r.MaxAndOnset(0.05, "torsion1");
      add("the first torsion mode is strongly destabilized by moving the AC behind the EA "
          "(x_A < 0) and becomes unstable for μ > 0.45.",
          fmt::format("at x_A = -0.05 c the largest ζ_T1 is {} ({}); at x_A = "
                      "+0.05 c it is {} ({}): the AC {} the EA is the more "
                      "destabilizing.",
                      F5(mxn), OnsetText(onn), F5(mxp), OnsetText(onp),
                      mxp > mxn ? "*ahead of*" : "behind"),
          Verdict(mxn > 0, mxn > r.MaxAndOnset(0, "torsion1").first));
      break;
    }
    case 11:
      add("no statement in the text beyond the figure.",
          fmt::format("ζ_F1 at μ = 0.5: {} (x_A = -0.05 c), {} (0), {} (+0.05 c).",
                      F5(r.Zeta(-0.05, 0.5, "flap1")), F5(r.Zeta(0, 0.5, "flap1")),
                      F5(r.Zeta(0.05, 0.5, "flap1"))),
          "no claim to test");
      break;
    case 12:
      ratio_finding(0.05, "moving the AC ahead of the EA is very similar to moving the CG "
                          "behind it (compare Fig. 9).");
      break;
    default:
      break;
  }
  return claims;
}

// Figure `f`'s findings with the paper's basis and, when run, the converged one.
void AddFindings(Report& rep, const std::map<std::string, Run>& runs, const Figure& f) {
  const Run& r = runs.at(f.run);
  const Run& c = runs.at(f.run + kConverged);
  const std::vector<Claim> a = FigureClaims(r, f);
  const std::vector<Claim> b = c.done ? FigureClaims(c, f) : std::vector<Claim>{};
  for (size_t i = 0; i < a.size(); ++i)
    rep.Add(fmt::format("Fig. {}", f.number), a[i], r.BasisName(), i < b.size() ? &b[i] : nullptr,
            c.BasisName());
  rep.md_ += "\n";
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

// Figure `f` (4 or 8) beside its run under the coupled trim: a CSV with the plotted
// exponent under both trims (nan: no value, coupled_ok = 0: the coupled trim failed),
// its plot, and the figure's findings tested on both trims on the coupled runs' grid.
void CoupledTrimFigure(Report& rep, const std::map<std::string, Run>& runs, const Figure& f) {
  const Run& c = runs.at(f.run + kCoupledSuffix);
  if (!c.done) return;
  const Run rigid = AtMu(runs.at(f.run), kCoupledMu);
  const std::string name = fmt::format("fig{:02d}-coupled", f.number);
  const std::string key = c.key();
  CsvTable t({"mu", key, "mode", "rigid", "coupled", "coupled_ok", "rigid_theta0_deg",
              "coupled_theta0_deg"});
  std::vector<double> a, b;
  std::vector<std::pair<double, double>> where;  // (x, mu) of a and b
  std::string failures;
  int failed = 0;
  for (double x : kOffsets)
    for (double mu : kCoupledMu) {
      const SweepPointResult* pr = rigid.At(x, mu);
      const SweepPointResult* pc = c.At(x, mu);
      const bool ok = pc && pc->result.ok();
      const double za = rigid.Zeta(x, mu, f.mode), zb = c.Zeta(x, mu, f.mode);
      auto theta0 = [](const SweepPointResult* p) {
        return p && p->result.ok() ? p->result.trim.theta0 * kRadToDeg : kNan;
      };
      t.AddRow({mu, FormatOverrideValue(x), f.mode, za, zb, std::int64_t{ok ? 1 : 0}, theta0(pr), theta0(pc)});
      a.push_back(za);
      b.push_back(zb);
      where.push_back({x, mu});
      if (!ok) {
        ++failed;
        failures += fmt::format("{}, μ = {}: {}; ", OffsetTitle(c, x), FormatDouble(mu),
                                pc ? pc->result.failure : "not run");
      }
    }
  rep.Csv(name + ".csv", t);
  PlotSpec ps{.title = fmt::format("Fig. {}: {}, {}, rigid and coupled trim", f.number,
                                   c.blade == BladeKind::kStiff ? "stiff in-plane" : "soft in-plane",
                                   f.mode),
              .x = "mu", .x_axis = {"advance ratio μ", ""},
              .y_axis = {"real part of the exponent ζ (" + f.mode + ")", "1/rev"},
              .zero_line = true, .shade_unstable = true};
  for (const char* trim : {"rigid", "coupled"})
    for (double v : kOffsets)
      ps.series.push_back({trim, {{key, FormatOverrideValue(v)}},
                           fmt::format("{}, {} trim", OffsetTitle(c, v), trim),
                           trim[0] == 'r' ? SeriesStyle::kLinesPoints : SeriesStyle::kDashed});
  rep.Plot(name + ".csv", ps, name);
  rep.md_ += fmt::format(
      "**Fig. {} under the coupled trim** (`trim.type = \"coupled\"`, docs/theory.md; {}, μ = "
      "{}, a coarser grid than the figure's because a coupled point costs several rigid ones; "
      "the propagator method, within 2e-7 of the rigid runs' single pass on the same table; "
      "data: `{}.csv`, `coupled_ok` = 0 and `coupled` = nan where the coupled trim has no "
      "solution).\n\n",
      f.number, c.BasisName(),
      [] {
        std::string l;
        for (double m : kCoupledMu) l += (l.empty() ? "" : ", ") + FormatDouble(m);
        return l;
      }(),
      name);
  rep.Image(name, fmt::format("Fig. {}, rigid and coupled trim", f.number));
  rep.md_ += fmt::format("{} of {} coupled points have no trim solution{}.\n\n", failed,
                         a.size(),
                         failed ? " (missing in the data and the plot, never a value): " +
                                      failures.substr(0, failures.size() - 2)
                                : "");
  // Like for like: the rigid trim also without the points the coupled trim lacks.
  Run same = rigid;
  std::erase_if(same.result.points, [&](const SweepPointResult& p) {
    const SweepPointResult* pc = c.At(p.point.values.at(0).value, p.result.mu);
    return !pc || !pc->result.ok();
  });
  const std::vector<Claim> ra = FigureClaims(rigid, f), rs = FigureClaims(same, f),
                           rb = FigureClaims(c, f);
  for (size_t i = 0; i < ra.size() && i < rb.size() && i < rs.size(); ++i) {
    rep.md_ += fmt::format("- **Paper:** {}\n  **Rigid trim, this grid:** {} **Verdict: {}.**\n",
                           ra[i].paper, ra[i].ours, ra[i].verdict);
    if (failed)
      rep.md_ += fmt::format("  **Rigid trim, the {} points the coupled trim solves:** {} "
                             "**Verdict: {}.**\n",
                             a.size() - failed, rs[i].ours, rs[i].verdict);
    rep.md_ += fmt::format(
        "  **Coupled trim:** {} **Verdict: {}** (against the rigid trim at the same points, "
        "the verdict {}{}).\n",
        rb[i].ours, rb[i].verdict, Survival(rs[i].verdict, rb[i].verdict),
        failed && rs[i].verdict != ra[i].verdict
            ? "; the rigid verdict itself depends on the points the coupled trim lacks"
            : "");
  }
  const TrimChange d = CompareTrims(a, b);
  rep.md_ +=
      d.at < 0 ? "- **Change between the trims:** no point has both values.\n\n"
               : fmt::format("- **Change between the trims:** ζ ({}) moves by up to {:.5f} per "
                             "rev from the rigid to the coupled trim ({}, μ = {}: {} and {}), "
                             "over the {} points with both values.\n\n",
                             f.mode, d.largest, OffsetTitle(c, where[d.at].first),
                             FormatDouble(where[d.at].second), F5(a[d.at]), F5(b[d.at]),
                             d.compared);
}

// Table 1 on one run (at the what-if `value` of its varied key, 0 without): our real
// parts of the paper's modes, their relative differences from column (A), family sums.
struct Table1Values {
  std::vector<double> zeta, diff;  // per kTable1 entry
  double worst = kNan, best = kNan;  // largest, smallest |relative difference| from (A)
  double mean = kNan;                // mean |relative difference| (nan: a mode missing)
  FamilySums sums;
};
Table1Values Table1Of(const Run& r, double value = 0) {
  Table1Values t;
  std::vector<std::pair<std::string, double>> lz;
  double worst = 0, best = std::numeric_limits<double>::infinity();
  for (const PaperExponent& e : kTable1) {
    const double z = r.Zeta(value, 0.4, e.mode);
    const double d = (z - e.a) / std::abs(e.a);
    t.zeta.push_back(z);
    t.diff.push_back(d);
    lz.push_back({e.mode, z});
    worst = std::isfinite(d) ? std::max(worst, std::abs(d)) : std::numeric_limits<double>::infinity();
    if (std::isfinite(d)) best = std::min(best, std::abs(d));
  }
  t.worst = worst;
  t.best = best;
  double sum = 0;
  for (double d : t.diff) sum += std::abs(d);
  t.mean = sum / static_cast<double>(t.diff.size());
  t.sums = SumByFamily(lz);
  return t;
}
FamilySums PaperTable1Sums() {
  std::vector<std::pair<std::string, double>> lz;
  for (const PaperExponent& e : kTable1) lz.push_back({e.mode, e.a});
  return SumByFamily(lz);
}
std::string PctRange(const Table1Values& t) {
  if (!std::isfinite(t.worst)) return "- (a mode of the table is missing)";
  return fmt::format("{:.0f} to {:.0f} % (mean {:.0f} %)", 100 * t.best, 100 * t.worst,
                     100 * t.mean);
}
Claim Table1Claim(const Table1Values& t) {
  return {"the finite-element and global Galerkin programs agree within 0.3-11 %.",
          fmt::format("our real parts differ from column (A) by {}.", PctRange(t)),
          Table1Verdict(t.worst)};
}
// "1.92" (the paper's family sum over ours), "-" if either is missing or zero.
std::string Ratio(double paper, double ours) {
  return std::isfinite(ours) && ours != 0.0 && std::isfinite(paper)
             ? fmt::format("{:.2f}", paper / ours)
             : "-";
}

void WriteTable1(Report& rep, const std::map<std::string, Run>& runs) {
  const Run& v = runs.at("validation");
  const Run& vc = runs.at(std::string("validation") + kConverged);
  const SweepPointResult* p = v.At(0, 0.4);
  const Table1Values ours = Table1Of(v), conv = Table1Of(vc);
  rep.md_ += fmt::format("## Table 1: validation, stiff in-plane, μ = 0.4, {}\n\n", v.BasisName());
  CsvTable t({"mode", "ours", "paper_A", "paper_B", "ours_vs_A", "ours_vs_B", "ours_converged"});
  rep.md_ += fmt::format(
      "| mode | ours | paper (A) present work | paper (B) Ref. 22 | ours vs (A) | ours vs (B) | "
      "ours, {} |\n| --- | --- | --- | --- | --- | --- | --- |\n",
      vc.BasisName());
  for (size_t i = 0; i < std::size(kTable1); ++i) {
    const PaperExponent& e = kTable1[i];
    const double z = ours.zeta[i], db = (z - e.b) / std::abs(e.b);
    t.AddRow({std::string(e.mode), z, e.a, e.b, ours.diff[i], db, conv.zeta[i]});
    rep.md_ += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", e.mode, F5(z), e.a, e.b,
                           Pct(ours.diff[i]), Pct(db), F5(conv.zeta[i]));
  }
  rep.Csv("table1.csv", t);
  rep.md_ += "\n";
  if (p && p->result.ok()) {
    rep.md_ += "All our exponents at this point (per rev):\n\n| mode | real | imag |\n| --- | --- "
               "| --- |\n";
    for (const IdentifiedMode& m : p->result.modes)
      rep.md_ += fmt::format("| {} | {} | {} |\n", m.label.empty() ? "?" : m.label, F5(m.zeta),
                             F4(m.omega));
    rep.md_ += "\n";
  }
  const Claim a = Table1Claim(ours), c = Table1Claim(conv);
  rep.Add("Table 1", a, v.BasisName(), vc.done ? &c : nullptr, vc.BasisName());
  rep.md_ += "\n";

  // What the sums of the real parts show: the trace of the linearized system is the sum
  // of all exponents (Liouville), so a family's sum is its share of the damping.
  const FamilySums pa = PaperTable1Sums();
  rep.md_ += fmt::format(
      "**Damping by family.** Sums of the real parts of the table's modes, by type (flap: "
      "flap1 + flap2; lag: lag2; torsion: torsion1 + torsion2):\n\n"
      "| family | paper (A) | ours | paper / ours | ours, {} |\n| --- | --- | --- | --- | --- |\n"
      "| flap | {:.4f} | {} | {} | {} |\n| lag | {:.4f} | {} | {} | {} |\n"
      "| torsion | {:.4f} | {} | {} | {} |\n\n",
      vc.BasisName(), pa.flap, F4(ours.sums.flap), Ratio(pa.flap, ours.sums.flap),
      F4(conv.sums.flap), pa.lag, F4(ours.sums.lag), Ratio(pa.lag, ours.sums.lag),
      F4(conv.sums.lag), pa.torsion, F4(ours.sums.torsion), Ratio(pa.torsion, ours.sums.torsion),
      F4(conv.sums.torsion));

  // What-if: values the paper does not give, one at a time (the baseline is unchanged).
  CsvTable w({"key", "value", "mode", "real", "ours_vs_A"});
  std::string rows = fmt::format("| ours (baseline) | {} | {} | {} | {} |\n",
                                 [&] {
                                   std::string z;
                                   for (double x : ours.zeta) z += F5(x) + " / ";
                                   return z.substr(0, z.size() - 3);
                                 }(),
                                 Ratio(pa.torsion, ours.sums.torsion),
                                 Ratio(pa.flap, ours.sums.flap), PctRange(ours));
  std::string closest;
  double closest_mean = ours.mean;
  for (const WhatIf& wi : WhatIfs()) {
    const Run& r = runs.at(std::string("whatif-") + wi.key);
    if (!r.done) continue;
    for (double x : wi.values) {
      const Table1Values tv = Table1Of(r, x);
      std::string z;
      for (size_t i = 0; i < tv.zeta.size(); ++i) {
        z += F5(tv.zeta[i]) + (i + 1 < tv.zeta.size() ? " / " : "");
        w.AddRow({std::string(wi.key), x, std::string(kTable1[i].mode), tv.zeta[i], tv.diff[i]});
      }
      const std::string name = fmt::format("{} = {}", wi.key, FormatDouble(x));
      rows += fmt::format("| {} ({}) | {} | {} | {} | {} |\n", name, wi.why, z,
                          Ratio(pa.torsion, tv.sums.torsion), Ratio(pa.flap, tv.sums.flap),
                          PctRange(tv));
      if (tv.mean < closest_mean) {
        closest_mean = tv.mean;
        closest = name;
      }
    }
  }
  rep.Csv("table1_whatif.csv", w);
  rep.md_ += fmt::format(
      "**What if.** The values the paper does not give (docs/theory.md), changed one at a "
      "time at the Table 1 point ({}); the baseline keeps ours:\n\n"
      "| change | lag2 / flap1 / flap2 / torsion1 / torsion2 | torsion family, paper / ours | "
      "flap family, paper / ours | ours vs (A) |\n| --- | --- | --- | --- | --- |\n{}\n",
      v.BasisName(), rows);
  rep.md_ += closest.empty()
                 ? "None of these changes brings the table closer to the paper's column (A) on "
                   "average.\n\n"
                 : fmt::format("Of these, {} brings the table closest to the paper's column (A): "
                               "mean difference {:.0f} % against {:.0f} % for ours.\n\n",
                               closest, 100 * closest_mean, 100 * ours.mean);
  rep.table1_closest_ = closest;
}

void WriteFigure1(Report& rep, const Run& v, const Run& vc) {
  CsvTable t({"psi_deg", "uncoupled", "coupled"});
  const SweepPointResult* a = v.At(0, 0.4);
  const SweepPointResult* b = vc.At(0, 0.4);
  if (!a || !b || a->result.tip.psi_deg.empty() || b->result.tip.psi_deg.empty()) {
    rep.md_ += "## Figure 1\n\nNo response: the validation run failed.\n\n";
    return;
  }
  const TipResponse& ta = a->result.tip;
  for (size_t i = 0; i < ta.psi_deg.size(); ++i)
    t.AddRow({ta.psi_deg[i], ta.torsion_deg[i], b->result.tip.torsion_deg[i]});
  rep.Csv("fig01.csv", t);
  PlotSpec ps{.title = "Fig. 1: validation, stiff in-plane, tip torsion at μ = 0.4",
              .x = "psi_deg", .x_axis = {"azimuth ψ", "deg"},
              .y_axis = {"elastic torsion at the tip φ", "deg"}, .x_min = 0.0, .x_max = 360.0,
              .x_tic = 45.0, .zero_line = true};
  ps.series.push_back({"uncoupled", {}, v.BasisName(), SeriesStyle::kLines});
  ps.series.push_back({"coupled", {}, vc.BasisName(), SeriesStyle::kDashed});
  rep.Plot("fig01.csv", ps, "fig01");
  auto range = [](const std::vector<double>& x) {
    return std::make_pair(*std::min_element(x.begin(), x.end()),
                          *std::max_element(x.begin(), x.end()));
  };
  auto [lo, hi] = range(ta.torsion_deg);
  auto [lo6, hi6] = range(b->result.tip.torsion_deg);
  rep.md_ += "## Figure 1: validation, tip torsion, stiff in-plane, μ = 0.4\n\n";
  rep.Image("fig01", "Fig. 1");
  rep.md_ += fmt::format(
      "Our tip torsion lies between {:.3f} and {:.3f} deg with the paper's validation basis "
      "({}), and between {:.3f} and {:.3f} deg with {}. The paper shows its two programs' curves (GFEM and GG) agreeing "
      "closely; their values are not given in the text, so we cannot compare numbers. "
      "**Verdict: not comparable numerically** (shape only, from the printed figure).\n\n",
      lo, hi, v.BasisName(), lo6, hi6, vc.BasisName());
  rep.findings_.push_back({"Fig. 1",
                           {"GFEM and GG tip torsion agree closely at μ = 0.4.",
                            fmt::format("tip torsion {:.2f} to {:.2f} deg.", lo, hi),
                            "not comparable (no numbers in the paper's text)"},
                           v.BasisName(), {}, ""});
}

void WriteFigure2(Report& rep, const std::map<std::string, Run>& runs) {
  PhaseTimes total;
  int n = 0;
  for (const char* id : kFigureRuns)
    for (const SweepPointResult& p : runs.at(id).result.points) {
      total += p.result.times;
      ++n;
    }
  CsvTable t({"index", "phase", "seconds", "percent"});
  const double sum = total.total();
  rep.md_ += "## Figure 2: CPU time by phase\n\n";
  std::string rows;
  int k = 0;
  for (Phase ph : {Phase::kStructural, Phase::kAerodynamic, Phase::kProjection, Phase::kSolver,
                   Phase::kModes, Phase::kTrim, Phase::kOther}) {
    const double s = total[ph];
    t.AddRow({static_cast<std::int64_t>(++k), std::string(PhaseName(ph)), s, 100 * s / sum});
    rows += fmt::format("| {} | {:.2f} | {:.1f} % |\n", PhaseName(ph), s, 100 * s / sum);
  }
  rep.Csv("fig02.csv", t);
  PlotSpec ps{.title = fmt::format("Fig. 2: share of CPU time by phase ({} analyses)", n),
              .x = "index", .x_axis = {"phase", ""}, .y_axis = {"share of CPU time", "%"},
              .x_tic_labels = "phase", .y_min = 0.0};
  ps.series.push_back({"percent", {}, "", SeriesStyle::kBoxes});
  rep.Plot("fig02.csv", ps, "fig02");
  rep.Image("fig02", "Fig. 2");
  rep.md_ += fmt::format(
      "Exclusive CPU time of each phase, summed over the {} analyses of Figs. 4-12 (timers in "
      "the code, `core/phase_timer.h`).\n\n| phase | seconds | share |\n| --- | --- | --- "
      "|\n{}\n",
      n, rows);
  const double solver = total[Phase::kSolver] / sum;
  const double aero = total[Phase::kAerodynamic] / sum;
  // What the runs did per quasilinearization iteration, to explain the split.
  long iterations = 0, fevals = 0, mevals = 0;
  int coordinates = 0, samples = -1;
  bool automatic = true;
  for (const char* id : kFigureRuns)
    for (const SweepPointResult& p : runs.at(id).result.points) {
      for (const auto& it : p.result.response.history) {
        ++iterations;
        fevals += it.function_evaluations;
        mevals += it.model_evaluations;
      }
      coordinates = static_cast<int>(p.result.basis_modes.size());
      samples = p.input.solution.samples;
      automatic = p.input.solution.jacobian == JacobianMethod::kAutomatic;
    }
  const double per_it = iterations ? 1.0 / static_cast<double>(iterations) : kNan;
  const int states = 2 * coordinates;
  const std::string tabulation =
      samples > 0 ? fmt::format("B and f are tabulated at {} azimuths and interpolated", samples)
                  : std::string("B and f are evaluated wherever the integrator asks");
  const std::string verdict = CostVerdict(solver);
  rep.md_ += fmt::format(
      "**Paper:** the ODE overhead (advancing the solution once the system matrices are "
      "built) takes a minuscule share; the structural, inertia and aerodynamic terms "
      "dominate. **Ours:** the integrator, Floquet and quasilinearization bookkeeping take "
      "{:.0f} % and the aerodynamic terms {:.0f} %. Per quasilinearization iteration the "
      "model was evaluated {:.0f} times on average while the integrator made {:.0f} "
      "right-hand-side evaluations of the {}-state system and its {}x{} transition matrix "
      "({} equations in the single pass): {}, and the Jacobians are {}; the implicit operator "
      "evaluates linear and nonlinear structural terms together (one phase). **Verdict: {}.**"
      "\n\n",
      100 * solver, 100 * aero, static_cast<double>(mevals) * per_it,
      static_cast<double>(fevals) * per_it, states, states, states, states * states + states,
      tabulation, automatic ? "exact (automatic differentiation)" : "finite differences",
      verdict);
  rep.findings_.push_back(
      {"Fig. 2",
       {"the ODE overhead is a minuscule share of the CPU time.",
        fmt::format("integrator, Floquet and bookkeeping: {:.0f} %; aerodynamic terms: {:.0f} %.",
                    100 * solver, 100 * aero),
        verdict},
       runs.at(kFigureRuns[0]).BasisName(), {}, ""});
}

void WriteFigure3(Report& rep, const std::map<std::string, Run>& runs) {
  const Run& rs = runs.at("tolerance-stiff");
  const Run& rf = runs.at("tolerance-soft");
  CsvTable t({"e_R", "min", "mean", "max", "iterations", "runs", "converged", "max_dzeta"});
  std::string rows;
  std::vector<ToleranceStat> stats;  // per tolerance, loosest first
  for (double tol : kTolerances) {
    long mn = std::numeric_limits<long>::max(), mx = 0;
    double sum = 0;
    int its = 0, nruns = 0, conv = 0;
    double dz = 0;
    for (const Run* r : {&rs, &rf})
      for (const SweepPointResult& p : r->result.points) {
        if (!Same(p.point.values[0].value, tol)) continue;
        ++nruns;
        if (p.result.ok()) ++conv;
        for (const auto& it : p.result.response.history) {
          mn = std::min(mn, it.function_evaluations);
          mx = std::max(mx, it.function_evaluations);
          sum += static_cast<double>(it.function_evaluations);
          ++its;
        }
        // Accuracy against the tightest tolerance, mode by mode.
        for (const IdentifiedMode& m : p.result.modes) {
          const double ref = r->Zeta(kTolerances.back(), p.result.mu, m.label);
          const double z = r->Zeta(tol, p.result.mu, m.label, true);
          if (std::isfinite(ref) && std::isfinite(z)) dz = std::max(dz, std::abs(z - ref));
        }
      }
    const double mean = its ? sum / its : kNan;
    t.AddRow({tol, static_cast<double>(its ? mn : 0), mean, static_cast<double>(mx),
              static_cast<std::int64_t>(its), static_cast<std::int64_t>(nruns),
              static_cast<std::int64_t>(conv), dz});
    rows += fmt::format("| {} | {} | {:.0f} | {} | {} | {} of {} | {:.1e} |\n", FormatDouble(tol),
                        mn, mean, mx, its, conv, nruns, dz);
    stats.push_back({tol, mean, conv, nruns, dz});
  }
  const ToleranceStat& loose = stats.front();
  const std::string loosest = fmt::format(
      "at e_R = {} {:.0f} evaluations per iteration against {:.0f} at {}, {} of {} runs "
      "converge, largest change of a real part {:.1e}",
      FormatDouble(kTolerances.front()), loose.evaluations, stats.back().evaluations,
      FormatDouble(kTolerances.back()), loose.converged, loose.runs, loose.max_dzeta);
  rep.Csv("fig03.csv", t);
  PlotSpec ps{.title = "Fig. 3: right-hand-side evaluations per quasilinearization iteration",
              .x = "e_R", .x_axis = {"relative error bound e_R (= e_A)", ""},
              .y_axis = {"function evaluations per iteration", ""}, .x_log = true, .y_min = 0.0};
  ps.series.push_back({"min", {}, "minimum"});
  ps.series.push_back({"mean", {}, "average"});
  ps.series.push_back({"max", {}, "maximum"});
  rep.Plot("fig03.csv", ps, "fig03");
  rep.md_ += "## Figure 3: function evaluations per iteration against e_R\n\n";
  rep.Image("fig03", "Fig. 3");
  rep.md_ += fmt::format(
      "Both baselines at μ = {} with CVODE Adams at e_R = e_A, quasilinearization tolerance "
      "max(1e-5, e_R), at most {} iterations. One evaluation is one right-hand side of Eq. "
      "(6) or Eq. (11), as in the paper. *max |Δζ|* is the largest change of a labelled "
      "real part against e_R = 1e-10 (point by point), taken from the last linearization when the iteration did not converge.\n\n| e_R | min | average | max | "
      "iterations | converged | max abs Δζ |\n| --- | --- | --- | --- | --- | --- | --- |\n{}\n",
      "0, 0.2, 0.3, 0.4, 0.5", kToleranceStudyIterations, rows);
  const ToleranceVerdictResult v = ToleranceVerdict(stats);
  const double default_tolerance = SolutionOptions{}.tolerance;
  std::string ours = v.falls ? "the count falls as e_R is relaxed, as in the paper"
                             : "the count does not fall steadily as e_R is relaxed";
  ours += fmt::format("; at e_R = {} {} of {} runs converge and the real parts move by up to "
                      "{:.1e} per rev (we call that acceptable when most runs converge and "
                      "|Δζ| ≤ {})",
                      FormatDouble(loose.tolerance), loose.converged, loose.runs,
                      loose.max_dzeta, kAcceptableDzeta);
  ours += v.acceptable ? ", so the accuracy claim holds" : ", so the accuracy claim does not hold";
  if (loose.converged < loose.runs)
    ours += " (a loose tolerance lets the global error of the small modal coordinates exceed "
            "the quasilinearization tolerance, and the iteration wanders: docs/solvers.md)";
  rep.md_ += fmt::format(
      "**Paper:** the evaluations per iteration fall steeply as e_R is relaxed, and e_R = 1e-3 "
      "gave acceptable accuracy in most cases. **Ours:** {}. Our default is e_R = {}. "
      "**Verdict: {}.**\n\n",
      ours, FormatDouble(default_tolerance), v.verdict);
  rep.findings_.push_back({"Fig. 3",
                           {"evaluations fall as e_R grows; e_R = 1e-3 is acceptable.",
                            loosest + ".", v.verdict},
                           runs.at("tolerance-stiff").BasisName(), {}, ""});
}

void WriteConvergence(Report& rep, const std::map<std::string, Run>& runs) {
  std::string rows;
  int n = 0, ok = 0, total_its = 0, mn = 1 << 30, mx = 0;
  // Iterations until the response changes by less than 1e-3: a looser test, closer to
  // what a 1988 code could afford.
  int loose_total = 0, loose_mn = 1 << 30, loose_mx = 0;
  for (const char* id : kFamilies) {
    const Run& r = runs.at(id);
    if (!r.done) continue;
    for (double v : kOffsets) {
      // The baseline once per blade.
      if (v == 0.0 && r.short_key() == "x_A" && runs.at(BladeName(r.id) + "-x_I").done) continue;
      rows += fmt::format("| {} | {} |", r.blade == BladeKind::kStiff ? "stiff" : "soft",
                          v == 0.0 ? "baseline" : OffsetTitle(r, v));
      for (double mu : kProcedureMu) {
        const SweepPointResult* p = r.At(v, mu);
        const int its = p ? p->result.response.iterations() : 0;
        const bool good = p && p->result.ok();
        ++n;
        ok += good;
        total_its += its;
        mn = std::min(mn, its);
        mx = std::max(mx, its);
        if (p) {
          const auto& h = p->result.response.history;
          int k = 0;
          while (k < static_cast<int>(h.size()) && !(h[k].response_change < 1e-3)) ++k;
          const int loose = std::min(k + 1, its);
          loose_total += loose;
          loose_mn = std::min(loose_mn, loose);
          loose_mx = std::max(loose_mx, loose);
        }
        rows += good ? fmt::format(" {} |", its) : fmt::format(" FAILED ({}) |", its);
      }
      rows += "\n";
    }
  }
  if (n == 0) return;
  rep.md_ += fmt::format(
      "## Convergence: the complete quasilinearization procedures\n\n"
      "Iterations to convergence, from the rigid blade (q = 0) as in the paper, for each "
      "distinct configuration of Figs. 4-12 in hover and at four advance ratios. The figures "
      "show ten distinct configurations (the baseline appears in both the x_I and the x_A "
      "families); the paper speaks of twelve, and of 48 procedures, though twelve "
      "configurations at five advance ratios would be 60.\n\n"
      "| blade | configuration | μ = 0 | 0.2 | 0.3 | 0.4 | 0.5 |\n| --- | --- | --- | --- | --- "
      "| --- | --- |\n{}\n",
      rows);
  const bool all = ok == n;
  rep.md_ += fmt::format(
      "**Paper:** quasilinearization converged in all cases, each in two to four iterations "
      "(160 in all, 3.3 on average). **Ours:** {} of {} converged, in {} to {} iterations "
      "({} in all, {:.1f} on average). Our count includes the last, confirming iteration, and "
      "our stopping test (relative response change and exponent change below {}) is "
      "probably tighter than the paper's: stopping at the first iteration whose response "
      "changes by less than 1e-3 would take {} to {} iterations ({} in all). **Verdict: {}.**"
      "\n\n",
      ok, n, mn, mx, total_its, static_cast<double>(total_its) / n,
      FormatDouble(SolutionOptions{}.ql_tolerance), loose_mn, loose_mx, loose_total,
      all ? "reproduced (convergence in every case; more iterations)" : "not reproduced");
  // The same procedures with the converged basis.
  int cn = 0, cok = 0, cmn = 1 << 30, cmx = 0;
  for (const char* id : kFamilies) {
    const Run& r = runs.at(id + std::string(kConverged));
    if (!r.done) continue;
    for (double v : kOffsets) {
      if (v == 0.0 && r.short_key() == "x_A") continue;  // the baseline once per blade
      for (double mu : kProcedureMu) {
        const SweepPointResult* p = r.At(v, mu);
        if (!p) continue;
        ++cn;
        cok += p->result.ok();
        cmn = std::min(cmn, p->result.response.iterations());
        cmx = std::max(cmx, p->result.response.iterations());
      }
    }
  }
  const Claim paper_basis{"all procedures converge, in 2-4 iterations.",
                          fmt::format("{} of {} converge, in {}-{} iterations.", ok, n, mn, mx),
                          all ? "reproduced (more iterations)" : "not reproduced"};
  const Claim converged{paper_basis.paper,
                        fmt::format("{} of {} converge, in {}-{} iterations.", cok, cn, cmn, cmx),
                        cok == cn ? "reproduced (more iterations)" : "not reproduced"};
  const Run& c0 = runs.at(kFamilies[0] + std::string(kConverged));
  rep.findings_.push_back({"Convergence", paper_basis, runs.at(kFamilies[0]).BasisName(),
                           cn ? converged : Claim{}, cn ? c0.BasisName() : ""});
  if (cn)
    rep.md_ += fmt::format("With {}: {} of {} converge, in {} to {} iterations.\n\n",
                           c0.BasisName(), cok, cn, cmn, cmx);
}

// The advance ratios of the figures where `a` is less damped than `b` (label `mode`).
std::vector<double> MuWhereAbove(const Run& r, double va, double vb, const std::string& mode) {
  std::vector<double> out;
  for (double mu : FigureMu()) {
    const double za = r.Zeta(va, mu, mode), zb = r.Zeta(vb, mu, mode);
    if (std::isfinite(za) && std::isfinite(zb) && za > zb) out.push_back(mu);
  }
  return out;
}
std::string MuList(const std::vector<double>& mu) {
  if (mu.empty()) return "none";
  std::string s;
  for (double m : mu) s += (s.empty() ? "" : ", ") + FormatDouble(m);
  return s;
}

// The four families of one basis: stiff x_I, stiff x_A, soft x_I, soft x_A.
struct Families {
  const Run &si, &sa, &fi, &fa;
  bool done() const { return si.done && sa.done && fi.done && fa.done; }
  enum Which { kSi, kSa, kFi, kFa };
  const Run& Get(Which w) const { return w == kSi ? si : w == kSa ? sa : w == kFi ? fi : fa; }
};
Families FamiliesOf(const std::map<std::string, Run>& runs, const std::string& suffix) {
  return {runs.at("stiff-x_I" + suffix), runs.at("stiff-x_A" + suffix),
          runs.at("soft-x_I" + suffix), runs.at("soft-x_A" + suffix)};
}

std::vector<std::pair<std::string, Claim>> ConclusionClaims(const Families& f) {
  std::vector<std::pair<std::string, Claim>> out;
  const Run &si = f.si, &sa = f.sa, &fi = f.fi, &fa = f.fa;
  {
    auto [mxp, onp] = si.MaxAndOnset(0.05, "lag1");
    auto [mx0, on0] = si.MaxAndOnset(0, "lag1");
    auto [b, n] = si.CountBelow(0.05, 0, "lag1");
    const std::vector<double> worse = MuWhereAbove(si, 0.05, 0, "lag1");
    out.push_back(
        {"Conclusion 1",
         {"Moving the CG ahead of the EA increases the blade stability and removes the lag "
          "instability typical of stiff in-plane blades at high advance ratios.",
          fmt::format("Stiff blade: largest ζ_L1 {} at x_I = 0 and {} at x_I = +0.05 c; the "
                      "offset lowers ζ_L1 at {} of {} advance ratios{}.",
                      F5(mx0), F5(mxp), b, n,
                      worse.empty() ? ""
                                    : fmt::format(" (it raises it, less damping, at μ = {})",
                                                  MuList(worse))),
          Verdict(mx0 > 0 && mxp < 0 && b == n, mxp < 0)}});
  }
  {
    const double s5 = si.TipPeakToPeak(-0.05, 0.3) / si.TipPeakToPeak(0, 0.3);
    const double f9 = fi.TipPeakToPeak(-0.05, 0.4) / fi.TipPeakToPeak(0, 0.4);
    auto [ts, ons] = si.MaxAndOnset(-0.05, "torsion1");
    auto [tf, onf] = fi.MaxAndOnset(-0.05, "torsion1");
    out.push_back(
        {"Conclusion 2",
         {"Moving the CG behind the EA sharply increases the torsional response of the blade and "
          "can make both soft and stiff in-plane blades torsionally unstable.",
          fmt::format("At x_I = -0.05 c the peak-to-peak tip torsion grows x{:.2f} (stiff, μ = "
                      "0.3) and x{:.2f} (soft, μ = 0.4); the largest ζ_T1 is {} (stiff) and {} "
                      "(soft).",
                      s5, f9, F5(ts), F5(tf)),
          Verdict(s5 >= 1.5 && f9 >= 1.5 && ts > 0 && tf > 0,
                  (s5 > 1.1 || f9 > 1.1) && (ts > 0 || tf > 0))}});
  }
  {
    // Same sign of effect: x_A = -0.05 vs x_I = +0.05 on stiff lag1 and soft torsion1 at
    // every mu.
    int agree = 0, cases = 0;
    for (double mu : FigureMu()) {
      const double l0 = si.Zeta(0, mu, "lag1");
      const double t0 = fi.Zeta(0, mu, "torsion1");
      const double pairs[][2] = {{si.Zeta(0.05, mu, "lag1") - l0, sa.Zeta(-0.05, mu, "lag1") - l0},
                                 {fi.Zeta(0.05, mu, "torsion1") - t0,
                                  fa.Zeta(-0.05, mu, "torsion1") - t0}};
      for (const auto& p : pairs) {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1])) continue;
        ++cases;
        agree += (p[0] < 0) == (p[1] < 0);
      }
    }
    out.push_back(
        {"Conclusion 3",
         {"The effect of moving the AC behind the EA is qualitatively the same as that of moving "
          "the CG ahead of the EA.",
          fmt::format("The change of ζ (stiff lag1, soft torsion1) from x_A = -0.05 c and from "
                      "x_I = +0.05 c has the same sign at {} of {} (mode, μ) pairs; and x_A = "
                      "+0.05 c behaves like x_I = -0.05 c (tip response x{:.2f} and x{:.2f} at "
                      "μ = 0.4, soft).",
                      agree, cases, fa.TipPeakToPeak(0.05, 0.4) / fa.TipPeakToPeak(0, 0.4),
                      fi.TipPeakToPeak(-0.05, 0.4) / fi.TipPeakToPeak(0, 0.4)),
          Verdict(agree == cases, agree * 4 >= cases * 3)}});
  }
  return out;
}

// "Where we differ", every sentence about our numbers computed from the runs.
void WriteDifferences(Report& rep, const std::map<std::string, Run>& runs) {
  const Families p = FamiliesOf(runs, ""), c = FamiliesOf(runs, kConverged);
  const std::string &bp = rep.paper_basis_, &bc = rep.converged_basis_;
  rep.md_ += "\n## Where we differ, and what might explain it\n\n";
  // Table 1.
  const Run& v = runs.at("validation");
  if (v.done) {
    const Table1Values t = Table1Of(v);
    const FamilySums pa = PaperTable1Sums();
    rep.md_ += fmt::format(
        "- **The damping scale (Table 1).** Our real parts differ from the paper's column (A) "
        "by {}. By family, the paper's flap modes carry {} times our damping, its lag2 {} "
        "times and its torsion modes {} times. Torsion damping scales as c²/k_m², two values "
        "the paper does not give; {}\n",
        PctRange(t), Ratio(pa.flap, t.sums.flap), Ratio(pa.lag, t.sums.lag),
        Ratio(pa.torsion, t.sums.torsion),
        rep.table1_closest_.empty()
            ? "none of the what-if values of the Table 1 section brings the table closer."
            : fmt::format("of the what-if values of the Table 1 section, {} brings it closest.",
                          rep.table1_closest_));
  }
  if (p.done()) {
    // Fig. 10's sign.
    auto sign = [](const Families& f) {
      const double ahead = f.fa.MaxAndOnset(0.05, "torsion1").first;
      const double behind = f.fa.MaxAndOnset(-0.05, "torsion1").first;
      return std::make_tuple(ahead, behind, ahead > behind ? "ahead of" : "behind");
    };
    auto [ah, be, which] = sign(p);
    std::string s = fmt::format(
        "- **Fig. 10's sign.** The paper's text says the AC *behind* the EA destabilizes "
        "torsion; its own Conclusion 3 (AC behind acts like CG ahead, which stabilizes) and its "
        "Fig. 12 text (AC ahead acts like CG behind, which destabilizes) say the opposite, and so "
        "does classical pitch-flap flutter theory. We find the AC {} the EA the more "
        "destabilizing: largest ζ_T1 of the soft blade {} at x_A = +0.05 c and {} at x_A = "
        "-0.05 c ({})",
        which, F5(ah), F5(be), bp);
    if (c.done()) {
      auto [ah2, be2, which2] = sign(c);
      s += fmt::format("; {} and {} ({}: the AC {} the EA)", F5(ah2), F5(be2), bc, which2);
    }
    rep.md_ += s + ".\n";
    // Near-neutral modes: the figures' modes whose largest real part is within the band.
    std::string near;
    struct Item {
      Families::Which run;
      double value;
      const char* mode;
    };
    using F = Families;
    const Item items[] = {{F::kSi, -0.05, "lag1"},     {F::kSi, 0, "lag1"},
                          {F::kSi, 0.05, "lag1"},      {F::kSa, -0.05, "lag1"},
                          {F::kSa, 0.05, "lag1"},      {F::kSi, -0.05, "torsion1"},
                          {F::kFi, -0.05, "torsion1"}, {F::kFi, 0, "torsion1"},
                          {F::kFi, 0.05, "torsion1"},  {F::kFa, -0.05, "torsion1"},
                          {F::kFa, 0.05, "torsion1"}};
    for (const Item& it : items) {
      const Run& r = p.Get(it.run);
      const double z = r.MaxAndOnset(it.value, it.mode).first;
      const double zc = c.done() ? c.Get(it.run).MaxAndOnset(it.value, it.mode).first : kNan;
      if (!(std::abs(z) < kNeutralBand) && !(std::abs(zc) < kNeutralBand)) continue;
      near += fmt::format("{} blade, {}, {}: {} ({}), {} ({}); ", BladeName(r.id),
                          OffsetTitle(r, it.value), it.mode, F5(z), bp, F5(zc), bc);
    }
    rep.md_ += near.empty()
                   ? fmt::format("- **Near-neutral modes.** No mode of the figures has its "
                                 "largest real part within {} per rev of neutral.\n",
                                 kNeutralBand)
                   : fmt::format(
                         "- **Near-neutral modes.** Largest real part over μ ≤ 0.5 within {} "
                         "per rev of neutral: {}whether these cross zero depends on the basis "
                         "and on values the paper does not give (k_m, C_d0, the flat-plate "
                         "area and the trim's H-force).\n",
                         kNeutralBand, near);
    // CG ahead at low mu.
    const std::vector<double> worse = MuWhereAbove(p.si, 0.05, 0, "lag1");
    std::string cg = fmt::format(
        "- **CG ahead.** With x_I = +0.05 c the stiff blade's lag1 is less damped than the "
        "baseline's at μ = {} ({})",
        MuList(worse), bp);
    if (c.done())
      cg += fmt::format(", at μ = {} ({})", MuList(MuWhereAbove(c.si, 0.05, 0, "lag1")), bc);
    rep.md_ += cg + "; the paper's text calls the offset stabilizing (its values are not given).\n";
  }
  // The basis.
  std::string changed;
  int compared = 0;
  for (const Finding& f : rep.findings_) {
    if (f.converged.verdict.empty()) continue;
    ++compared;
    if (f.converged.verdict != f.claim.verdict)
      changed += fmt::format("{} ({} -> {}); ", f.item, f.claim.verdict, f.converged.verdict);
  }
  // The largest move of a figure's exponent from the paper's basis to the converged one.
  double move = -1;
  std::string where;
  if (p.done() && c.done())
    for (const Figure& f : Figures()) {
      if (f.mode.empty()) continue;
      const Run& a = runs.at(f.run);
      const Run& b = runs.at(f.run + kConverged);
      for (double x : kOffsets)
        for (double mu : FigureMu()) {
          const double d = std::abs(a.Zeta(x, mu, f.mode) - b.Zeta(x, mu, f.mode));
          if (std::isfinite(d) && d > move) {
            move = d;
            where = fmt::format("{} blade, {}, {}, μ = {}: {} and {}", BladeName(a.id),
                                OffsetTitle(a, x), f.mode, FormatDouble(mu),
                                F5(a.Zeta(x, mu, f.mode)), F5(b.Zeta(x, mu, f.mode)));
          }
        }
    }
  if (compared)
    rep.md_ += fmt::format(
        "- **The basis.** {}(`rotoraero analyze CASE --convergence` shows the convergence at "
        "one point). Of {} verdicts computed with both bases, {}\n",
        move >= 0 ? fmt::format("From {} to {} the real parts of the figures' modes move by up "
                                "to {:.4f} per rev ({}) ",
                                bp, bc, move, where)
                  : std::string(),
        compared,
        changed.empty() ? fmt::format("none changes with {}.", bc)
                        : fmt::format("these change with {}: {}", bc,
                                      changed.substr(0, changed.size() - 2) + "."));
  rep.md_ += "- **Cost structure (Fig. 2) and loose tolerances (Fig. 3)**: see those sections.\n\n";
}

void WriteConclusions(Report& rep, const std::map<std::string, Run>& runs) {
  const Families p = FamiliesOf(runs, ""), c = FamiliesOf(runs, kConverged);
  if (!p.done()) return;
  rep.md_ += "## The paper's conclusions\n\n";
  const auto a = ConclusionClaims(p);
  const auto b = c.done() ? ConclusionClaims(c) : std::vector<std::pair<std::string, Claim>>{};
  for (size_t i = 0; i < a.size(); ++i)
    rep.Add(a[i].first, a[i].second, p.si.BasisName(), i < b.size() ? &b[i].second : nullptr,
            c.si.BasisName(), true);
}

}  // namespace

const std::vector<std::string>& PaperItems() {
  static const std::vector<std::string> items = {"table1", "fig1", "fig2", "fig3", "fig4",
                                                 "fig5", "fig6", "fig7", "fig8", "fig9",
                                                 "fig10", "fig11", "fig12"};
  return items;
}

std::vector<std::string> ParsePaperItems(const std::string& only) {
  if (only.empty()) return PaperItems();
  std::vector<bool> chosen(PaperItems().size(), false);
  size_t start = 0;
  while (start <= only.size()) {
    size_t end = only.find(',', start);
    if (end == std::string::npos) end = only.size();
    std::string item = only.substr(start, end - start);
    std::string low;
    for (char c : item)
      if (c != ' ') low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (low.rfind("fig", 0) == 0) {
      size_t i = 3;
      while (i + 1 < low.size() && low[i] == '0') ++i;
      low = "fig" + low.substr(i);
    }
    auto it = std::find(PaperItems().begin(), PaperItems().end(), low);
    if (it == PaperItems().end())
      throw InputError("--only", "",
                       fmt::format("unknown item '{}': valid items are table1 and fig1 to fig12, "
                                   "comma-separated",
                                   item));
    chosen[it - PaperItems().begin()] = true;
    start = end + 1;
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < chosen.size(); ++i)
    if (chosen[i]) out.push_back(PaperItems()[i]);
  return out;
}

int PaperAnalysisCount(const std::vector<std::string>& items) {
  std::map<std::string, Run> runs = AllRuns();
  int n = 0;
  for (const auto& id : NeededRuns(items)) n += static_cast<int>(runs.at(id).spec.NumPoints());
  return n;
}

PaperSummary RunPaper(const PaperOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  std::map<std::string, Run> runs = AllRuns();
  Report rep(opt);
  rep.summary_.jobs = ResolveJobs(opt.jobs);
  rep.paper_basis_ = fmt::format("{} coupled modes",
                                 Baseline(BladeKind::kStiff, {kPaperBasis}).solution.modes);
  rep.converged_basis_ =
      fmt::format("{} coupled modes", Baseline(BladeKind::kStiff, {}).solution.modes);

  for (const auto& id : NeededRuns(opt.items)) {
    Run& r = runs.at(id);
    auto load = [&r](const std::vector<std::string>& overrides) {
      std::vector<std::string> sets = r.sets;
      if (!r.converged_basis) sets.insert(sets.begin(), kPaperBasis);
      // The paper's way (Adams single pass, Figs. 2-3, the complete procedures) for the
      // runs with its basis and trim; the converged-basis twins and the coupled-trim runs
      // (a response per trim evaluation) use the default propagator method, which agrees
      // with the single pass on the same table within 2e-7 (docs/solvers.md).
      if ((!r.converged_basis && !r.coupled_trim) || r.tolerance_study)
        sets.insert(sets.begin(), kPaperMethod);
      sets.insert(sets.end(), overrides.begin(), overrides.end());
      Case c = Baseline(r.blade, sets);
      if (r.tolerance_study) {
        c.solution.ql_tolerance = std::max(1e-5, c.solution.tolerance);
        c.solution.ql_max_iterations = kToleranceStudyIterations;
      }
      return c;
    };
    SweepOptions so{.jobs = opt.jobs};
    if (opt.on_point)
      so.on_point = [&](const SweepPointResult& p) {
        // Loose tolerances are expected not to converge: a measured outcome (Fig. 3).
        opt.on_point(r.id + " " + p.point.Label(), p.result.ok() || r.tolerance_study);
      };
    r.result = RunSweep(load, r.spec, so);
    r.done = true;
    rep.summary_.analyses += static_cast<int>(r.result.points.size());
    // A coupled point without a trim solution is a result of the comparison (reported in
    // REPORT.md), not a failure of the reproduction.
    if (r.coupled_trim) rep.summary_.trim_failed += r.result.failed();
    else if (!r.tolerance_study) rep.summary_.failed += r.result.failed();
  }
  for (const char* family : kFamilies)
    for (const std::string suffix : {"", kConverged}) {
      const std::string id = family + suffix;
      const Run& base = runs.at(BladeName(family) + "-baseline" + suffix);
      const Run& offsets = runs.at(std::string(family) + "-offsets" + suffix);
      Run& f = runs[id];  // exists (not done) when not computed
      if (!base.done || !offsets.done) continue;
      f = AssembleFamily(family, base, offsets);
      f.id = id;
      f.converged_basis = base.converged_basis;
      // Files: "stiff-x_I.csv" (the paper's basis), "stiff-x_I_converged.csv".
      const std::string stem = std::string(family) + (suffix[0] ? "_converged" : "");
      rep.Csv(stem + ".csv", SweepExponentTable(f.spec, f.result));
      rep.Csv(stem + "_tip.csv", SweepTipTable(f.spec, f.result));
      rep.Csv(stem + "_points.csv", SweepPointTable(f.spec, f.result));
    }

  auto has = [&](const std::string& item) {
    return std::find(opt.items.begin(), opt.items.end(), item) != opt.items.end();
  };
  if (has("table1")) WriteTable1(rep, runs);
  if (has("fig1")) WriteFigure1(rep, runs.at("validation"), runs.at("validation-coupled"));
  if (has("fig2")) WriteFigure2(rep, runs);
  if (has("fig3")) WriteFigure3(rep, runs);
  WriteConvergence(rep, runs);
  bool heading = false;
  for (const Figure& f : Figures()) {
    if (!has(fmt::format("fig{}", f.number))) continue;
    if (!heading) rep.md_ += "## Figures 4 to 12: offsets of the centre of mass and aerodynamic centre\n\n";
    heading = true;
    const Run& r = runs.at(f.run);
    if (f.mode.empty()) TipFigure(rep, r, f);
    else ExponentFigure(rep, r, f);
    AddFindings(rep, runs, f);
    if (f.coupled_trim) CoupledTrimFigure(rep, runs, f);
  }
  WriteConclusions(rep, runs);
  WriteDifferences(rep, runs);

  rep.summary_.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Summary table first.
  const std::string& paper_basis = rep.paper_basis_;
  const std::string& converged_basis = rep.converged_basis_;
  const int elements = static_cast<int>(Baseline(BladeKind::kStiff, {}).blade.nodes.size()) - 1;
  std::string table = fmt::format(
      "| item | the paper | ours, the paper's basis | verdict | ours, converged basis | verdict "
      "|\n| --- | --- | --- | --- | --- | --- |\n");
  for (const Finding& f : rep.findings_) {
    const bool other = f.basis != paper_basis;
    table += fmt::format("| {} | {} | {}{} | {} | {}{} | {} |\n", f.item, f.claim.paper,
                         other ? "(" + f.basis + ") " : "", f.claim.ours, f.claim.verdict,
                         f.converged.ours.empty() || f.converged_basis == converged_basis
                             ? ""
                             : "(" + f.converged_basis + ") ",
                         f.converged.ours.empty() ? "-" : f.converged.ours,
                         f.converged.verdict.empty() ? "-" : f.converged.verdict);
    rep.summary_.verdicts.push_back({f.item, f.claim.verdict, f.claim.paper, f.converged.verdict});
  }
  const std::string rules =
      "How the verdicts are decided: a statement about stability is *reproduced* when it holds "
      "at every advance ratio of the figure (or, for an instability, when the real part "
      "crosses zero), *partly* when it holds at some (or the predicted instability stays "
      "within 0.005-0.01 per rev of neutral); a \"large\" or \"sharp\" increase of the tip "
      "torsion is a peak-to-peak ratio of at least 1.5 (partly: above 1.1); Table 1 is "
      "reproduced within the paper's own 11 % spread between its two programs (partly: 25 %). "
      "Each stability item is computed twice: with the paper's basis and with the converged "
      "default basis of `analyze` and `sweep`.\n\n";
  std::string head = fmt::format(
      "# Celi & Friedmann (1988) reproduced by rotoraero\n\n"
      "R. Celi and P. P. Friedmann, \"Rotor Blade Aeroelasticity in Forward Flight with an "
      "Implicit Aerodynamic Formulation\", AIAA Journal 26(12), 1988. Written by `rotoraero "
      "paper`: {} complete analyses (trim, quasilinearization, Floquet) in {:.1f} s on {} "
      "threads. The blades are the shipped baselines (`cases/stiff-inplane.toml`, "
      "`cases/soft-inplane.toml`): {} elements, the paper's basis ({}) and the converged one "
      "({}) of rotating coupled modes at the trim collective, γ = 5.5, σ = 0.07, C_T = 0.005, "
      "propulsive trim. Values the paper does not give (c/R, k_m, C_d0, flat-plate area) are "
      "our choices, listed in docs/theory.md. Every number below is computed by this run; the "
      "paper's numbers are quoted as such.\n\n"
      "## Summary: the paper's findings, and whether we reproduce them\n\n{}{}\n",
      rep.summary_.analyses, rep.summary_.seconds, rep.summary_.jobs, elements, paper_basis,
      converged_basis, rules, table);
  if (rep.summary_.no_gnuplot)
    head += "*gnuplot was not found: the data and the plot scripts (.gp) are written, the "
            "images are not.*\n\n";
  // SUMMARY.md: the table alone, with nothing that changes from run to run but the results
  // (no times), for the README (tests/verification/baselines/SUMMARY.md).
  WriteFileAtomic(opt.output / "SUMMARY.md",
                  fmt::format("# Celi & Friedmann (1988) by rotoraero: summary\n\n"
                              "Written by `rotoraero paper` (items: {}); the full report with "
                              "every number is its REPORT.md. The paper's basis: {}; the "
                              "converged basis: {}.\n\n{}{}\n",
                              [&] {
                                std::string l;
                                for (const auto& i : opt.items) l += (l.empty() ? "" : ", ") + i;
                                return l;
                              }(),
                              paper_basis, converged_basis, rules, table));
  rep.summary_.files.push_back(opt.output / "SUMMARY.md");
  WriteFileAtomic(opt.output / "REPORT.md", head + rep.md_);
  rep.summary_.files.insert(rep.summary_.files.begin(), opt.output / "REPORT.md");
  return rep.summary_;
}

}  // namespace rotoraero
