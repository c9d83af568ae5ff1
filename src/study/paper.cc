// `rotoraero paper`: the runs of study/paper_runs.h computed and assembled, then the
// report of study/paper_report.h written from them.
#include "study/paper.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <map>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "core/error.h"
#include "fem/structure.h"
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

std::vector<int> PaperJobOrder(const std::vector<PaperJob>& jobs) {
  // A coupled trim costs tens of rigid-trim analyses, more with mu (up to ~100 at
  // mu = 0.5); a converged-basis point about twice a paper-basis one.
  auto cost = [](const PaperJob& j) {
    return (j.coupled_trim ? 50.0 : j.converged_basis ? 2.0 : 1.0) * (0.2 + j.mu);
  };
  std::vector<int> order(jobs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return cost(jobs[a]) > cost(jobs[b]); });
  return order;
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

  // Every point of every run in one pool of threads, the costliest first (PaperJobOrder),
  // so that no run's last points leave a thread idle; the same case (blade and overrides)
  // in two runs is analysed once. Each point is independent, so the results are those of
  // one sweep per run.
  std::vector<Run*> needed;
  std::vector<std::vector<std::string>> sets_of;
  for (const auto& id : NeededRuns(opt.items)) {
    Run& r = runs.at(id);
    needed.push_back(&r);
    std::vector<std::string> sets = r.sets;
    if (!r.converged_basis) sets.insert(sets.begin(), kPaperBasis);
    // The paper's way (Adams single pass, Figs. 2-3, the complete procedures) for the
    // runs with its basis and trim; the converged-basis twins and the coupled-trim runs
    // (a response per trim evaluation) use the default propagator method, which agrees
    // with the single pass on the same table within 2e-7 (docs/solvers.md).
    if ((!r.converged_basis && !r.coupled_trim) || r.tolerance_study)
      sets.insert(sets.begin(), kPaperMethod);
    sets_of.push_back(sets);
    auto load = [&r, &sets](const std::vector<std::string>& overrides) {
      std::vector<std::string> all = sets;
      all.insert(all.end(), overrides.begin(), overrides.end());
      Case c = Baseline(r.blade, all);
      if (r.tolerance_study) {
        c.solution.ql_tolerance = std::max(kToleranceStudyQlFloor, c.solution.tolerance);
        c.solution.ql_max_iterations = kToleranceStudyIterations;
      }
      return c;
    };
    r.result = PrepareSweep(load, r.spec);
    r.result.jobs = rep.summary_.jobs;
  }
  // The structure of each line of each run (points of equal non-mu values).
  std::vector<std::vector<std::optional<Structure>>> structures(needed.size());
  std::vector<std::vector<std::string>> structure_errors(needed.size());
  std::vector<std::pair<int, int>> lines;  // (run, line)
  for (size_t k = 0; k < needed.size(); ++k) {
    const int per_line = needed[k]->spec.PointsPerLine();
    const int n = static_cast<int>(needed[k]->result.points.size());
    const int count = (n + per_line - 1) / per_line;
    structures[k].resize(count);
    structure_errors[k].resize(count);
    for (int l = 0; l < count; ++l) lines.emplace_back(static_cast<int>(k), l);
  }
  ParallelFor(static_cast<int>(lines.size()), rep.summary_.jobs, [&](int t) {
    const auto [k, l] = lines[t];
    const int per_line = needed[k]->spec.PointsPerLine();
    structures[k][l] =
        BuildSweepStructure(needed[k]->result.points[l * per_line].input, &structure_errors[k][l]);
  });
  std::vector<PaperJob> jobs;
  for (size_t k = 0; k < needed.size(); ++k) {
    const Run& r = *needed[k];
    for (size_t i = 0; i < r.result.points.size(); ++i) {
      const SweepPointResult& p = r.result.points[i];
      std::string key = r.blade == BladeKind::kStiff ? "stiff" : "soft";
      if (r.tolerance_study) key += "|tolerance study";
      for (const auto& set : sets_of[k]) key += "|" + set;
      for (const auto& o : p.point.Overrides()) key += "|" + o;
      jobs.push_back({.run = static_cast<int>(k),
                      .point = static_cast<int>(i),
                      .mu = p.input.flight.mu,
                      .coupled_trim = r.coupled_trim,
                      .converged_basis = r.converged_basis,
                      .key = key});
    }
  }
  const std::vector<int> order = PaperJobOrder(jobs);
  auto notify = [&](const PaperJob& j) {
    if (!opt.on_point) return;
    const Run& r = *needed[j.run];
    const SweepPointResult& p = r.result.points[j.point];
    // Loose tolerances are expected not to converge: a measured outcome (Fig. 3).
    opt.on_point(r.id + " " + p.point.Label(), p.result.ok() || r.tolerance_study);
  };
  std::vector<int> first;  // the job that computes each distinct key, in `order`
  std::map<std::string, int> computed_by;
  std::vector<int> source(jobs.size(), -1);
  for (int t : order) {
    auto [it, fresh] = computed_by.emplace(jobs[t].key, t);
    if (fresh)
      first.push_back(t);
    else
      source[t] = it->second;
  }
  ParallelFor(static_cast<int>(first.size()), rep.summary_.jobs, [&](int f) {
    const PaperJob& j = jobs[first[f]];
    Run& r = *needed[j.run];
    const int l = j.point / r.spec.PointsPerLine();
    EvaluateSweepPoint(&r.result.points[j.point],
                       structures[j.run][l] ? &*structures[j.run][l] : nullptr,
                       structure_errors[j.run][l]);
    notify(j);
  });
  for (size_t t = 0; t < jobs.size(); ++t) {
    if (source[t] < 0) continue;
    SweepPointResult& p = needed[jobs[t].run]->result.points[jobs[t].point];
    const SweepPointResult& from =
        needed[jobs[source[t]].run]->result.points[jobs[source[t]].point];
    p.result = from.result;
    p.seconds = from.seconds;
    notify(jobs[t]);
  }
  for (Run* r : needed) {
    CrossCheckSweep(r->spec, &r->result);
    r->result.seconds = 0.0;  // the points' own times: the runs share one pool
    for (const SweepPointResult& p : r->result.points) r->result.seconds += p.seconds;
    r->done = true;
    rep.summary_.analyses += static_cast<int>(r->result.points.size());
    // A coupled point without a trim solution is a result of the comparison (reported in
    // REPORT.md), not a failure of the reproduction.
    if (r->coupled_trim)
      rep.summary_.trim_failed += r->result.failed();
    else if (!r->tolerance_study)
      rep.summary_.failed += r->result.failed();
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
