// Files of a sweep (docs/user-guide.md, "Sweeps"): results.csv (one row per point and
// mode), points.csv (one row per point: trim, iterations, cost, failure),
// tip_response.csv, results.json, and plots drawn from those CSV files.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/plot.h"
#include "io/sweep_spec.h"
#include "io/table_writer.h"
#include "study/sweep.h"

namespace rotoraero {

// point, <varied keys>, mu, mode, real, imag, converged, ambiguous, participation, failure.
// A point without exponents (trim or response failed early) has one row with mode "",
// real and imag nan. Unlabelled exponents have mode "?".
CsvTable SweepExponentTable(const SweepSpec& spec, const SweepResult& r);
// point, <varied keys>, mu, ok, theta0_deg, theta1c_deg, theta1s_deg, alpha_deg, lambda,
// iterations, function_evaluations, seconds, failure.
CsvTable SweepPointTable(const SweepSpec& spec, const SweepResult& r);
// point, <varied keys>, mu, psi_deg, flap, lag, torsion_deg.
CsvTable SweepTipTable(const SweepSpec& spec, const SweepResult& r);
nlohmann::json SweepJson(const std::string& case_name, const SweepSpec& spec, const SweepResult& r);

// Mode labels found in the sweep, sorted (flap1, flap2, lag1, ...); "?" excluded.
std::vector<std::string> SweepModeLabels(const SweepResult& r);

// One series filter per varied key for the line of point `first` ("blade.x_I" = "-0.05"),
// and its legend ("x_I = -0.05"; "" with nothing varied).
std::vector<PlotFilter> LineFilters(const SweepPoint& first);
std::string LineTitle(const SweepPoint& first);
// Indices of the first point of each line of constant non-mu values.
std::vector<int> LineStarts(const SweepSpec& spec, const SweepResult& r);

struct SweepOutputOptions {
  bool plots = true;
  // Azimuth plot of the tip torsion at the mu of the sweep nearest this (default: the
  // largest mu).
  std::optional<double> tip_mu = std::nullopt;
};

struct SweepOutput {
  std::vector<std::filesystem::path> files;  // data files written
  std::vector<PlotResult> plots;
  bool no_gnuplot = false;   // gnuplot missing: scripts written, no images
  std::string plot_warning;  // first failure message of a plot, if any
};

// Writes the files into `dir` (created if missing); throws InputError if it cannot. The
// four data files are written as one set (all or none, io/table_writer.h); the plots
// of an earlier sweep into `dir` are removed first, so none is left stale.
SweepOutput WriteSweepOutput(const std::filesystem::path& dir, const std::string& case_name,
                             const SweepSpec& spec, const SweepResult& r,
                             const SweepOutputOptions& options = {});

// One line per point for the terminal: values, mu, iterations, least stable mode.
std::string SweepSummaryTable(const SweepSpec& spec, const SweepResult& r);

// The least stable labelled mode of a result (largest real part), or nullptr.
const IdentifiedMode* LeastStable(const AnalysisResult& r);

}  // namespace rotoraero
