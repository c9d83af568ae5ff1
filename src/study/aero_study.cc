// `rotoraero aero-study`: the variants' sweeps of study/aero_study.h and their report.
#include "study/aero_study.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <system_error>

#include <fmt/format.h>

#include "core/error.h"
#include "core/format.h"
#include "io/plot.h"
#include "io/progress.h"
#include "io/sweep_spec.h"
#include "io/table_writer.h"
#include "study/baseline_cases.h"
#include "study/paper_claims.h"
#include "study/paper_runs.h"

namespace rotoraero {

namespace fs = std::filesystem;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
// The tip Mach number of the compressible variants: a typical hover tip Mach number of
// a helicopter rotor (0.6-0.65), the same for both so they compare with each other.
constexpr const char* kTipMach = "0.6";
// The advance ratio the report's sentences are written at first (the example
// and the paper's Figs. 5 and 7), or the grid's nearest; then the grid's largest.
constexpr double kReportMu = 0.3;
// The mode families of the CSV columns and the plots.
constexpr const char* kFamilies[] = {"flap", "lag", "torsion"};

std::string F5(double x) { return Fixed(x, 5); }

// "lag1" -> "lag".
std::string FamilyOf(const IdentifiedMode& m) {
  if (!m.type.empty()) return m.type;
  std::string s = m.label;
  while (!s.empty() && std::isdigit(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

// A TOML literal string for a path (no escapes inside '...'), or a basic string.
std::string TomlString(const std::string& s) {
  if (s.find('\'') == std::string::npos && s.find('\n') == std::string::npos) return "'" + s + "'";
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string OverridesText(const std::vector<std::string>& overrides) {
  if (overrides.empty()) return "(none)";
  std::vector<std::string> shown;
  const std::string table = "aero.table=";
  for (const std::string& o : overrides) {
    if (o.rfind(table, 0) != 0 || o.size() < table.size() + 2) {
      shown.push_back(o);
      continue;
    }
    const std::string path = o.substr(table.size() + 1, o.size() - table.size() - 2);
    shown.push_back(table + TomlString(path.substr(path.find_last_of('/') + 1)));
  }
  return fmt::format("`{}`", fmt::join(shown, "`, `"));
}

namespace {

const SweepPointResult* PointAt(const AeroStudyRun& r, double mu) {
  for (const SweepPointResult& p : r.sweep.points)
    if (paper::Same(p.result.mu, mu)) return &p;
  return nullptr;
}

// Real part of the label `mode` at `mu`, nan if not run, failed or absent.
double ZetaAt(const AeroStudyRun& r, double mu, const std::string& mode) {
  const SweepPointResult* p = PointAt(r, mu);
  if (!p || !p->result.ok()) return kNan;
  const AeroStudyExponent e = LeastDamped(p->result, mode, true);
  return e.mode.empty() ? kNan : e.real;
}

// "not_converged (iteration_limit): message" of a failed point.
std::string Termination(const AnalysisResult& r) {
  const SolverSummary& s = r.status();
  return fmt::format("{} ({}){}", TerminationName(s.termination), ReasonName(s.reason),
                     r.failure.empty() ? "" : ": " + r.failure);
}

// The cell of the report's table: the number, or why there is none.
std::string Cell(const AeroStudyRun& r, double mu, const std::string& mode) {
  const SweepPointResult* p = PointAt(r, mu);
  if (!p) return "-";
  if (!p->result.ok())
    return fmt::format("failed: {}", TerminationName(p->result.status().termination));
  const double z = ZetaAt(r, mu, mode);
  return std::isfinite(z) ? F5(z) : "no " + mode;
}

std::string MuText(double mu) { return FormatDouble(mu); }

CsvTable BladeTable(const AeroStudyBlade& b, const std::vector<const AeroStudyRun*>& runs,
                    const std::vector<double>& mu) {
  std::vector<std::string> cols = {
      "variant",       "mu", "ok", "termination", "reason", "iterations", b.mode + "_real",
      b.mode + "_imag"};
  for (const char* f : kFamilies)
    for (const char* part : {"_mode", "_real", "_imag"}) cols.push_back(std::string(f) + part);
  cols.push_back("failure");
  cols.push_back("variant_name");  // last: a name with a comma is a quoted field
  CsvTable t(cols);
  for (const AeroStudyRun* r : runs)
    for (double m : mu) {
      std::vector<TableCell> row = {r->variant.id, m};
      const SweepPointResult* p = PointAt(*r, m);
      if (!p) {  // the variant was not run
        row.insert(row.end(), {std::int64_t{0}, std::string("not_run"), std::string("input_error"),
                               std::int64_t{0}, kNan, kNan});
        for (size_t i = 0; i < std::size(kFamilies); ++i)
          row.insert(row.end(), {std::string(), kNan, kNan});
        row.push_back(r->not_run);
      } else {
        const AnalysisResult& a = p->result;
        const SolverSummary& s = a.status();
        row.insert(row.end(),
                   {std::int64_t{a.ok() ? 1 : 0}, std::string(TerminationName(s.termination)),
                    std::string(ReasonName(s.reason)), std::int64_t{a.response.iterations()}});
        const AeroStudyExponent fig = a.ok() ? LeastDamped(a, b.mode, true) : AeroStudyExponent{};
        row.insert(row.end(),
                   {fig.mode.empty() ? kNan : fig.real, fig.mode.empty() ? kNan : fig.imag});
        for (const char* f : kFamilies) {
          const AeroStudyExponent e = a.ok() ? LeastDamped(a, f) : AeroStudyExponent{};
          row.insert(row.end(),
                     {e.mode, e.mode.empty() ? kNan : e.real, e.mode.empty() ? kNan : e.imag});
        }
        row.push_back(a.ok() ? std::string() : a.failure);
      }
      row.push_back(r->variant.name);
      t.AddRow(std::move(row));
    }
  return t;
}

// First mu of the grid with zeta >= 0 ("none in the range" if none); nan points skipped.
std::string Onset(const AeroStudyRun& r, const std::vector<double>& mu, const std::string& mode) {
  bool any = false;
  for (double m : mu) {
    const double z = ZetaAt(r, m, mode);
    any = any || std::isfinite(z);
    if (std::isfinite(z) && z >= 0) return fmt::format("at μ = {}", MuText(m));
  }
  return any ? "nowhere in the range" : "nowhere known (no converged point)";
}

std::string Direction(double from, double to) {
  if (to == from) return "unchanged";
  return to < from ? "more damped" : "less damped";
}

// The sentences comparing `v` with the reference `ref` on blade `b`.
std::string Compare(const AeroStudyBlade& b, const AeroStudyRun& ref, const AeroStudyRun& v,
                    const std::vector<double>& mu, const std::vector<double>& report_mu) {
  std::string s = fmt::format("- **{}** ({}).", v.variant.name, OverridesText(v.variant.overrides));
  if (!v.not_run.empty()) return s + fmt::format(" Not run: {}\n", v.not_run);
  for (double m : report_mu) {
    const SweepPointResult* pr = PointAt(ref, m);
    const SweepPointResult* pv = PointAt(v, m);
    if (!pr || !pv) continue;
    if (!pv->result.ok()) {
      s += fmt::format(" At μ = {} its analysis failed ({}).", MuText(m), Termination(pv->result));
      continue;
    }
    if (!pr->result.ok()) {
      s += fmt::format(" At μ = {} the reference's analysis failed ({}).", MuText(m),
                       Termination(pr->result));
      continue;
    }
    const double a = ZetaAt(ref, m, b.mode), c = ZetaAt(v, m, b.mode);
    if (!std::isfinite(a) || !std::isfinite(c)) {
      s += fmt::format(" At μ = {} one of the two has no {} exponent.", MuText(m), b.mode);
      continue;
    }
    s += fmt::format(
        " At μ = {} it moves the real part of the {} exponent of the {} from {} to {} 1/rev "
        "({}, {}).",
        MuText(m), b.mode, b.title, F5(a), F5(c), Fixed(c - a, 5, true), Direction(a, c));
  }
  // The largest change over the grid, where both converged.
  double best = kNan, best_mu = kNan;
  int both = 0;
  for (double m : mu) {
    const double a = ZetaAt(ref, m, b.mode), c = ZetaAt(v, m, b.mode);
    if (!std::isfinite(a) || !std::isfinite(c)) continue;
    ++both;
    if (!(std::abs(c - a) <= std::abs(best))) {
      best = c - a;
      best_mu = m;
    }
  }
  if (both > 0)
    s += fmt::format(
        " Over the {} advance ratios where both converged, its largest change of the {} real "
        "part is {} 1/rev, at μ = {}.",
        both, b.mode, Fixed(best, 5, true), MuText(best_mu));
  s += fmt::format(" The {} exponent reaches ζ ≥ 0 {} with the reference and {} with this model.",
                   b.mode, Onset(ref, mu, b.mode), Onset(v, mu, b.mode));
  // The least damped exponent of each family at the first report mu.
  if (!report_mu.empty()) {
    const double m = report_mu.front();
    const SweepPointResult* pr = PointAt(ref, m);
    const SweepPointResult* pv = PointAt(v, m);
    if (pr && pv && pr->result.ok() && pv->result.ok()) {
      std::vector<std::string> parts;
      for (const char* f : kFamilies) {
        const AeroStudyExponent a = LeastDamped(pr->result, f), c = LeastDamped(pv->result, f);
        if (a.mode.empty() || c.mode.empty()) continue;
        parts.push_back(fmt::format("{} {} → {} {}", a.mode, F5(a.real), c.mode, F5(c.real)));
      }
      if (!parts.empty())
        s += fmt::format(" Least damped of each family at μ = {} (reference → this model): {}.",
                         MuText(m), fmt::join(parts, "; "));
    }
  }
  std::vector<std::string> failed;
  for (const SweepPointResult& p : v.sweep.points)
    if (!p.result.ok())
      failed.push_back(fmt::format("μ = {}: {}", MuText(p.result.mu), Termination(p.result)));
  if (!failed.empty())
    s +=
        fmt::format(" Failed points (no value in the data or plots): {}.", fmt::join(failed, "; "));
  return s + "\n";
}

std::string SweepStatus(const AeroStudyRun& r) {
  if (!r.not_run.empty()) return "not run";
  return fmt::format("{} of {} converged, {}", r.sweep.points.size() - r.sweep.failed(),
                     r.sweep.points.size(), FormatDuration(r.sweep.seconds));
}

}  // namespace

std::vector<AeroVariant> DefaultAeroVariants(const std::optional<fs::path>& cases_dir) {
  const std::string mach = std::string("rotor.tip_mach=") + kTipMach;
  std::string table, unavailable;
  try {
    table = FindAirfoilTable("naca0012.c81", cases_dir).string();
  } catch (const InputError& e) {
    if (cases_dir) throw;
    table = "naca0012.c81";
    unavailable = e.what();
  }
  return {
      {"quasi-steady", "quasi-steady (paper)", {}},
      {"naca0012",
       fmt::format("NACA 0012, M_tip {}", kTipMach),
       {"aero.model=table", "aero.table=" + TomlString(table), mach},
       unavailable},
      {"prandtl-glauert",
       fmt::format("quasi-steady + Prandtl-Glauert, M_tip {}", kTipMach),
       {"aero.prandtl_glauert=true", mach}},
      {"drees", "Drees linear inflow", {"inflow.model=linear"}},
      {"pitt-peters", "Pitt-Peters dynamic inflow", {"inflow.model=dynamic"}},
  };
}

fs::path FindAirfoilTable(const std::string& name, const std::optional<fs::path>& cases_dir,
                          const std::string& option) {
  std::error_code ec;
  if (cases_dir) {
    const fs::path p = *cases_dir / "airfoils" / name;
    if (fs::is_regular_file(p, ec)) return fs::absolute(p, ec);
    throw InputError(option, "",
                     fmt::format("'{}': no airfoils/{} in it", cases_dir->string(), name));
  }
  std::vector<fs::path> dirs;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "rotoraero" / "cases");
  dirs.push_back(kInstalledCasesDir);
  dirs.push_back(kSourceCasesDir);
  std::vector<std::string> tried;
  for (const fs::path& d : dirs) {
    const fs::path p = d / "airfoils" / name;
    if (fs::is_regular_file(p, ec)) return p.lexically_normal();
    tried.push_back(p.lexically_normal().string());
  }
  throw InputError(
      fmt::format("the shipped airfoil table {} is in none of {} (give its "
                  "cases directory with {})",
                  name, fmt::join(tried, ", "), option));
}

std::vector<AeroStudyBlade> PaperBaselines() {
  std::vector<AeroStudyBlade> blades;
  for (int number : {4, 8})
    for (const paper::Figure& f : paper::Figures()) {
      if (f.number != number) continue;
      const bool stiff = paper::BladeName(f.run) == "stiff";
      const paper::BladeKind kind = stiff ? paper::BladeKind::kStiff : paper::BladeKind::kSoft;
      blades.push_back(
          {stiff ? "stiff-inplane" : "soft-inplane",
           stiff ? "stiff in-plane blade" : "soft in-plane blade", f.number, f.mode,
           [kind](const std::vector<std::string>& o) { return paper::Baseline(kind, o); }});
    }
  return blades;
}

std::vector<std::string> PaperFigureSets() { return {paper::kPaperMethod, paper::kPaperBasis}; }

AeroStudyExponent LeastDamped(const AnalysisResult& r, const std::string& type, bool label) {
  AeroStudyExponent best;
  if (!r.ok()) return best;
  for (const IdentifiedMode& m : r.modes) {
    if (m.label.empty() || !(label ? m.label == type : FamilyOf(m) == type)) continue;
    if (best.mode.empty() || m.zeta > best.real) best = {m.label, m.zeta, m.omega};
  }
  return best;
}

int AeroStudyAnalysisCount(const AeroStudyOptions& o) {
  const size_t mu = o.mu.empty() ? paper::FigureMu().size() : o.mu.size();
  const size_t blades = o.blades.empty() ? PaperBaselines().size() : o.blades.size();
  return static_cast<int>(mu * blades * o.variants.size());
}

AeroStudySummary RunAeroStudy(const AeroStudyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.variants.empty()) throw InputError("aero-study: no variants to run");
  if (!o.variants.front().unavailable.empty())
    throw InputError("aero-study: the reference variant: " + o.variants.front().unavailable);
  const std::vector<double> mu = o.mu.empty() ? paper::FigureMu() : o.mu;
  const std::vector<AeroStudyBlade> blades = o.blades.empty() ? PaperBaselines() : o.blades;
  AeroStudySummary sum;
  sum.jobs = ResolveJobs(o.jobs);
  SweepSpec spec;
  spec.mu = mu;
  auto sets_of = [&](const AeroVariant& v, const std::vector<std::string>& point) {
    std::vector<std::string> sets = o.sets;
    sets.insert(sets.end(), v.overrides.begin(), v.overrides.end());
    sets.insert(sets.end(), point.begin(), point.end());
    return sets;
  };
  // The reference's cases: their errors are the study's own (a bad mu or study set).
  for (const AeroStudyBlade& b : blades)
    for (const SweepPoint& p : spec.Points()) b.load(sets_of(o.variants.front(), p.Overrides()));
  CheckOutputDirectory(o.output, "--output");
  if (o.on_start) o.on_start();
  for (const AeroStudyBlade& b : blades)
    for (const AeroVariant& v : o.variants) {
      AeroStudyRun run{b.id, v, "", {}};
      const std::string label = fmt::format("{} {}", b.id, v.id);
      auto load = [&](const std::vector<std::string>& point) { return b.load(sets_of(v, point)); };
      SweepOptions so{.jobs = o.jobs, .track = false};
      if (o.on_point)
        so.on_point = [&](const SweepPointResult& p) {
          o.on_point(label + " " + p.point.Label(), p.result.ok());
        };
      try {
        if (!v.unavailable.empty()) throw InputError(v.unavailable);
        run.sweep = RunSweep(load, spec, so);  // every case loaded before any work
        sum.analyses += static_cast<int>(run.sweep.points.size());
        sum.failed += run.sweep.failed();
      } catch (const InputError& e) {  // a key or value this build does not accept
        run.not_run = e.what();
        ++sum.not_run;
        if (o.on_not_run) o.on_not_run(label, run.not_run, static_cast<int>(mu.size()));
      }
      sum.runs.push_back(std::move(run));
    }

  // The report.
  std::vector<double> report_mu;
  {
    double near = mu.front();
    for (double m : mu)
      if (std::abs(m - kReportMu) < std::abs(near - kReportMu)) near = m;
    report_mu.push_back(near);
    const double top = *std::max_element(mu.begin(), mu.end());
    if (!paper::Same(top, near)) report_mu.push_back(top);
  }
  std::string md = "# What the refined aerodynamic models change for the paper's baselines\n\n";
  std::string head, rule, rows;
  head = "| variant | overrides |";
  rule = "| --- | --- |";
  for (const AeroStudyBlade& b : blades) {
    head += fmt::format(" {} |", b.title);
    rule += " --- |";
  }
  for (size_t vi = 0; vi < o.variants.size(); ++vi) {
    const AeroVariant& v = o.variants[vi];
    rows += fmt::format("| {} | {} |", v.name, OverridesText(v.overrides));
    for (size_t bi = 0; bi < blades.size(); ++bi)
      rows += fmt::format(" {} |", SweepStatus(sum.runs[bi * o.variants.size() + vi]));
    rows += "\n";
  }
  std::vector<std::string> mu_text;
  for (double m : mu) mu_text.push_back(MuText(m));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  md += fmt::format(
      "Computed by `rotoraero aero-study` (docs/aero-study.md): {} analyses on {} threads in {}, "
      "{} failed; {} of {} variant runs not run. Every run: {}; the variant's overrides on top; "
      "advance ratios μ = {}. The reference is **{}**; every number below is a real part ζ of "
      "a Floquet exponent in 1/rev (negative: damped).\n\n{}\n{}\n{}\n",
      sum.analyses, sum.jobs, FormatDuration(seconds), sum.failed, sum.not_run, sum.runs.size(),
      o.basis_note.empty() ? fmt::format("`{}`", fmt::join(o.sets, "`, `")) : o.basis_note,
      fmt::join(mu_text, ", "), o.variants.front().name, head, rule, rows);

  for (size_t bi = 0; bi < blades.size(); ++bi) {
    const AeroStudyBlade& b = blades[bi];
    std::vector<const AeroStudyRun*> runs;
    for (size_t vi = 0; vi < o.variants.size(); ++vi)
      runs.push_back(&sum.runs[bi * o.variants.size() + vi]);
    const std::string csv = b.id + ".csv";
    WriteCsv(o.output / csv, BladeTable(b, runs, mu));
    sum.files.push_back(o.output / csv);
    md += fmt::format("## The {} (Fig. {}: {})\n\n", b.title, b.figure, b.mode);
    std::string th = "| μ |", tr = "| --- |";
    for (const AeroStudyRun* r : runs)
      if (r->not_run.empty()) {
        th += fmt::format(" {} |", r->variant.name);
        tr += " --- |";
      }
    std::string tb;
    for (double m : mu) {
      tb += fmt::format("| {} |", MuText(m));
      for (const AeroStudyRun* r : runs)
        if (r->not_run.empty()) tb += fmt::format(" {} |", Cell(*r, m, b.mode));
      tb += "\n";
    }
    md += fmt::format(
        "Real part of the {} exponent (data: `{}`, one row per variant and μ, "
        "with the least damped flap, lag and torsion exponents and each point's "
        "termination):\n\n{}\n{}\n{}\n",
        b.mode, csv, th, tr, tb);
    // Plots: the figure's mode, then the least damped of each family.
    std::vector<std::pair<std::string, std::string>> plots = {{b.mode, b.mode + "_real"}};
    for (const char* f : kFamilies) plots.push_back({f, std::string(f) + "_real"});
    bool first = true;
    for (const auto& [what, column] : plots) {
      if (!o.plots) break;
      const std::string name = b.id + "_" + what;
      const bool family = what != b.mode;
      PlotSpec ps{.title = fmt::format("{}: {} {}", b.title,
                                       family ? "least damped " + what + " exponent" : what,
                                       family ? "" : fmt::format("(Fig. {} baseline)", b.figure)),
                  .x = "mu",
                  .x_axis = {"advance ratio μ", ""},
                  .y_axis = {"real part of the exponent ζ", "1/rev"},
                  .zero_line = true,
                  .shade_unstable = true};
      for (const AeroStudyRun* r : runs)
        if (r->not_run.empty())
          ps.series.push_back(
              {column,
               {{"variant", r->variant.id}},
               r->variant.name,
               r == runs.front() ? SeriesStyle::kLinesPoints : SeriesStyle::kDashed});
      const PlotResult pr = WritePlot(o.output / csv, ps, name);
      if (pr.status == PlotStatus::kNoGnuplot)
        sum.no_gnuplot = true;
      else if (pr.status == PlotStatus::kFailed && sum.plot_warning.empty())
        sum.plot_warning = pr.message;
      if (first) md += fmt::format("![{}, {}]({}.png)\n\n", b.title, b.mode, name);
      first = false;
    }
    if (o.plots)
      md += fmt::format(
          "Least damped exponent of each family: `{0}_flap.png`, `{0}_lag.png`, "
          "`{0}_torsion.png`.\n\n",
          b.id);
    for (size_t vi = 1; vi < runs.size(); ++vi)
      md += Compare(b, *runs.front(), *runs[vi], mu, report_mu);
    if (!runs.front()->not_run.empty())
      md += fmt::format("- The reference **{}** was not run: {}\n", runs.front()->variant.name,
                        runs.front()->not_run);
    md += "\n";
  }
  WriteFileAtomic(o.output / "aero-study.md", md);
  sum.files.insert(sum.files.begin(), o.output / "aero-study.md");
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace rotoraero
