#include "io/sweep_spec.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "core/error.h"
#include "core/format.h"
#include "io/table_writer.h"

namespace rotoraero {

namespace {

constexpr const char* kShapeHint = "expected start:stop:step or a comma-separated list";
// Decimal places beyond which range values are left unsnapped.
constexpr int kMaxSnapDecimals = 40;

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> Split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    const size_t end = s.find(sep, start);
    parts.push_back(Trim(s.substr(start, end - start)));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

// `where` is "--mu '0:0.5'", the prefix of every message.
double ParseNumber(const std::string& where, std::string_view token) {
  if (token.empty()) throw InputError(where + ": empty value; " + kShapeHint);
  std::string_view digits = token;
  if (digits.front() == '+') digits.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() ||
      (digits.size() < token.size() && (digits.front() == '-' || digits.front() == '+'))) {
    throw InputError(where + ": '" + std::string(token) + "' is not a number");
  }
  if (!std::isfinite(v)) {
    throw InputError(where + ": values must be finite, got '" + std::string(token) + "'");
  }
  return v;
}

// Decimal places of a number as written: "0.05" -> 2, "1.5e-3" -> 4, "2e3" -> 0.
int DecimalPlaces(std::string_view token) {
  const size_t e = token.find_first_of("eE");
  const std::string_view mantissa = token.substr(0, e);
  const size_t dot = mantissa.find('.');
  const long fraction = dot == std::string_view::npos ? 0 : mantissa.size() - dot - 1;
  long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view ex = token.substr(e + 1);
    if (!ex.empty() && ex.front() == '+') ex.remove_prefix(1);
    std::from_chars(ex.data(), ex.data() + ex.size(), exponent);
  }
  return static_cast<int>(std::clamp<long>(fraction - exponent, 0, kMaxSnapDecimals + 1));
}

// `v` rounded to `decimals` places if that moves it by at most `tolerance`, else `v`.
double Snap(double v, int decimals, double tolerance) {
  if (decimals > kMaxSnapDecimals) return v;
  const std::string text = fmt::format("{:.{}f}", v, decimals);
  const double r = std::strtod(text.c_str(), nullptr);
  if (!(std::abs(r - v) <= tolerance)) return v;
  return r == 0 ? 0.0 : r;  // no "-0"
}

std::vector<double> ParseRange(const std::string& where, std::string_view text) {
  const auto parts = Split(text, ':');
  if (parts.size() != 3) throw InputError(where + ": " + kShapeHint);
  const double start = ParseNumber(where, parts[0]);
  const double stop = ParseNumber(where, parts[1]);
  const double step = ParseNumber(where, parts[2]);
  if (!(step > 0)) {
    throw InputError(where + ": step must be > 0, got " + std::string(parts[2]));
  }
  if (stop < start) {
    throw InputError(where + ": stop " + std::string(parts[1]) + " is less than start " +
                     std::string(parts[0]));
  }
  // Round-off in (stop - start) / step must not drop the stop value.
  const double intervals = std::floor((stop - start) / step + 1e-9);
  if (!(intervals < kMaxSweepPoints)) {
    throw InputError(
        fmt::format("{}: more than {} values; use a larger step", where, kMaxSweepPoints));
  }
  const int n = static_cast<int>(intervals) + 1;
  const double tolerance = 1e-9 * step;
  const int decimals = std::max(DecimalPlaces(parts[0]), DecimalPlaces(parts[2]));
  std::vector<double> values;
  values.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double raw = start + i * step;
    if (i + 1 == n && std::abs(raw - stop) <= tolerance) {
      values.push_back(stop);
    } else {
      values.push_back(i == 0 ? start : Snap(raw, decimals, tolerance));
    }
  }
  return values;
}

std::vector<double> ParseValuesAt(const std::string& where, std::string_view text) {
  text = Trim(text);
  if (text.empty()) {
    throw InputError(where + ": expected a value, start:stop:step or a comma-separated list");
  }
  const bool range = text.find(':') != std::string_view::npos;
  const bool list = text.find(',') != std::string_view::npos;
  if (range && list) throw InputError(where + ": " + kShapeHint);
  if (range) return ParseRange(where, text);
  std::vector<double> values;
  for (std::string_view token : Split(text, ',')) {
    if (token.empty()) throw InputError(where + ": empty value in the list");
    const double v = ParseNumber(where, token) + 0.0;  // -0 becomes 0
    if (std::find(values.begin(), values.end(), v) != values.end()) {
      throw InputError(where + ": value " + FormatOverrideValue(v) + " is given twice");
    }
    values.push_back(v);
    if (values.size() > static_cast<size_t>(kMaxSweepPoints)) {
      throw InputError(fmt::format("{}: more than {} values", where, kMaxSweepPoints));
    }
  }
  return values;
}

