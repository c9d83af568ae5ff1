#include "apps/commands.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/constants.h"
#include "core/error.h"
#include "fem/modes.h"
#include "fem/structure.h"
#include "io/analysis_report.h"
#include "io/case_reader.h"
#include "io/modes_report.h"
#include "io/progress.h"
#include "io/sweep_spec.h"
#include "io/table_writer.h"
#include "model/blade_system.h"
#include "analysis/analysis.h"
#include "solve/quasilinearization.h"
#include "study/case_check.h"
#include "study/convergence.h"
#include "study/paper.h"
#include "study/sweep.h"
#include "study/sweep_output.h"

namespace rotoraero {

namespace {

int g_status = 0;

struct CommonArgs {
  std::string case_file;
  std::vector<std::string> sets;
  std::string format = "table";
};

void AddCommon(CLI::App* cmd, CommonArgs* a) {
  cmd->add_option("CASE", a->case_file, "TOML case file (see docs/case-file.md)")->required();
  cmd->add_option("--set", a->sets,
                  "Override a case-file key, e.g. --set blade.x_I=-0.05 (repeatable)")
      ->type_name("KEY=VALUE");
  cmd->add_option("--format", a->format, "Output format")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();
}

// JSON text for the terminal: invalid UTF-8 (none should remain) replaced, not thrown.
std::string JsonText(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

// A floating option read with the number grammar of sweep ranges (io/sweep_spec.h),
// so every command reads numbers alike: one finite decimal value in [lo, hi].
CLI::Option* AddNumber(CLI::App* cmd, const std::string& flag, std::optional<double>* out,
                       double lo, double hi, const std::string& help) {
  const std::string name = flag.substr(0, flag.find(','));
  return cmd
      ->add_option_function<std::string>(
          flag,
          [=](const std::string& text) {
            std::vector<double> v = ParseSweepValues(name, text);
            if (v.size() != 1)
              throw InputError(fmt::format("{} '{}': expected one number", name, text));
            if (!(v[0] >= lo && v[0] <= hi))
              throw InputError(fmt::format("{} '{}': must be in [{}, {}]", name, text, lo, hi));
            *out = v[0];
          },
          help)
      ->type_name("NUMBER");
}

using Use = CaseUse;

Case LoadElasticCase(const CommonArgs& a, Use use, std::optional<Structure>* s) {
  return LoadCase(a.case_file, a.sets, ElasticModelCheck(use, s));
}

void WarnSize(const Case& c, const Structure& s) {
  const std::string w = SizeWarning(c, s);
  if (!w.empty()) std::cerr << "rotoraero: warning: " << w << "\n";
}

void RegisterModes(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "modes",
      "Rotating natural frequencies and mode shapes of the blade (finite-element model,\n"
      "generalized symmetric eigenproblem at a root pitch).");
  auto args = std::make_shared<CommonArgs>();
  auto opt = std::make_shared<ModesReportOptions>();
  AddCommon(cmd, args.get());
  cmd->add_option("--count", opt->count, "Number of modes to print")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_flag("--uncoupled", opt->uncoupled,
                "Uncoupled modes: flap, lag and torsion blocks solved separately");
  auto collective = std::make_shared<std::optional<double>>();
  AddNumber(cmd, "--collective", collective.get(), -45.0, 45.0, "Root pitch angle, degrees")
      ->default_str(fmt::format("{}", opt->collective_deg));
  cmd->callback([args, opt, collective]() {
    if (*collective) opt->collective_deg = **collective;
    std::optional<Structure> structure;
    Case c = LoadElasticCase(*args, Use::kModes, &structure);
    const Structure& s = *structure;
    WarnSize(c, s);
    ModeSet set = ComputeModes(
        s.mesh, {.uncoupled = opt->uncoupled, .theta = opt->collective_deg * kDegToRad});
    if (args->format == "json")
      std::cout << JsonText(ModesJson(c.name, s, set, *opt)) << "\n";
    else
      std::cout << ModesTable(c.name, s, set, *opt);
  });
}

void RegisterTrim(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "trim",
      "Propulsive trim (Friedmann & Kottapalli 1982): collective, cyclic, rotor angle of\n"
      "attack and uniform inflow for the case's C_T and flat-plate area at an advance ratio.");
  auto args = std::make_shared<CommonArgs>();
  auto mu = std::make_shared<std::optional<double>>();
  AddCommon(cmd, args.get());
  AddNumber(cmd, "--mu", mu.get(), 0.0, 1.0, "Advance ratio (default: the case's flight.mu)");
  cmd->callback([args, mu]() {
    std::optional<Structure> structure;
    Case c = LoadElasticCase(*args, Use::kTrim, &structure);
    double m = mu->value_or(c.flight.mu);
    TrimResult t = TrimCase(c, *structure, m);
    if (args->format == "json")
      std::cout << JsonText(TrimJson(m, t)) << "\n";
    else
      std::cout << TrimTable(c.name, m, t);
    if (!t.converged) {
      std::cerr << "rotoraero: trim did not converge: " << t.message << "\n";
      g_status = 1;
    }
  });
}

void RegisterAnalyze(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "analyze",
      "Trim, periodic response by quasilinearization and Floquet stability of the blade\n"
      "at one advance ratio (Celi & Friedmann 1988). Works for the elastic blade and for\n"
      "the textbook rigid flapping blade ([model] type = \"rigid-flap\").");
  auto args = std::make_shared<CommonArgs>();
  auto mu = std::make_shared<std::optional<double>>();
  auto out = std::make_shared<std::string>();
  AddCommon(cmd, args.get());
  AddNumber(cmd, "--mu", mu.get(), 0.0, 3.0,
            "Advance ratio (default: the case's flight.mu); above 1 only with trim.type = fixed");
  cmd->add_option("--output", *out,
                  "Also write DIR/tip_response.csv, DIR/exponents.csv and DIR/analysis.json");
  auto convergence = std::make_shared<bool>(false);
  auto convergence_tol = std::make_shared<std::optional<double>>();
  cmd->add_flag("--convergence", *convergence,
                "Basis convergence: the least damped exponents for growing modal bases");
  AddNumber(cmd, "--convergence-tol", convergence_tol.get(), 1e-8, 1.0,
            "Tolerance on the real parts for --convergence, per rev")
      ->default_str("0.001");
  cmd->callback([args, mu, out, convergence, convergence_tol]() {
    std::optional<Structure> structure;
    std::string warning;
    Case c =
        LoadCase(args->case_file, args->sets, ModelCheck(Use::kAnalysis, &structure, &warning));
    if (!warning.empty()) std::cerr << "rotoraero: warning: " << warning << "\n";
    double m = mu->value_or(c.flight.mu);
    CheckAnalysisMu(c, m, "--mu");
    if (*convergence) {
      if (c.model.type != ModelType::kElasticBlade)
        throw InputError(args->case_file, "model.type",
                         "--convergence needs the elastic-blade model");
      if (!out->empty()) throw InputError("--output: not available with --convergence");
      auto load = [&](const std::vector<std::string>& overrides) {
        std::vector<std::string> sets = args->sets;
        sets.insert(sets.end(), overrides.begin(), overrides.end());
        return LoadCase(args->case_file, sets, ModelCheck(Use::kAnalysis));  // each basis
      };
      BasisConvergence b = RunBasisConvergence(load, c, m, convergence_tol->value_or(1e-3));
      if (args->format == "json")
        std::cout << ConvergenceJson(b).dump(2) << "\n";
      else
        std::cout << ConvergenceTable(b);
      if (b.failed()) g_status = 1;
      return;
    }
    if (!out->empty()) CheckOutputDirectory(*out, "--output");
    AnalysisResult r;
    if (c.model.type == ModelType::kRigidFlap) {
      r = AnalyzeRigidFlap(c, m);
    } else {
      WarnSize(c, *structure);
      // A progress line per quasilinearization iteration once the solve is slow (> 1 s).
      double solving = 0.0;
      ScopedIterationObserver progress([&solving](const QuasilinearizationIteration& it) {
        solving += it.seconds;
        // A failed iteration has no change (NaN); its failure is reported below.
        if (solving > 1.0 && !std::isnan(it.response_change))
          std::cerr << fmt::format(
              "rotoraero: quasilinearization iteration {}: response change {:.3g}, exponent "
              "change {:.3g} ({:.1f} s, {:.1f} s in all)\n",
              it.iteration, it.response_change, it.exponent_change, it.seconds, solving);
      });
      r = Analyze(c, *structure, m);
    }
    nlohmann::json j = AnalysisJson(c.name, r);
    if (args->format == "json")
      std::cout << JsonText(j) << "\n";
    else
      std::cout << AnalysisTable(c.name, r);
    if (!out->empty()) {
      FileSet files;  // all three files or none
      WriteAnalysisCsv(*out, r);
      WriteJson(std::filesystem::path(*out) / "analysis.json", j);
      files.Commit();
    }
    if (!r.ok()) {
      std::cerr << "rotoraero: " << r.failure << "\n";
      g_status = 1;
    }
  });
}

