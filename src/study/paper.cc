// `rotoraero paper`: the runs of study/paper_runs.h computed and assembled, then the
// report of study/paper_report.h written from them.
#include "study/paper.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <map>

#include <fmt/format.h>

#include "core/error.h"
#include "study/paper_report.h"
#include "study/paper_runs.h"
#include "study/sweep.h"
#include "study/sweep_output.h"

namespace rotoraero {

using namespace paper;

const std::vector<std::string>& PaperItems() {
  static const std::vector<std::string> items = {"table1", "fig1",  "fig2", "fig3", "fig4",
                                                 "fig5",   "fig6",  "fig7", "fig8", "fig9",
                                                 "fig10",  "fig11", "fig12"};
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
  rep.paper_basis_ =
      fmt::format("{} coupled modes", Baseline(BladeKind::kStiff, {kPaperBasis}).solution.modes);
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
        c.solution.ql_tolerance = std::max(kToleranceStudyQlFloor, c.solution.tolerance);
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
    if (r.coupled_trim)
      rep.summary_.trim_failed += r.result.failed();
    else if (!r.tolerance_study)
      rep.summary_.failed += r.result.failed();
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
    if (!heading)
      rep.md_ += "## Figures 4 to 12: offsets of the centre of mass and aerodynamic centre\n\n";
    heading = true;
    WriteOffsetFigure(rep, runs, f);
  }
  WriteConclusions(rep, runs);
  WriteDifferences(rep, runs);
  rep.summary_.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WriteReportFiles(rep, opt.items, Baseline(BladeKind::kStiff, {}));
  return rep.summary_;
}

}  // namespace rotoraero
