// A small gnuplot driver: writes NAME.gp next to a CSV data file and runs gnuplot on it
// to make NAME.png (pngcairo, 900x600) and NAME.svg. The script stays, so users can
// restyle it and rerun `gnuplot NAME.gp` in its directory (docs/plots.md).
// Plotting never throws: problems come back in a PlotResult.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rotoraero {

// Rows whose column `column` reads exactly `value` (compared as text; numbers written by
// FormatDouble compare equal to FormatDouble of the same double).
struct PlotFilter {
  std::string column;
  std::string value;
};

enum class SeriesStyle { kLinesPoints, kLines, kPoints, kDashed, kBoxes };

// One curve: column `y` against the plot's x column, over the rows matching every filter.
// Rows must be ordered by x within a series; other rows may come in between. Rows whose
// y is nan are skipped, and the line joins their neighbours.
struct PlotSeries {
  std::string y;
  std::vector<PlotFilter> where;
  std::string title;  // legend entry; empty: none
  SeriesStyle style = SeriesStyle::kLinesPoints;
};

struct PlotAxis {
  std::string label;  // "advance ratio μ" (UTF-8; no markup)
  std::string unit;   // "1/rev", "-"; shown as "label [unit]" if not empty
};

struct PlotSpec {
  std::string title;
  std::string x;  // x column
  PlotAxis x_axis;
  PlotAxis y_axis;
  std::vector<PlotSeries> series = {};
  std::optional<double> x_min = std::nullopt;  // x range (default: gnuplot's)
  std::optional<double> x_max = std::nullopt;
  double x_tic = 0.0;                          // x tic spacing (0: gnuplot's)
  bool x_log = false;                          // logarithmic x axis
  std::string x_tic_labels = "";               // column whose text labels the x tics (bar charts)
  std::optional<double> y_min = std::nullopt;  // y range lower end (default: gnuplot's)
  bool zero_line = false;                      // dashed y = 0, kept in the y range
  bool shade_unstable = false;                 // light fill over y > 0, with a legend entry
  std::string unstable_title = "unstable";
};

// The tip torsion over one revolution (the paper's Fig. 12): x the column psi_deg over 0 to
// 360 deg, y the elastic torsion in degrees, a zero line; the series are the caller's.
PlotSpec TipTorsionPlot(std::string title);

enum class PlotStatus {
  kOk,         // script, PNG and SVG written
  kNoGnuplot,  // script written; gnuplot is not on PATH
  kFailed,     // see message; the script is written unless the spec or data were bad
};

struct PlotResult {
  PlotStatus status = PlotStatus::kFailed;
  std::filesystem::path script;  // DIR/NAME.gp
  std::filesystem::path png;     // DIR/NAME.png
  std::filesystem::path svg;     // DIR/NAME.svg
  // One line for the user: why, when status != kOk; with kOk, the first warning gnuplot
  // gave, if any ("... warning: Skipping data file with no valid points").
  std::string message;
};

// The gnuplot executable on PATH, looked up once (thread-safe); nullopt if none.
const std::optional<std::filesystem::path>& FindGnuplot();

// The script plotting `data_file` (a name relative to the script's directory) with
// output files NAME.png and NAME.svg. `columns` is the CSV header; every column the spec
// names must be in it (asserted).
std::string GnuplotScript(const PlotSpec& spec, const std::string& data_file,
                          const std::vector<std::string>& columns, const std::string& name);

// Writes DIR/NAME.gp for `data` (DIR/x.csv; NAME defaults to its stem) and runs
// `gnuplot` (FindGnuplot() unless given) on it in DIR, killing it after 60 s. A sweep
// that makes several plots should print one warning for all kNoGnuplot results.
PlotResult WritePlot(const std::filesystem::path& data, const PlotSpec& spec,
                     const std::string& name = "");
PlotResult WritePlot(const std::filesystem::path& data, const PlotSpec& spec,
                     const std::string& name, const std::optional<std::filesystem::path>& gnuplot);

}  // namespace rotoraero