// One warning for all the plots of a run that could not be drawn.
void WarnPlots(bool no_gnuplot, const std::string& warning) {
  if (no_gnuplot)
    std::cerr << "rotoraero: warning: gnuplot not found: data and plot scripts (.gp) written, "
                 "no images (apt-get install gnuplot-nox)\n";
  else if (!warning.empty())
    std::cerr << "rotoraero: warning: " << warning << "\n";
}

// Prints what a run wrote, and the plot warning.
void ReportFiles(const SweepOutput& out) {
  for (const auto& f : out.files) std::cout << "  wrote " << f.string() << "\n";
  for (const PlotResult& p : out.plots)
    if (p.status == PlotStatus::kOk)
      std::cout << "  wrote " << p.png.string() << " (and .svg, .gp)\n";
  WarnPlots(out.no_gnuplot, out.plot_warning);
}

struct SweepArgs {
  CommonArgs common;
  std::optional<std::string> mu;
  std::vector<std::string> vary;
  int jobs = 0;
  std::string output;
  std::optional<double> tip_mu;
  bool no_plots = false;
  bool no_track = false;
};

void RegisterSweep(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep",
      "Trim, response and Floquet stability at every combination of advance ratio and\n"
      "varied case keys, in parallel; writes CSV, JSON and plots (docs/user-guide.md).");
  auto a = std::make_shared<SweepArgs>();
  AddCommon(cmd, &a->common);
  cmd->add_option("--mu", a->mu, "Advance ratios: start:stop:step or a,b,c (default: the case's)")
      ->type_name("RANGE");
  cmd->add_option("--vary", a->vary,
                  "Vary a case key: KEY=start:stop:step or KEY=a,b,c, e.g. blade.x_I=-0.05,0,0.05 "
                  "(repeatable; every combination is run)")
      ->type_name("KEY=VALUES");
  cmd->add_option("--jobs,-j", a->jobs, "Threads (0: all cores)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd->add_option("--output,-o", a->output, "Directory for results.csv, results.json, plots")
      ->required();
  AddNumber(cmd, "--tip-mu", &a->tip_mu, 0.0, 1.0,
            "Advance ratio of the tip torsion plot (default: largest)");
  cmd->add_flag("--no-plots", a->no_plots, "Write the data only");
  cmd->add_flag("--no-track", a->no_track,
                "Skip the cross-check of the labels by MAC tracking along mu (every point is\n"
                "labelled alone either way)");
  cmd->callback([a]() {
    SweepSpec spec = ParseSweepSpec(a->mu, a->vary);
    // Load the base case once first, so a bad file or --set is reported on its own.
    Case base;
    const CaseSource source = ReadCaseSource(a->common.case_file, a->common.sets, &base);
    std::string warning;  // the first point's
    auto load = [&](const std::vector<std::string>& overrides) {
      return LoadSweepPointCase(
          source, overrides,
          ModelCheck(Use::kAnalysis, nullptr, warning.empty() ? &warning : nullptr));
    };
    std::optional<Progress> progress;
    SweepOptions opt{.jobs = a->jobs, .track = !a->no_track};
    opt.on_start = [&](int total) {  // every point loaded, nothing computed yet
      CheckOutputDirectory(a->output, "--output");
      if (!warning.empty()) std::cerr << "rotoraero: warning: " << warning << "\n";
      progress.emplace(total, "points");
    };
    opt.on_point = [&](const SweepPointResult& p) {
      if (!p.result.ok())
        progress->Print("  point " + p.point.Label() + " failed: " + p.result.failure);
      progress->Done(p.point.Label(), p.result.ok());
    };
    SweepResult r = RunSweep(load, spec, opt);
    progress->Finish();
    SweepOutput out = WriteSweepOutput(a->output, base.name, spec, r,
                                       {.plots = !a->no_plots, .tip_mu = a->tip_mu});
    if (a->common.format == "json") {
      std::cout << JsonText(SweepJson(base.name, spec, r)) << "\n";
      WarnPlots(out.no_gnuplot, out.plot_warning);
    } else {
      std::cout << fmt::format("Sweep of '{}': {} points on {} threads in {}, {} failed\n\n",
                               base.name, r.points.size(), r.jobs, FormatDuration(r.seconds),
                               r.failed());
      std::cout << SweepSummaryTable(spec, r) << "\n";
      ReportFiles(out);
    }
    if (r.failed() > 0) g_status = 1;
  });
}