bool IsDottedKey(std::string_view key) {
  if (key.empty() || key.front() == '.' || key.back() == '.') return false;
  if (key.find('.') == std::string_view::npos || key.find("..") != std::string_view::npos) {
    return false;
  }
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

std::string ShortKey(const std::string& key) {
  const size_t dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

SweepValue ValueAt(const std::string& key, const std::vector<double>& values, int index) {
  const double v = values[index];
  return SweepValue{key, FormatOverrideValue(v), v, index};
}

}  // namespace

std::vector<double> ParseSweepValues(std::string_view option, std::string_view text) {
  return ParseValuesAt(std::string(option) + " '" + std::string(text) + "'", text);
}

std::string FormatOverrideValue(double v) { return FormatDouble(v); }

SweepAxis ParseVaryOption(std::string_view text) {
  const std::string where = "--vary '" + std::string(text) + "'";
  const size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    throw InputError(where + ": expected key=values, e.g. blade.x_I=-0.05,0,0.05");
  }
  const std::string key(Trim(text.substr(0, eq)));
  if (!IsDottedKey(key)) {
    throw InputError(where + ": '" + key + "' is not a dotted case key such as blade.x_I");
  }
  if (key == "flight.mu") throw InputError(where + ": use --mu to vary the advance ratio");
  return SweepAxis{key, ParseValuesAt(where, text.substr(eq + 1))};
}

std::vector<std::string> SweepPoint::Overrides() const {
  std::vector<std::string> out;
  if (mu) out.push_back(mu->key + "=" + mu->text);
  for (const SweepValue& v : values) out.push_back(v.key + "=" + v.text);
  return out;
}

std::string SweepPoint::Label() const {
  std::string out;
  auto add = [&out](const SweepValue& v) {
    if (!out.empty()) out += ' ';
    out += ShortKey(v.key) + "=" + v.text;
  };
  if (mu) add(*mu);
  for (const SweepValue& v : values) add(v);
  return out;
}

std::size_t SweepSpec::NumPoints() const {
  std::size_t n = mu.empty() ? 1 : mu.size();
  for (const SweepAxis& a : vary) n *= a.values.size();
  return n;
}

std::vector<SweepPoint> SweepSpec::Points() const {
  const std::size_t n = NumPoints();
  ROTORAERO_ASSERT(n <= static_cast<std::size_t>(kMaxSweepPoints));
  std::vector<SweepPoint> points(n);
  for (std::size_t p = 0; p < n; ++p) {
    SweepPoint& point = points[p];
    point.index = static_cast<int>(p);
    std::size_t rest = p;
    if (!mu.empty()) {
      point.mu = ValueAt("flight.mu", mu, static_cast<int>(rest % mu.size()));
      rest /= mu.size();
    }
    point.values.resize(vary.size());
    for (std::size_t a = vary.size(); a-- > 0;) {
      const auto& values = vary[a].values;
      point.values[a] = ValueAt(vary[a].key, values, static_cast<int>(rest % values.size()));
      rest /= values.size();
    }
  }
  return points;
}

SweepSpec ParseSweepSpec(const std::optional<std::string>& mu,
                         const std::vector<std::string>& vary) {
  SweepSpec spec;
  if (mu) spec.mu = ParseSweepValues("--mu", *mu);
  std::size_t total = spec.mu.empty() ? 1 : spec.mu.size();
  for (const std::string& text : vary) {
    SweepAxis axis = ParseVaryOption(text);
    for (const SweepAxis& other : spec.vary) {
      if (other.key == axis.key) {
        throw InputError("--vary '" + text + "': " + axis.key + " is already varied");
      }
    }
    total *= axis.values.size();
    if (total > static_cast<std::size_t>(kMaxSweepPoints)) {
      throw InputError(fmt::format("--vary '{}': the sweep would have {} points, more than {}",
                                   text, total, kMaxSweepPoints));
    }
    spec.vary.push_back(std::move(axis));
  }
  return spec;
}

}  // namespace rotoraero
