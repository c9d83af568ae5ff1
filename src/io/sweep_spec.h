// Parameter sweeps from the command line: `--mu 0:0.5:0.05` and
// `--vary blade.x_I=-0.05,0,0.05` (repeatable), expanded into the Cartesian product of
// all varied parameters. Keys are not checked here: each point becomes "key=value"
// overrides (io/case_overrides.h), which the case layer validates.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotoraero {

// Most values a range may produce, and most points a whole sweep may have.
inline constexpr int kMaxSweepPoints = 10000;

// The values of one option: "start:stop:step" (step > 0, stop included within
// round-off, at most kMaxSweepPoints values), "a,b,c" (distinct values, in the order
// given) or a single value. Range values are start + i step rounded to the decimal
// places of start and step (a change of at most 1e-9 step), so 0:0.5:0.1 gives exactly
// 0.3, not 0.30000000000000004. `option` ("--mu") starts every message; throws
// InputError ("--mu '0:0.5': expected start:stop:step or a comma-separated list").
std::vector<double> ParseSweepValues(std::string_view option, std::string_view text);

// The text of `v` as a TOML override value: the shortest string that reads back as
// exactly `v` ("0.3", "-0.05", "1e-08", "2"), "inf", "-inf" or "nan".
std::string FormatOverrideValue(double v);

// One varied parameter.
struct SweepAxis {
  std::string key;  // dotted case key, "blade.x_I"
  std::vector<double> values;
};

// "key=values" of --vary; throws InputError naming the option.
SweepAxis ParseVaryOption(std::string_view text);

// The value of one parameter at one sweep point.
struct SweepValue {
  std::string key;   // "blade.x_I"
  std::string text;  // FormatOverrideValue(value): "-0.05"
  double value = 0;
  int index = 0;  // position of the value in its axis
};

struct SweepPoint {
  int index = 0;                   // position in SweepSpec::Points()
  std::optional<SweepValue> mu;    // absent without --mu: the case's own flight.mu
  std::vector<SweepValue> values;  // one per --vary, in command-line order

  // {"flight.mu=0.3", "blade.x_I=-0.05"}: pass to LoadCase.
  std::vector<std::string> Overrides() const;
  // "mu=0.3 x_I=-0.05": last part of each key, for progress lines and legends.
  std::string Label() const;
};

struct SweepSpec {
  std::vector<double> mu;       // empty: the case's own flight.mu
  std::vector<SweepAxis> vary;  // command-line order

  // Product of the axis sizes (1 with nothing varied).
  std::size_t NumPoints() const;
  // Points of one line of constant --vary values: consecutive in Points().
  int PointsPerLine() const { return mu.empty() ? 1 : static_cast<int>(mu.size()); }
  // The Cartesian product, first --vary outermost and mu innermost (fastest), so
  // consecutive points step in mu with everything else fixed.
  std::vector<SweepPoint> Points() const;
};

// Builds a sweep from the --mu text (if given) and the --vary texts. Throws InputError
// for a malformed option, a key varied twice, flight.mu given to --vary (use --mu) or
// more than kMaxSweepPoints points in all.
SweepSpec ParseSweepSpec(const std::optional<std::string>& mu,
                         const std::vector<std::string>& vary);

}  // namespace rotoraero
