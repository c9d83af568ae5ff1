#include "study/paper_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <fmt/format.h>

#include "core/constants.h"
#include "core/format.h"
#include "study/sweep_output.h"

namespace rotoraero::paper {

namespace {

// How the runs' responses were computed: "propagator method", "single-pass integration".
std::string MethodName(const Run& r) {
  for (const SweepPointResult& p : r.result.points)
    return p.input.solution.method == SolutionMethod::kPropagator ? "propagator method"
                                                                  : "single-pass integration";
  return "no run";
}

// "ten" for 10 (up to twenty), digits beyond.
std::string Count(int n) {
  static const char* const kWords[] = {
      "no",       "one",     "two",     "three",     "four",     "five",     "six",
      "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",   "thirteen",
      "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};
  return n >= 0 && n <= 20 ? kWords[n] : std::to_string(n);
}

void ExponentFigure(Report& rep, const Run& run, const Figure& f) {
  const std::string name = fmt::format("fig{:02d}", f.number);
  PlotSpec ps{.title = fmt::format(
                  "Fig. {}: {}, {}", f.number,
                  run.blade == BladeKind::kStiff ? "stiff in-plane" : "soft in-plane", f.mode),
              .x = "mu",
              .x_axis = {"advance ratio μ", ""},
              .y_axis = {"real part of the exponent ζ (" + f.mode + ")", "1/rev"},
              .zero_line = true,
              .shade_unstable = true};
  for (double v : kOffsets)
    ps.series.push_back({"real",
                         {{run.key(), FormatOverrideValue(v)}, {"mode", f.mode}, {"primary", "1"}},
                         OffsetTitle(run, v)});
  rep.Plot(run.id + ".csv", ps, name);
  rep.md_ += fmt::format(
      "### Figure {}\n\n*{}* (data: `{}.csv`, rows with mode = {} and "
      "primary = 1)\n\n",
      f.number, f.caption, run.id, f.mode);
  rep.Image(name, fmt::format("Fig. {}", f.number));
  rep.md_ += "| μ |";
  for (double v : kOffsets) rep.md_ += fmt::format(" {} |", OffsetTitle(run, v));
  rep.md_ += "\n| --- |";
  for (size_t i = 0; i < kOffsets.size(); ++i) rep.md_ += " --- |";
  rep.md_ += "\n";
  for (double mu : FigureMu()) {
    rep.md_ += fmt::format("| {} |", FormatDouble(mu));
    for (double v : kOffsets) rep.md_ += fmt::format(" {} |", Fixed(run.Zeta(v, mu, f.mode), 5));
    rep.md_ += "\n";
  }
  rep.md_ += "\n";
}

void TipFigure(Report& rep, const Run& run, const Figure& f) {
  const std::string name = fmt::format("fig{:02d}", f.number);
  PlotSpec ps = TipTorsionPlot(fmt::format(
      "Fig. {}: {}, tip torsion at μ = {}", f.number,
      run.blade == BladeKind::kStiff ? "stiff in-plane" : "soft in-plane", FormatDouble(f.tip_mu)));
  for (double v : kOffsets)
    ps.series.push_back({"torsion_deg",
                         {{run.key(), FormatOverrideValue(v)}, {"mu", FormatDouble(f.tip_mu)}},
                         OffsetTitle(run, v),
                         SeriesStyle::kLines});
  rep.Plot(run.id + "_tip.csv", ps, name);
  rep.md_ += fmt::format("### Figure {}\n\n*{}* (data: `{}_tip.csv`, rows with mu = {})\n\n",
                         f.number, f.caption, run.id, FormatDouble(f.tip_mu));
  rep.Image(name, fmt::format("Fig. {}", f.number));
  rep.md_ +=
      "| configuration | tip torsion min (deg) | max (deg) | peak to peak (deg) |\n"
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
      t.AddRow({mu, FormatOverrideValue(x), f.mode, za, zb, std::int64_t{ok ? 1 : 0}, theta0(pr),
                theta0(pc)});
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
  PlotSpec ps{.title = fmt::format(
                  "Fig. {}: {}, {}, rigid and coupled trim", f.number,
                  c.blade == BladeKind::kStiff ? "stiff in-plane" : "soft in-plane", f.mode),
              .x = "mu",
              .x_axis = {"advance ratio μ", ""},
              .y_axis = {"real part of the exponent ζ (" + f.mode + ")", "1/rev"},
              .zero_line = true,
              .shade_unstable = true};
  for (const char* trim : {"rigid", "coupled"})
    for (double v : kOffsets)
      ps.series.push_back({trim,
                           {{key, FormatOverrideValue(v)}},
                           fmt::format("{}, {} trim", OffsetTitle(c, v), trim),
                           trim[0] == 'r' ? SeriesStyle::kLinesPoints : SeriesStyle::kDashed});
  rep.Plot(name + ".csv", ps, name);
  rep.md_ += fmt::format(
      "**Fig. {} under the coupled trim** (`trim.type = \"coupled\"`, docs/theory.md; {}, μ = "
      "{}, a coarser grid than the figure's because a coupled point costs several rigid ones; "
      "the {}, the rigid runs the {} (docs/solvers.md); data: `{}.csv`, `coupled_ok` "
      "= 0 and `coupled` = nan where the coupled trim has no solution).\n\n",
      f.number, c.BasisName(), MuList(kCoupledMu), MethodName(c), MethodName(rigid), name);
  rep.Image(name, fmt::format("Fig. {}, rigid and coupled trim", f.number));
  rep.md_ += fmt::format("{} of {} coupled points have no trim solution{}.\n\n", failed, a.size(),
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
      rep.md_ += fmt::format(
          "  **Rigid trim, the {} points the coupled trim solves:** {} "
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
  rep.md_ += d.at < 0 ? "- **Change between the trims:** no point has both values.\n\n"
                      : fmt::format(
                            "- **Change between the trims:** ζ ({}) moves by up to {:.5f} per "
                            "rev from the rigid to the coupled trim ({}, μ = {}: {} and {}), "
                            "over the {} points with both values.\n\n",
                            f.mode, d.largest, OffsetTitle(c, where[d.at].first),
                            FormatDouble(where[d.at].second), Fixed(a[d.at], 5), Fixed(b[d.at], 5),
                            d.compared);
}

// Table 1 on one run (at the what-if `value` of its varied key, 0 without): our real

}  // namespace

void WriteTable1(Report& rep, const std::map<std::string, Run>& runs) {
  const Run& v = runs.at("validation");
  const Run& vc = runs.at(std::string("validation") + kConverged);
  const SweepPointResult* p = v.At(0, kTable1Mu);
  const Table1Values ours = Table1Of(v), conv = Table1Of(vc);
  rep.md_ += fmt::format("## Table 1: validation, stiff in-plane, μ = {}, {}\n\n",
                         FormatDouble(kTable1Mu), v.BasisName());
  CsvTable t({"mode", "ours", "paper_A", "paper_B", "ours_vs_A", "ours_vs_B", "ours_converged"});
  rep.md_ += fmt::format(
      "| mode | ours | paper (A) present work | paper (B) Ref. 22 | ours vs (A) | ours vs (B) | "
      "ours, {} |\n| --- | --- | --- | --- | --- | --- | --- |\n",
      vc.BasisName());
  for (size_t i = 0; i < std::size(kTable1); ++i) {
    const PaperExponent& e = kTable1[i];
    const double z = ours.zeta[i], db = (z - e.b) / std::abs(e.b);
    t.AddRow({std::string(e.mode), z, e.a, e.b, ours.diff[i], db, conv.zeta[i]});
    rep.md_ += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", e.mode, Fixed(z, 5), e.a, e.b,
                           SignedPercent(ours.diff[i]), SignedPercent(db), Fixed(conv.zeta[i], 5));
  }
  rep.Csv("table1.csv", t);
  rep.md_ += "\n";
  if (p && p->result.ok()) {
    rep.md_ +=
        "All our exponents at this point (per rev):\n\n| mode | real | imag |\n| --- | --- "
        "| --- |\n";
    for (const IdentifiedMode& m : p->result.modes)
      rep.md_ += fmt::format("| {} | {} | {} |\n", m.label.empty() ? "?" : m.label,
                             Fixed(m.zeta, 5), Fixed(m.omega, 4));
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
      vc.BasisName(), pa.flap, Fixed(ours.sums.flap, 4), Ratio(pa.flap, ours.sums.flap),
      Fixed(conv.sums.flap, 4), pa.lag, Fixed(ours.sums.lag, 4), Ratio(pa.lag, ours.sums.lag),
      Fixed(conv.sums.lag, 4), pa.torsion, Fixed(ours.sums.torsion, 4),
      Ratio(pa.torsion, ours.sums.torsion), Fixed(conv.sums.torsion, 4));

  // What-if: values the paper does not give, one at a time (the baseline is unchanged).
  CsvTable w({"key", "value", "mode", "real", "ours_vs_A"});
  std::string rows = fmt::format(
      "| ours (baseline) | {} | {} | {} | {} |\n",
      [&] {
        std::string z;
        for (double x : ours.zeta) z += Fixed(x, 5) + " / ";
        return z.substr(0, z.size() - 3);
      }(),
      Ratio(pa.torsion, ours.sums.torsion), Ratio(pa.flap, ours.sums.flap), PctRange(ours));
  std::string closest;
  double closest_mean = ours.mean;
  for (const WhatIf& wi : WhatIfs()) {
    const Run& r = runs.at(std::string("whatif-") + wi.key);
    if (!r.done) continue;
    for (double x : wi.values) {
      const Table1Values tv = Table1Of(r, x);
      std::string z;
      for (size_t i = 0; i < tv.zeta.size(); ++i) {
        z += Fixed(tv.zeta[i], 5) + (i + 1 < tv.zeta.size() ? " / " : "");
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
                 : fmt::format(
                       "Of these, {} brings the table closest to the paper's column (A): "
                       "mean difference {:.0f} % against {:.0f} % for ours.\n\n",
                       closest, 100 * closest_mean, 100 * ours.mean);
  rep.table1_closest_ = closest;
}

void WriteFigure1(Report& rep, const Run& v, const Run& vc) {
  CsvTable t({"psi_deg", "uncoupled", "coupled"});
  const SweepPointResult* a = v.At(0, kTable1Mu);
  const SweepPointResult* b = vc.At(0, kTable1Mu);
  if (!a || !b || a->result.tip.psi_deg.empty() || b->result.tip.psi_deg.empty()) {
    rep.md_ += "## Figure 1\n\nNo response: the validation run failed.\n\n";
    return;
  }
  const TipResponse& ta = a->result.tip;
  for (size_t i = 0; i < ta.psi_deg.size(); ++i)
    t.AddRow({ta.psi_deg[i], ta.torsion_deg[i], b->result.tip.torsion_deg[i]});
  rep.Csv("fig01.csv", t);
  PlotSpec ps = TipTorsionPlot("Fig. 1: validation, stiff in-plane, tip torsion at μ = " +
                               FormatDouble(kTable1Mu));
  ps.series.push_back({"uncoupled", {}, v.BasisName(), SeriesStyle::kLines});
  ps.series.push_back({"coupled", {}, vc.BasisName(), SeriesStyle::kDashed});
  rep.Plot("fig01.csv", ps, "fig01");
  auto range = [](const std::vector<double>& x) {
    return std::make_pair(*std::min_element(x.begin(), x.end()),
                          *std::max_element(x.begin(), x.end()));
  };
  auto [lo, hi] = range(ta.torsion_deg);
  auto [lo6, hi6] = range(b->result.tip.torsion_deg);
  rep.md_ += fmt::format("## Figure 1: validation, tip torsion, stiff in-plane, μ = {}\n\n",
                         FormatDouble(kTable1Mu));
  rep.Image("fig01", "Fig. 1");
  rep.md_ += fmt::format(
      "Our tip torsion lies between {:.3f} and {:.3f} deg with the paper's validation basis "
      "({}), and between {:.3f} and {:.3f} deg with {}. The paper shows its two programs' curves "
      "(GFEM and GG) agreeing "
      "closely; their values are not given in the text, so we cannot compare numbers. "
      "**Verdict: not comparable numerically** (shape only, from the printed figure).\n\n",
      lo, hi, v.BasisName(), lo6, hi6, vc.BasisName());
  rep.findings_.push_back(
      {"Fig. 1",
       {kFigure1Statement, fmt::format("tip torsion {:.2f} to {:.2f} deg.", lo, hi),
        "not comparable (no numbers in the paper's text)"},
       v.BasisName(),
       {},
       ""});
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
              .x = "index",
              .x_axis = {"phase", ""},
              .y_axis = {"share of CPU time", "%"},
              .x_tic_labels = "phase",
              .y_min = 0.0};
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
      "**Paper:** {} **Ours:** the integrator, Floquet and quasilinearization bookkeeping take "
      "{:.0f} % and the aerodynamic terms {:.0f} %. Per quasilinearization iteration the "
      "model was evaluated {:.0f} times on average while the integrator made {:.0f} "
      "right-hand-side evaluations of the {}-state system and its {}x{} transition matrix "
      "({} equations in the single pass): {}, and the Jacobians are {}; the implicit operator "
      "evaluates linear and nonlinear structural terms together (one phase). **Verdict: {}.**"
      "\n\n",
      kFigure2Text, 100 * solver, 100 * aero, static_cast<double>(mevals) * per_it,
      static_cast<double>(fevals) * per_it, states, states, states, states * states + states,
      tabulation, automatic ? "exact (automatic differentiation)" : "finite differences", verdict);
  rep.findings_.push_back(
      {"Fig. 2",
       {kFigure2Statement,
        fmt::format("integrator, Floquet and bookkeeping: {:.0f} %; aerodynamic terms: {:.0f} %.",
                    100 * solver, 100 * aero),
        verdict},
       runs.at(kFigureRuns[0]).BasisName(),
       {},
       ""});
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
              .x = "e_R",
              .x_axis = {"relative error bound e_R (= e_A)", ""},
              .y_axis = {"function evaluations per iteration", ""},
              .x_log = true,
              .y_min = 0.0};
  ps.series.push_back({"min", {}, "minimum"});
  ps.series.push_back({"mean", {}, "average"});
  ps.series.push_back({"max", {}, "maximum"});
  rep.Plot("fig03.csv", ps, "fig03");
  rep.md_ += "## Figure 3: function evaluations per iteration against e_R\n\n";
  rep.Image("fig03", "Fig. 3");
  rep.md_ += fmt::format(
      "Both baselines at μ = {} with CVODE Adams at e_R = e_A, quasilinearization tolerance "
      "max({}, e_R), at most {} iterations. One evaluation is one right-hand side of Eq. "
      "(6) or Eq. (11), as in the paper. *max |Δζ|* is the largest change of a labelled "
      "real part against e_R = {} (point by point), taken from the last linearization when "
      "the iteration did not converge.\n\n| e_R | min | average | max | "
      "iterations | converged | max abs Δζ |\n| --- | --- | --- | --- | --- | --- | --- |\n{}\n",
      MuList(kProcedureMu), FormatCompact(kToleranceStudyQlFloor), kToleranceStudyIterations,
      FormatDouble(kTolerances.back()), rows);
  const ToleranceVerdictResult v = ToleranceVerdict(stats);
  const double default_tolerance = SolutionOptions{}.tolerance;
  std::string ours = v.falls ? "the count falls as e_R is relaxed, as in the paper"
                             : "the count does not fall steadily as e_R is relaxed";
  ours += fmt::format(
      "; at e_R = {} {} of {} runs converge and the real parts move by up to "
      "{:.1e} per rev (we call that acceptable when most runs converge and "
      "|Δζ| ≤ {})",
      FormatDouble(loose.tolerance), loose.converged, loose.runs, loose.max_dzeta,
      kAcceptableDzeta);
  ours += v.acceptable ? ", so the accuracy claim holds" : ", so the accuracy claim does not hold";
  if (loose.converged < loose.runs) {
    // How the runs that do not converge end: at the iteration limit, or failed.
    int at_limit = 0;
    for (const Run* r : {&rs, &rf})
      for (const SweepPointResult& p : r->result.points)
        if (Same(p.point.values[0].value, loose.tolerance) && !p.result.ok() &&
            p.result.response.iterations() >= kToleranceStudyIterations)
          ++at_limit;
    ours += fmt::format(
        " ({} of the {} that do not converge stop at the {}-iteration limit; a "
        "loose tolerance lets the global error of the small modal coordinates "
        "exceed the quasilinearization tolerance: docs/solvers.md)",
        at_limit, loose.runs - loose.converged, kToleranceStudyIterations);
  }
  rep.md_ +=
      fmt::format("**Paper:** {} **Ours:** {}. Our default is e_R = {}. **Verdict: {}.**\n\n",
                  kFigure3Text, ours, FormatDouble(default_tolerance), v.verdict);
  rep.findings_.push_back({"Fig. 3",
                           {kFigure3Statement, loosest + ".", v.verdict},
                           runs.at("tolerance-stiff").BasisName(),
                           {},
                           ""});
}

void WriteConvergence(Report& rep, const std::map<std::string, Run>& runs) {
  std::string rows;
  ConvergenceStats st{.min_iterations = 1 << 30};
  int configurations = 0;
  // Iterations until the response changes by less than kLooseChange: a looser test,
  // closer to what a 1988 code could afford.
  constexpr double kLooseChange = 1e-3;
  int loose_total = 0, loose_mn = 1 << 30, loose_mx = 0;
  for (const char* id : kFamilies) {
    const Run& r = runs.at(id);
    if (!r.done) continue;
    for (double v : kOffsets) {
      // The baseline once per blade.
      if (v == 0.0 && r.short_key() == "x_A" && runs.at(BladeName(r.id) + "-x_I").done) continue;
      ++configurations;
      rows += fmt::format("| {} | {} |", r.blade == BladeKind::kStiff ? "stiff" : "soft",
                          v == 0.0 ? "baseline" : OffsetTitle(r, v));
      for (double mu : kProcedureMu) {
        const SweepPointResult* p = r.At(v, mu);
        const int its = p ? p->result.response.iterations() : 0;
        const bool good = p && p->result.ok();
        ++st.runs;
        st.converged += good;
        st.total += its;
        st.min_iterations = std::min(st.min_iterations, its);
        st.max_iterations = std::max(st.max_iterations, its);
        if (p) {
          const auto& h = p->result.response.history;
          int k = 0;
          while (k < static_cast<int>(h.size()) && !(h[k].response_change < kLooseChange)) ++k;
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
  if (st.runs == 0) return;
  const int nmu = static_cast<int>(kProcedureMu.size());
  const int forward = static_cast<int>(
      std::count_if(kProcedureMu.begin(), kProcedureMu.end(), [](double m) { return m > 0; }));
  std::string head = "| blade | configuration |", rule = "| --- | --- |";
  for (double mu : kProcedureMu) {
    head += fmt::format(" {}{} |", mu == kProcedureMu.front() ? "μ = " : "", FormatDouble(mu));
    rule += " --- |";
  }
  rep.md_ += fmt::format(
      "## Convergence: the complete quasilinearization procedures\n\n"
      "Iterations to convergence, from the rigid blade (q = 0) as in the paper, for each "
      "distinct configuration of Figs. 4-12 in hover and at {} advance ratios. The figures "
      "show {} distinct configurations (the baseline appears in both the x_I and the x_A "
      "families); the paper speaks of {}, and of {} procedures, though {} "
      "configurations at {} advance ratios would be {}.\n\n{}\n{}\n{}\n",
      Count(forward), Count(configurations), Count(kConvergence.configurations),
      kConvergence.procedures, Count(kConvergence.configurations), Count(nmu),
      kConvergence.configurations * nmu, head, rule, rows);
  const Claim paper_basis = ConvergenceClaim(st);
  rep.md_ += fmt::format(
      "**Paper:** {} **Ours:** {} of {} converged, in {} to {} iterations "
      "({} in all, {:.1f} on average). Our count includes the last, confirming iteration, and "
      "our stopping test (relative response change and exponent change below {}) is "
      "probably tighter than the paper's: stopping at the first iteration whose response "
      "changes by less than {} would take {} to {} iterations ({} in all). **Verdict: {}.**"
      "\n\n",
      kConvergenceText, st.converged, st.runs, st.min_iterations, st.max_iterations, st.total,
      st.mean(), FormatDouble(SolutionOptions{}.ql_tolerance), FormatCompact(kLooseChange),
      loose_mn, loose_mx, loose_total,
      st.converged == st.runs ? fmt::format("reproduced (convergence in every case; {})",
                                            IterationComparison(st.mean()))
                              : "not reproduced");
  // The same procedures with the converged basis.
  ConvergenceStats cs{.min_iterations = 1 << 30};
  for (const char* id : kFamilies) {
    const Run& r = runs.at(id + std::string(kConverged));
    if (!r.done) continue;
    for (double v : kOffsets) {
      if (v == 0.0 && r.short_key() == "x_A") continue;  // the baseline once per blade
      for (double mu : kProcedureMu) {
        const SweepPointResult* p = r.At(v, mu);
        if (!p) continue;
        ++cs.runs;
        cs.converged += p->result.ok();
        cs.total += p->result.response.iterations();
        cs.min_iterations = std::min(cs.min_iterations, p->result.response.iterations());
        cs.max_iterations = std::max(cs.max_iterations, p->result.response.iterations());
      }
    }
  }
  const Run& c0 = runs.at(kFamilies[0] + std::string(kConverged));
  rep.findings_.push_back({"Convergence", paper_basis, runs.at(kFamilies[0]).BasisName(),
                           cs.runs ? ConvergenceClaim(cs) : Claim{},
                           cs.runs ? c0.BasisName() : ""});
  if (cs.runs)
    rep.md_ +=
        fmt::format("With {}: {} of {} converge, in {} to {} iterations.\n\n", c0.BasisName(),
                    cs.converged, cs.runs, cs.min_iterations, cs.max_iterations);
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
        which, Fixed(ah, 5), Fixed(be, 5), bp);
    if (c.done()) {
      auto [ah2, be2, which2] = sign(c);
      s += fmt::format("; {} and {} ({}: the AC {} the EA)", Fixed(ah2, 5), Fixed(be2, 5), bc,
                       which2);
    }
    rep.md_ += s + ".\n";
    // Near-neutral modes: the figures' modes whose largest real part is within the band.
    std::string near;
    int listed = 0, sign_differs = 0;  // of the near-neutral ones: zeta >= 0 in one basis only
    struct Item {
      Families::Which run;
      double value;
      const char* mode;
    };
    using F = Families;
    const Item items[] = {
        {F::kSi, -0.05, "lag1"},     {F::kSi, 0, "lag1"},       {F::kSi, 0.05, "lag1"},
        {F::kSa, -0.05, "lag1"},     {F::kSa, 0.05, "lag1"},    {F::kSi, -0.05, "torsion1"},
        {F::kFi, -0.05, "torsion1"}, {F::kFi, 0, "torsion1"},   {F::kFi, 0.05, "torsion1"},
        {F::kFa, -0.05, "torsion1"}, {F::kFa, 0.05, "torsion1"}};
    for (const Item& it : items) {
      const Run& r = p.Get(it.run);
      const double z = r.MaxAndOnset(it.value, it.mode).first;
      const double zc = c.done() ? c.Get(it.run).MaxAndOnset(it.value, it.mode).first : kNan;
      if (!(std::abs(z) < kNeutralBand) && !(std::abs(zc) < kNeutralBand)) continue;
      near += fmt::format("{} blade, {}, {}: {} ({}), {} ({}); ", BladeName(r.id),
                          OffsetTitle(r, it.value), it.mode, Fixed(z, 5), bp, Fixed(zc, 5), bc);
      ++listed;
      if (std::isfinite(z) && std::isfinite(zc) && (z >= 0) != (zc >= 0)) ++sign_differs;
    }
    rep.md_ += near.empty()
                   ? fmt::format(
                         "- **Near-neutral modes.** No mode of the figures has its "
                         "largest real part within {} per rev of neutral.\n",
                         kNeutralBand)
                   : fmt::format(
                         "- **Near-neutral modes.** Largest real part over μ ≤ 0.5 within {} "
                         "per rev of neutral: {}{}; so close to neutral, whether they cross "
                         "zero may also depend on values the paper does not give (k_m, C_d0, "
                         "the flat-plate area and the trim's H-force).\n",
                         kNeutralBand, near,
                         sign_differs == 0
                             ? std::string(listed == 1 ? "its sign is the same with both bases"
                                                       : "the sign of each is the same with "
                                                         "both bases")
                             : fmt::format("{} of these {} {} unstable with one basis only",
                                           sign_differs, listed, sign_differs == 1 ? "is" : "are"));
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
                                Fixed(a.Zeta(x, mu, f.mode), 5), Fixed(b.Zeta(x, mu, f.mode), 5));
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

void WriteOffsetFigure(Report& rep, const std::map<std::string, Run>& runs, const Figure& f) {
  const Run& r = runs.at(f.run);
  if (f.mode.empty())
    TipFigure(rep, r, f);
  else
    ExponentFigure(rep, r, f);
  AddFindings(rep, runs, f);
  if (f.coupled_trim) CoupledTrimFigure(rep, runs, f);
}

void WriteReportFiles(Report& rep, const std::vector<std::string>& items, const Case& stiff) {
  const PaperOptions& opt = rep.opt_;
  // Summary table first.
  const std::string& paper_basis = rep.paper_basis_;
  const std::string& converged_basis = rep.converged_basis_;
  const int elements = static_cast<int>(stiff.blade.nodes.size()) - 1;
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
  const std::string rules = VerdictRules();
  std::string head = fmt::format(
      "# Celi & Friedmann (1988) reproduced by rotoraero\n\n"
      "R. Celi and P. P. Friedmann, \"Rotor Blade Aeroelasticity in Forward Flight with an "
      "Implicit Aerodynamic Formulation\", AIAA Journal 26(12), 1988. Written by `rotoraero "
      "paper`: {} complete analyses (trim, quasilinearization, Floquet) in {:.1f} s on {} "
      "threads. The blades are the shipped baselines (`cases/stiff-inplane.toml`, "
      "`cases/soft-inplane.toml`): {} elements, the paper's basis ({}) and the converged one "
      "({}) of rotating coupled modes at the trim collective, γ = {}, σ = {}, C_T = {}, "
      "{}. Values the paper does not give (c/R, k_m, C_d0, flat-plate area) are "
      "our choices, listed in docs/theory.md. Every number below is computed by this run; the "
      "paper's numbers are quoted as such.\n\n"
      "## Summary: the paper's findings, and whether we reproduce them\n\n{}{}\n",
      rep.summary_.analyses, rep.summary_.seconds, rep.summary_.jobs, elements, paper_basis,
      converged_basis, FormatDouble(stiff.rotor.lock_number), FormatDouble(stiff.rotor.solidity),
      FormatDouble(stiff.rotor.thrust_coefficient),
      stiff.trim.type == TrimType::kPropulsive ? "propulsive trim" : "not the paper's trim", rules,
      table);
  if (rep.summary_.no_gnuplot)
    head +=
        "*gnuplot was not found: the data and the plot scripts (.gp) are written, the "
        "images are not.*\n\n";
  // SUMMARY.md: the table alone, with nothing that changes from run to run but the results
  // (no times), for the README (tests/verification/baselines/SUMMARY.md).
  WriteFileAtomic(opt.output / "SUMMARY.md",
                  fmt::format(
                      "# Celi & Friedmann (1988) by rotoraero: summary\n\n"
                      "Written by `rotoraero paper` (items: {}); the full report with "
                      "every number is its REPORT.md. The paper's basis: {}; the "
                      "converged basis: {}.\n\n{}{}\n",
                      [&] {
                        std::string l;
                        for (const auto& i : items) l += (l.empty() ? "" : ", ") + i;
                        return l;
                      }(),
                      paper_basis, converged_basis, rules, table));
  rep.summary_.files.push_back(opt.output / "SUMMARY.md");
  WriteFileAtomic(opt.output / "REPORT.md", head + rep.md_);
  rep.summary_.files.insert(rep.summary_.files.begin(), opt.output / "REPORT.md");
}

}  // namespace rotoraero::paper
