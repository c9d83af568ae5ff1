// The one place where numbers become text: messages, CSV cells, reports.
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace rotoraero {

// Six significant digits, as in "%.6g" (messages).
inline std::string Num(double x) { return fmt::format("{:.6g}", x); }

// The shortest text that reads back (strtod) as exactly `v`: "0.1", "-2", "1e-08",
// "1.2345678901234567e+20"; "nan", "inf" or "-inf" otherwise (CSV cells, keys).
inline std::string FormatDouble(double v) {
  if (std::isnan(v)) return "nan";  // not "-nan"
  return fmt::format("{}", v);
}

// FormatDouble without the exponent's leading zero, for prose: "1e-5", "0.001".
inline std::string FormatCompact(double v) {
  std::string s = FormatDouble(v);
  const size_t e = s.find("e-0");
  if (e != std::string::npos) s.erase(e + 2, 1);
  return s;
}

// `decimals` places ("%.5f"; with `sign`, "%+.5f"), "-" when `x` is not finite
// (a value the report does not have).
inline std::string Fixed(double x, int decimals, bool sign = false) {
  if (!std::isfinite(x)) return "-";
  return sign ? fmt::format("{:+.{}f}", x, decimals) : fmt::format("{:.{}f}", x, decimals);
}

// `digits` digits after the point in exponent form ("%.1e"), "-" when not finite.
inline std::string Scientific(double x, int digits) {
  return std::isfinite(x) ? fmt::format("{:.{}e}", x, digits) : "-";
}

// 100 x as a signed whole percentage ("+12 %"), "-" when not finite.
inline std::string SignedPercent(double x) {
  return std::isfinite(x) ? fmt::format("{:+.0f} %", 100 * x) : "-";
}

}  // namespace rotoraero
