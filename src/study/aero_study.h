// `rotoraero aero-study` (docs/aero-study.md): what the refined aerodynamic models change
// for the paper's two baselines. For each baseline (the blades of Celi & Friedmann's
// Figs. 4 and 8, cases/stiff-inplane.toml and cases/soft-inplane.toml) and each VARIANT
// (a name and case-key overrides, applied as --set is, io/case_overrides.h), a sweep over
// the advance ratio of the least damped flap, lag and torsion exponents; written as CSV,
// gnuplot plots and DIR/aero-study.md, whose sentences about results are computed from
// the runs. A variant whose overrides the case reader rejects (a key this build does not
// know) is reported as not run with the reader's message; a point whose solver fails is
// reported with its termination, never as a number.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/case.h"
#include "study/sweep.h"

namespace rotoraero {

// One aerodynamic model of the study: case-key overrides on top of the baseline.
struct AeroVariant {
  std::string id;                           // file-safe, a plot filter: "naca0012"
  std::string name;                         // for the report and legends: "NACA 0012, M_tip 0.6"
  std::vector<std::string> overrides = {};  // "aero.model=table", as --set takes them
  std::string unavailable = {};             // not "": not run, for this reason (a missing file)
};

// The study's variants, the first the reference the others are compared with: the
// paper's quasi-steady model; the shipped NACA 0012 table (FindAirfoilTable with
// `cases_dir`, as an absolute path) at a tip Mach number of 0.6; quasi-steady with the
// Prandtl-Glauert factor at the same tip Mach number; Drees linear inflow; Pitt-Peters
// dynamic inflow. The one table of the study. If the table is not found the NACA 0012
// variant is `unavailable` (with FindAirfoilTable's message), unless `cases_dir` was
// given: then FindAirfoilTable's InputError is thrown.
std::vector<AeroVariant> DefaultAeroVariants(
    const std::optional<std::filesystem::path>& cases_dir = std::nullopt);

// The overrides as the report quotes them: `a=1`, `b=2`, or (none); an airfoil table by its
// file name (the runs read it at an absolute path that depends on the machine).
std::string OverridesText(const std::vector<std::string>& overrides);

// The shipped airfoil table `name` ("naca0012.c81"): DIR/airfoils/NAME for the first
// `cases_dir` if given, else the first of: the installed cases directory next to the
// running executable (BIN/../share/rotoraero/cases), the configured install prefix's and
// the source tree's cases/. Throws InputError if it is not there: at `option` for a
// given `cases_dir`, else naming the paths tried and `option`.
std::filesystem::path FindAirfoilTable(const std::string& name,
                                       const std::optional<std::filesystem::path>& cases_dir,
                                       const std::string& option = "--cases-dir");

// A blade of the study: a baseline and the figure whose mode it follows.
struct AeroStudyBlade {
  std::string id;     // CSV and plot stem: "stiff-inplane"
  std::string title;  // "stiff in-plane blade"
  int figure = 0;     // the paper's figure of this baseline's stability (4, 8)
  std::string mode;   // that figure's mode: "lag1"
  // The baseline with overrides (study sets, then the variant's, then flight.mu).
  std::function<Case(const std::vector<std::string>&)> load;
};

// The baselines of Figs. 4 and 8 (the x_I = 0 curves; study/paper_claims.h), from the
// compiled-in case files as `rotoraero paper` reads them.
std::vector<AeroStudyBlade> PaperBaselines();

// The overrides of every run that mirror the paper's figures: its six coupled modes and
// its single-pass integration (study/paper_runs.h).
std::vector<std::string> PaperFigureSets();

struct AeroStudyOptions {
  std::filesystem::path output = {};        // DIR
  std::vector<double> mu = {};              // the sweep; empty: the paper's figure grid
  std::vector<AeroVariant> variants = {};   // the first is the reference
  std::vector<AeroStudyBlade> blades = {};  // empty: PaperBaselines()
  std::vector<std::string> sets = {};       // before each variant's (e.g. PaperFigureSets())
  std::string basis_note = {};              // how `sets` chose the basis, for the report
  int jobs = 0;                             // threads, 0: all cores
  bool plots = true;
  // Called once, after the input checks and before any work.
  std::function<void()> on_start = nullptr;
  // Progress: one call per analysis finished (label, ok), from worker threads.
  std::function<void(const std::string&, bool)> on_point = nullptr;
  // A variant not run on a blade (label, the case reader's message, its points).
  std::function<void(const std::string&, const std::string&, int)> on_not_run = nullptr;
};

// The least damped exponent of one mode family (or one label) at one point.
struct AeroStudyExponent {
  std::string mode;  // its label ("lag1"); "" none
  double real = 0.0, imag = 0.0;
};

// One variant on one blade.
struct AeroStudyRun {
  std::string blade;  // AeroStudyBlade::id
  AeroVariant variant;
  std::string not_run;  // the reason the variant was not run ("" it was)
  SweepResult sweep;    // its points in mu order (empty if not run)
};

struct AeroStudySummary {
  int analyses = 0;  // analyses run
  int failed = 0;    // of those
  int not_run = 0;   // (blade, variant) pairs not run
  int jobs = 1;
  double seconds = 0.0;
  bool no_gnuplot = false;
  std::string plot_warning;
  std::vector<std::filesystem::path> files;  // aero-study.md first
  std::vector<AeroStudyRun> runs;            // by blade, then variant
};

// Number of analyses RunAeroStudy would run (for a progress total).
int AeroStudyAnalysisCount(const AeroStudyOptions& options);

// The least damped exponent of family `type` ("lag": labels lag1, lag2, ...) or, when
// `label` is true, of the one label `type`, at a converged point; mode "" if none.
AeroStudyExponent LeastDamped(const AnalysisResult& r, const std::string& type, bool label = false);

// Runs every blade with every variant and writes DIR/aero-study.md, DIR/BLADE.csv (one
// row per variant and mu: the least damped flap, lag and torsion exponents with their
// labels, the figure mode's, the termination) and the plots. The reference variant's
// cases are loaded first at every mu: a problem there (a bad mu, a bad study set) is an
// InputError of the study, thrown before any work, as for an empty variant list; a later
// variant whose cases the reader rejects is not run, with its message. FileError if DIR
// cannot be written.
AeroStudySummary RunAeroStudy(const AeroStudyOptions& options);

}  // namespace rotoraero
