#include <filesystem>

#include <fmt/format.h>

#include "apps/commands/commands.h"
#include "apps/commands/exit_status.h"
#include "apps/commands/shared.h"
#include "io/progress.h"
#include "io/table_writer.h"
#include "study/paper.h"

namespace rotoraero {

int RunPaperCommand(const PaperCommandOptions& o, std::ostream& out, std::ostream& err) {
  return RunGuarded(err, [&] {
    PaperOptions opt{
        .output = o.output, .items = ParsePaperItems(o.only), .jobs = o.jobs, .plots = o.plots};
    CheckOutputDirectory(o.output, "--output");
    Progress progress(PaperAnalysisCount(opt.items), "analyses");
    opt.on_point = [&](const std::string& label, bool ok) {
      if (!ok) progress.Print("  " + label + " failed");
      progress.Done(label, ok);
    };
    const PaperSummary s = RunPaper(opt);
    progress.Finish();
    out << fmt::format("Celi & Friedmann (1988): {} analyses on {} threads in {}, {} failed{}\n",
                       s.analyses, s.jobs, FormatDuration(s.seconds), s.failed,
                       s.trim_failed ? fmt::format(" ({} coupled-trim points without a "
                                                   "trim, see the report)",
                                                   s.trim_failed)
                                     : "");
    out << fmt::format("  {:<13} {:<18} {:<18} {}\n", "item", "paper's basis", "converged basis",
                       "the paper");
    for (const auto& v : s.verdicts) {
      std::string paper = v.paper;
      if (paper.size() > 70) {
        size_t cut = 67;
        while (cut > 0 && (static_cast<unsigned char>(paper[cut]) & 0xC0) == 0x80) --cut;
        paper = paper.substr(0, cut) + "...";  // at a UTF-8 character boundary
      }
      const std::string converged = v.converged.substr(0, v.converged.find(" ("));
      out << fmt::format("  {:<13} {:<18} {:<18} {}\n", v.item,
                         v.verdict.substr(0, v.verdict.find(" (")),
                         converged.empty() ? "-" : converged, paper);
    }
    out << "  report: " << (std::filesystem::path(o.output) / "REPORT.md").string() << "\n";
    WarnPlots(s.no_gnuplot, s.plot_warning, err);
    return s.failed > 0 ? int{kExitFailed} : int{kExitOk};
  });
}

}  // namespace rotoraero
