#include <optional>

#include <fmt/format.h>

#include "apps/commands/commands.h"
#include "apps/commands/exit_status.h"
#include "apps/commands/shared.h"
#include "io/case_reader.h"
#include "io/progress.h"
#include "io/sweep_spec.h"
#include "io/table_writer.h"
#include "study/sweep.h"
#include "study/sweep_output.h"

namespace rotoraero {

int RunSweepCommand(const SweepCommandOptions& o, std::ostream& out, std::ostream& err) {
  return RunGuarded(err, [&] {
    const SweepSpec spec = ParseSweepSpec(o.mu, o.vary);
    // Load the base case once first, so a bad file or --set is reported on its own.
    Case base;
    const CaseSource source = ReadCaseSource(o.input.case_file, o.input.sets, &base);
    std::string warning;  // the first point's
    auto load = [&](const std::vector<std::string>& overrides) {
      return LoadSweepPointCase(
          source, overrides,
          ModelCheck(CaseUse::kAnalysis, nullptr, warning.empty() ? &warning : nullptr));
    };
    std::optional<Progress> progress;
    SweepOptions opt{.jobs = o.jobs, .track = o.track};
    opt.on_start = [&](int total) {  // every point loaded, nothing computed yet
      CheckOutputDirectory(o.output, "--output");
      if (!warning.empty()) err << "rotoraero: warning: " << warning << "\n";
      progress.emplace(total, "points");
    };
    opt.on_point = [&](const SweepPointResult& p) {
      if (!p.result.ok())
        progress->Print("  point " + p.point.Label() + " failed: " + p.result.failure);
      progress->Done(p.point.Label(), p.result.ok());
    };
    const SweepResult r = RunSweep(load, spec, opt);
    progress->Finish();
    const SweepOutput files =
        WriteSweepOutput(o.output, base.name, spec, r, {.plots = o.plots, .tip_mu = o.tip_mu});
    if (o.input.format == "json") {
      out << JsonText(SweepJson(base.name, spec, r)) << "\n";
      WarnPlots(files.no_gnuplot, files.plot_warning, err);
    } else {
      out << fmt::format("Sweep of '{}': {} points on {} threads in {}, {} failed\n\n", base.name,
                         r.points.size(), r.jobs, FormatDuration(r.seconds), r.failed());
      out << SweepSummaryTable(spec, r) << "\n";
      ReportFiles(files, out, err);
    }
    return r.failed() > 0 ? int{kExitFailed} : int{kExitOk};
  });
}

}  // namespace rotoraero
