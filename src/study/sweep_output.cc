#include "study/sweep_output.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "core/constants.h"
#include "core/format.h"
#include "io/analysis_report.h"

namespace rotoraero {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> KeyColumns(const SweepSpec& spec, std::vector<std::string> tail) {
  std::vector<std::string> cols = {"point"};
  for (const SweepAxis& a : spec.vary) cols.push_back(a.key);
  cols.push_back("mu");
  cols.insert(cols.end(), tail.begin(), tail.end());
  return cols;
}

std::vector<TableCell> KeyCells(const SweepPointResult& p) {
  std::vector<TableCell> row = {static_cast<std::int64_t>(p.point.index)};
  for (const SweepValue& v : p.point.values) row.emplace_back(v.text);
  row.emplace_back(p.result.mu);
  return row;
}

std::string ShortKey(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// Natural order: "flap2" before "flap10".
bool LabelLess(const std::string& a, const std::string& b) {
  auto split = [](const std::string& s) {
    size_t i = s.find_first_of("0123456789");
    std::string head = s.substr(0, i);
    long n = i == std::string::npos ? -1 : std::strtol(s.c_str() + i, nullptr, 10);
    return std::make_pair(head, n);
  };
  return split(a) < split(b);
}

}  // namespace

const IdentifiedMode* LeastStable(const AnalysisResult& r) {
  const IdentifiedMode* best = nullptr;
  for (const IdentifiedMode& m : r.modes)
    if (!best || m.zeta > best->zeta) best = &m;
  return best;
}

CsvTable SweepExponentTable(const SweepSpec& spec, const SweepResult& r) {
  CsvTable t(KeyColumns(spec, {"mode", "real", "imag", "primary", "converged", "ambiguous",
                               "participation", "failure"}));
  for (const SweepPointResult& p : r.points) {
    const AnalysisResult& a = p.result;
    const std::int64_t conv = a.ok() ? 1 : 0;
    if (a.modes.empty()) {
      auto row = KeyCells(p);
      row.insert(row.end(), {std::string(), kNan, kNan, std::int64_t{0}, conv, std::int64_t{0},
                             kNan, a.failure});
      t.AddRow(std::move(row));
      continue;
    }
    for (const IdentifiedMode& m : a.modes) {
      // The least damped exponent carrying the label (a real pair has two).
      bool primary = !m.label.empty();
      for (const IdentifiedMode& o : a.modes)
        if (&o != &m && o.label == m.label && (o.zeta > m.zeta || (o.zeta == m.zeta && &o < &m)))
          primary = false;
      auto row = KeyCells(p);
      row.insert(row.end(), {m.label.empty() ? std::string("?") : m.label, m.zeta, m.omega,
                             std::int64_t{primary ? 1 : 0}, conv, std::int64_t{m.ambiguous ? 1 : 0},
                             m.participation, a.failure});
      t.AddRow(std::move(row));
      if (m.locked) {  // the second real multiplier of a locked pair (one entry in `modes`)
        auto second = KeyCells(p);
        second.insert(second.end(),
                      {m.label, m.locked_zeta, m.omega, std::int64_t{0}, conv,
                       std::int64_t{m.ambiguous ? 1 : 0}, m.participation, a.failure});
        t.AddRow(std::move(second));
      }
    }
  }
  return t;
}

CsvTable SweepPointTable(const SweepSpec& spec, const SweepResult& r) {
  CsvTable t(
      KeyColumns(spec, {"ok", "theta0_deg", "theta1c_deg", "theta1s_deg", "alpha_deg", "lambda",
                        "iterations", "function_evaluations", "seconds", "failure"}));
  for (const SweepPointResult& p : r.points) {
    const AnalysisResult& a = p.result;
    const TrimResult& tr = a.trim;
    const bool trimmed = tr.converged();
    auto row = KeyCells(p);
    row.insert(
        row.end(),
        {std::int64_t{a.ok() ? 1 : 0}, trimmed ? tr.theta0 * kRadToDeg : kNan,
         trimmed ? tr.theta1c * kRadToDeg : kNan, trimmed ? tr.theta1s * kRadToDeg : kNan,
         trimmed ? tr.alpha_R * kRadToDeg : kNan, trimmed ? tr.lambda : kNan,
         static_cast<std::int64_t>(a.response.iterations()),
         static_cast<std::int64_t>(a.response.function_evaluations()), p.seconds, a.failure});
    t.AddRow(std::move(row));
  }
  return t;
}

CsvTable SweepTipTable(const SweepSpec& spec, const SweepResult& r) {
  CsvTable t(KeyColumns(spec, {"psi_deg", "flap", "lag", "torsion_deg"}));
  for (const SweepPointResult& p : r.points) {
    const TipResponse& tip = p.result.tip;
    for (size_t i = 0; i < tip.psi_deg.size(); ++i) {
      auto row = KeyCells(p);
      row.insert(row.end(), {tip.psi_deg[i], tip.flap[i], tip.lag[i], tip.torsion_deg[i]});
      t.AddRow(std::move(row));
    }
  }
  return t;
}

nlohmann::json SweepJson(const std::string& case_name, const SweepSpec& spec,
                         const SweepResult& r) {
  nlohmann::json vary = nlohmann::json::array();
  for (const SweepAxis& a : spec.vary) vary.push_back({{"key", a.key}, {"values", a.values}});
  nlohmann::json points = nlohmann::json::array();
  for (const SweepPointResult& p : r.points) {
    nlohmann::json values = nlohmann::json::object();
    for (const SweepValue& v : p.point.values) values[v.key] = v.value;
    nlohmann::json phases = nlohmann::json::object();
    for (int i = 0; i < static_cast<int>(Phase::kCount); ++i)
      phases[std::string(PhaseName(Phase(i)))] = p.result.times.seconds[i];
    points.push_back({{"index", p.point.index},
                      {"values", values},
                      {"mu", p.result.mu},
                      {"ok", p.result.ok()},
                      {"seconds", p.seconds},
                      {"phase_seconds", phases},
                      {"analysis", AnalysisJson(case_name, p.result)}});
  }
  return {{"case", case_name},
          {"sweep", {{"mu", spec.mu}, {"vary", vary}}},
          {"points_total", r.points.size()},
          {"points_failed", r.failed()},
          {"jobs", r.jobs},
          {"seconds", r.seconds},
          {"points", points}};
}

std::vector<std::string> SweepModeLabels(const SweepResult& r) {
  std::set<std::string> s;
  for (const SweepPointResult& p : r.points)
    for (const IdentifiedMode& m : p.result.modes)
      if (!m.label.empty()) s.insert(m.label);
  std::vector<std::string> v(s.begin(), s.end());
  std::sort(v.begin(), v.end(), LabelLess);
  return v;
}

std::vector<PlotFilter> LineFilters(const SweepPoint& first) {
  std::vector<PlotFilter> f;
  for (const SweepValue& v : first.values) f.push_back({v.key, v.text});
  return f;
}

std::string LineTitle(const SweepPoint& first) {
  std::string s;
  for (const SweepValue& v : first.values)
    s += (s.empty() ? "" : ", ") + ShortKey(v.key) + " = " + v.text;
  return s;
}

std::vector<int> LineStarts(const SweepSpec& spec, const SweepResult& r) {
  std::vector<int> starts;
  for (int i = 0; i < static_cast<int>(r.points.size()); i += spec.PointsPerLine())
    starts.push_back(i);
  return starts;
}

// Removes the plots (.png, .svg, .gp) an earlier sweep left in `dir`: the names
// WriteSweepOutput gives them (real_<mode>, frequencies[_N], tip_torsion).
void RemoveSweepPlots(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    const std::string ext = p.extension().string();
    const std::string stem = p.stem().string();
    if (ext != ".png" && ext != ".svg" && ext != ".gp") continue;
    if (stem.rfind("real_", 0) == 0 || stem.rfind("frequencies", 0) == 0 || stem == "tip_torsion")
      stale.push_back(p);
  }
  for (const fs::path& p : stale) fs::remove(p, ec);
}