void RegisterPaper(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "paper",
      "Recompute Celi & Friedmann (1988): Table 1 and Figures 1 to 12 from the shipped\n"
      "baselines, with CSV data, plots and DIR/REPORT.md comparing each with the paper.");
  auto only = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out/paper");
  auto jobs = std::make_shared<int>(0);
  auto no_plots = std::make_shared<bool>(false);
  cmd->add_option("--only", *only, "Items to run, e.g. table1,fig4,fig5 (default: all)")
      ->type_name("LIST")
      ->check(CLI::Validator(
          [](std::string& v) {
            return v.find_first_not_of(" ,") == std::string::npos
                       ? std::string("names no item (omit --only to run all)")
                       : std::string();
          },
          "LIST"));
  cmd->add_option("--output,-o", *out, "Directory for REPORT.md, data and plots")
      ->capture_default_str();
  cmd->add_option("--jobs,-j", *jobs, "Threads (0: all cores)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd->add_flag("--no-plots", *no_plots, "Write the data and report without images");
  cmd->callback([=]() {
    PaperOptions opt{.output = *out, .items = ParsePaperItems(*only), .jobs = *jobs,
                     .plots = !*no_plots};
    CheckOutputDirectory(*out, "--output");
    Progress progress(PaperAnalysisCount(opt.items), "analyses");
    opt.on_point = [&](const std::string& label, bool ok) {
      if (!ok) progress.Print("  " + label + " failed");
      progress.Done(label, ok);
    };
    PaperSummary s = RunPaper(opt);
    progress.Finish();
    std::cout << fmt::format("Celi & Friedmann (1988): {} analyses on {} threads in {}, {} failed{}\n",
                             s.analyses, s.jobs, FormatDuration(s.seconds), s.failed,
                             s.trim_failed ? fmt::format(" ({} coupled-trim points without a "
                                                         "trim, see the report)",
                                                         s.trim_failed)
                                           : "");
    std::cout << fmt::format("  {:<13} {:<18} {:<18} {}\n", "item", "paper's basis",
                             "converged basis", "the paper");
    for (const auto& v : s.verdicts) {
      std::string paper = v.paper;
      if (paper.size() > 70) {
        size_t cut = 67;
        while (cut > 0 && (static_cast<unsigned char>(paper[cut]) & 0xC0) == 0x80) --cut;
        paper = paper.substr(0, cut) + "...";  // at a UTF-8 character boundary
      }
      const std::string converged = v.converged.substr(0, v.converged.find(" ("));
      std::cout << fmt::format("  {:<13} {:<18} {:<18} {}\n", v.item,
                               v.verdict.substr(0, v.verdict.find(" (")),
                               converged.empty() ? "-" : converged, paper);
    }
    std::cout << "  report: " << (std::filesystem::path(*out) / "REPORT.md").string() << "\n";
    WarnPlots(s.no_gnuplot, s.plot_warning);
    if (s.failed > 0) g_status = 1;
  });
}

}  // namespace

void RegisterCommands(CLI::App& app) {
  RegisterPaper(app);
  RegisterModes(app);
  RegisterTrim(app);
  RegisterAnalyze(app);
  RegisterSweep(app);
}

int ExitStatus() { return g_status; }

}  // namespace rotoraero
