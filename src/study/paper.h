// `rotoraero paper`: every result of Celi & Friedmann (AIAA J., 1988) recomputed from
// the shipped baselines (compiled in), written as CSV data, gnuplot plots and
// DIR/REPORT.md, which sets each table and figure beside the paper's stated finding and
// says, with the numbers, whether we reproduce it: with the paper's six coupled modes
// and, for every stability item, again with the converged default basis (analysis/case.h).
// DIR/SUMMARY.md is the summary table alone.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rotoraero {

// "table1", "fig1", ..., "fig12" (the order of the report).
const std::vector<std::string>& PaperItems();

// The items of an --only list ("table1,fig4,fig05"; case-insensitive, "fig05" = "fig5"),
// in report order; all for an empty text. Throws InputError naming --only and the valid
// items.
std::vector<std::string> ParsePaperItems(const std::string& only);

struct PaperOptions {
  std::filesystem::path output;    // DIR
  std::vector<std::string> items;  // ParsePaperItems
  int jobs = 0;                    // threads, 0: all cores
  bool plots = true;
  // Progress: called once per analysis finished (label, ok), from worker threads.
  std::function<void(const std::string&, bool)> on_point = nullptr;
};

struct PaperSummary {
  int analyses = 0;  // quasilinearization procedures run
  int failed = 0;    // of those (the tolerance study's loose runs excluded)
  // Coupled-trim points (Figs. 4 and 8) whose trim has no solution: reported in
  // REPORT.md as missing points, not counted in `failed`.
  int trim_failed = 0;
  int jobs = 1;
  double seconds = 0.0;
  bool no_gnuplot = false;
  std::string plot_warning;
  std::vector<std::filesystem::path> files;  // REPORT.md first
  // One line per finding of the report's summary: "Fig. 4", its verdict with the paper's
  // basis, the paper's words, and the verdict with the converged basis ("" not computed).
  struct Verdict {
    std::string item, verdict, paper, converged;
  };
  std::vector<Verdict> verdicts;
};

// One point of one run of RunPaper's pool: its run and point indices, what its cost
// depends on, and the key of its case (blade and overrides: equal keys, equal results).
struct PaperJob {
  int run = 0, point = 0;
  double mu = 0.0;
  bool coupled_trim = false, converged_basis = false;
  std::string key;
};

// The order RunPaper starts its jobs in: the costliest first (coupled trims, then the
// converged basis, higher mu first), ties in the given order.
std::vector<int> PaperJobOrder(const std::vector<PaperJob>& jobs);

// Number of analyses RunPaper will run for `items` (for a progress total).
int PaperAnalysisCount(const std::vector<std::string>& items);

// Runs the items and writes DIR. Solver failures are reported in REPORT.md and counted
// in `failed`; file errors throw InputError.
PaperSummary RunPaper(const PaperOptions& options);

}  // namespace rotoraero