SweepOutput WriteSweepOutput(const std::filesystem::path& dir, const std::string& case_name,
                             const SweepSpec& spec, const SweepResult& r,
                             const SweepOutputOptions& options) {
  SweepOutput out;
  {
    FileSet files;  // the data files all or none
    auto csv = [&](const std::string& name, const CsvTable& t) {
      WriteCsv(dir / name, t);
      out.files.push_back(dir / name);
    };
    csv("results.csv", SweepExponentTable(spec, r));
    csv("points.csv", SweepPointTable(spec, r));
    csv("tip_response.csv", SweepTipTable(spec, r));
    WriteJson(dir / "results.json", SweepJson(case_name, spec, r));
    out.files.push_back(dir / "results.json");
    files.Commit();
  }
  RemoveSweepPlots(dir);
  if (!options.plots) return out;

  const std::vector<int> lines = LineStarts(spec, r);
  const bool one_line = lines.size() == 1;
  auto plot = [&](const std::string& data, const PlotSpec& ps, const std::string& name) {
    PlotResult pr = WritePlot(dir / data, ps, name);
    if (pr.status == PlotStatus::kNoGnuplot)
      out.no_gnuplot = true;
    else if (pr.status == PlotStatus::kFailed && out.plot_warning.empty())
      out.plot_warning = pr.message;
    out.plots.push_back(pr);
  };
  const PlotAxis mu_axis{"advance ratio μ", ""};
  const std::vector<std::string> labels = SweepModeLabels(r);
  auto mode_filters = [&](int first, const std::string& label) {
    std::vector<PlotFilter> where = LineFilters(r.points[first].point);
    where.push_back({"mode", label});
    where.push_back({"primary", "1"});
    return where;
  };
  for (const std::string& label : labels) {
    PlotSpec ps{.title = case_name + ": " + label + ", real part of the characteristic exponent",
                .x = "mu",
                .x_axis = mu_axis,
                .y_axis = {"real part ζ", "1/rev"},
                .zero_line = true,
                .shade_unstable = true};
    for (int first : lines)
      ps.series.push_back({"real", mode_filters(first, label),
                           one_line ? label : LineTitle(r.points[first].point)});
    plot("results.csv", ps, "real_" + label);
  }
  // Frequencies: one plot per line, one curve per mode.
  for (size_t l = 0; l < lines.size() && !labels.empty(); ++l) {
    const std::string title = LineTitle(r.points[lines[l]].point);
    PlotSpec ps{.title = case_name + (title.empty() ? "" : ", " + title) +
                         ": frequencies of the Floquet exponents",
                .x = "mu",
                .x_axis = mu_axis,
                .y_axis = {"imaginary part ω", "1/rev"},
                .y_min = 0.0};
    for (const std::string& label : labels)
      ps.series.push_back({"imag", mode_filters(lines[l], label), label});
    plot("results.csv", ps, one_line ? "frequencies" : fmt::format("frequencies_{}", l + 1));
  }

  // Tip torsion at one mu.
  std::vector<double> mus = spec.mu;
  if (mus.empty() && !r.points.empty()) mus.push_back(r.points.front().result.mu);
  if (!mus.empty()) {
    double target = options.tip_mu.value_or(*std::max_element(mus.begin(), mus.end()));
    double mu = mus.front();
    for (double m : mus)
      if (std::abs(m - target) < std::abs(mu - target)) mu = m;
    PlotSpec ps =
        TipTorsionPlot(fmt::format("{}: tip torsion at μ = {}", case_name, FormatDouble(mu)));
    for (int first : lines) {
      std::vector<PlotFilter> where = LineFilters(r.points[first].point);
      where.push_back({"mu", FormatDouble(mu)});
      const std::string title = LineTitle(r.points[first].point);
      ps.series.push_back(
          {"torsion_deg", where, one_line ? "tip torsion" : title, SeriesStyle::kLines});
    }
    plot("tip_response.csv", ps, "tip_torsion");
  }
  return out;
}

std::string SweepSummaryTable(const SweepSpec& spec, const SweepResult& r) {
  std::string s = "  point";
  for (const SweepAxis& a : spec.vary) s += fmt::format(" {:>10}", ShortKey(a.key));
  s += fmt::format(" {:>7} {:>5}  {:<10} {:>10} {:>9}\n", "mu", "iter", "least stable", "real",
                   "imag");
  for (const SweepPointResult& p : r.points) {
    s += fmt::format("  {:>5}", p.point.index);
    for (const SweepValue& v : p.point.values) s += fmt::format(" {:>10}", v.text);
    s += fmt::format(" {:>7} {:>5}  ", FormatDouble(p.result.mu), p.result.response.iterations());
    const IdentifiedMode* m = LeastStable(p.result);
    if (!p.result.ok()) {
      s += "FAILED: " + p.result.failure + "\n";
    } else if (m) {
      s += fmt::format("{:<12} {:>10.5f} {:>9.4f}{}\n", m->label.empty() ? "?" : m->label, m->zeta,
                       m->omega, m->zeta >= 0 ? "  UNSTABLE" : "");
    } else {
      s += "-\n";
    }
  }
  return s;
}

}  // namespace rotoraero
