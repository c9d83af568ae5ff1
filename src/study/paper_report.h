// The Markdown of `rotoraero paper`: REPORT.md (each table and figure beside the
// paper's statements, with the findings of study/paper_findings.h) and SUMMARY.md (the
// summary table alone), and the CSV data and plots each section shows. Every sentence
// about our results is written from the runs.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/plot.h"
#include "io/table_writer.h"
#include "study/paper.h"
#include "study/paper_findings.h"
#include "study/paper_runs.h"

namespace rotoraero::paper {

// One row of the summary table.
struct Finding {
  std::string item;  // "Fig. 4"
  Claim claim;       // with the paper's basis
  std::string basis;
  Claim converged;  // with the converged basis (ours, verdict empty: not run)
  std::string converged_basis;
};

class Report {
 public:
  explicit Report(const PaperOptions& o) : opt_(o) {}

  void Plot(const std::string& data, const PlotSpec& spec, const std::string& name) {
    if (!opt_.plots) return;
    PlotResult r = WritePlot(opt_.output / data, spec, name);
    if (r.status == PlotStatus::kNoGnuplot)
      summary_.no_gnuplot = true;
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
      md_ += fmt::format("  **With {}:** {} **Verdict: {}** (the verdict {}).\n", converged_basis,
                         c->ours, c->verdict, Survival(a.verdict, c->verdict));
  }

  const PaperOptions& opt_;
  PaperSummary summary_;
  std::string md_;
  std::vector<Finding> findings_;
  std::string table1_closest_;  // the what-if closest to Table 1 ("" none)
  // "6 coupled modes" and "12 coupled modes", from the case files.
  std::string paper_basis_, converged_basis_;
};

// The sections of REPORT.md, in report order, each from the runs it needs.
void WriteTable1(Report& rep, const std::map<std::string, Run>& runs);
void WriteFigure1(Report& rep, const Run& v, const Run& vc);
void WriteFigure2(Report& rep, const std::map<std::string, Run>& runs);
void WriteFigure3(Report& rep, const std::map<std::string, Run>& runs);
void WriteConvergence(Report& rep, const std::map<std::string, Run>& runs);
// A figure of 4-12: its plot and table, its findings with both bases and, for Figs. 4
// and 8, the same under the coupled trim.
void WriteOffsetFigure(Report& rep, const std::map<std::string, Run>& runs, const Figure& f);
void WriteConclusions(Report& rep, const std::map<std::string, Run>& runs);
void WriteDifferences(Report& rep, const std::map<std::string, Run>& runs);

// REPORT.md (the head and summary table, then the sections written so far) and
// SUMMARY.md, for the items run; `stiff` is the stiff baseline with its default basis.
void WriteReportFiles(Report& rep, const std::vector<std::string>& items, const Case& stiff);

}  // namespace rotoraero::paper
