// The one table of the case-file keys (docs/case-file.md): for each dotted key the Case
// member it sets, its type, unit, valid range or choices and its documentation. It drives
// the reader (io/case_reader.h), the overrides (io/case_overrides.h), the validation of
// each key's range (io/case_validation.h), the "did you mean" of an unknown key and the
// generated key reference of docs/case-file.md; the defaults are those of a
// default-constructed Case (analysis/case.h).
#pragma once

#include <functional>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "analysis/case.h"
#include "core/format.h"

namespace rotoraero {

// Bounds of the elastic blade beyond which its finite-element eigenproblem is not
// meaningful in double precision (docs/case-file.md, "Bounds of the blade").
inline constexpr double kMinMass = 1e-3;  // m / m0
inline constexpr double kMaxMass = 1e3;
inline constexpr double kMaxStiffness = 1e6;       // EI, GJ / (m0 Omega^2 R^4)
inline constexpr double kMaxTarget = 100.0;        // per rev
inline constexpr double kMinElementLength = 1e-4;  // fraction of the blade length
inline constexpr int kMaxElements = 1000;
inline constexpr double kMaxStiffnessRatio = 1e12;  // beta_b, beta_t of the docs
// Work limits: beyond them a run takes hours and gains nothing.
inline constexpr int kMaxRk4Steps = 1000000;
inline constexpr int kMaxIterations = 1000;

// Degrees of freedom per element after the root constraints: flap and lag (displacement,
// slope) and torsion (end rotation, midelement rotation), each 2 per element.
inline constexpr int kDofsPerElement = 6;
inline constexpr int kDofsPerElementAndDof = 2;

// Numbers in messages and the key reference: FormatDouble (core/format.h), the shortest
// text that reads back to the same double ("0.05498", "1e-06"); lists "[0, 0.5, 1]".
std::string KeyNumberList(const std::vector<double>& v);
// x strictly increasing from exactly 0 to exactly 1, at least 2 entries.
bool IsUnitGrid(const std::vector<double>& x);

// An interval, possibly unbounded, optionally with one more allowed value outside it
// ("0 or in [8, 4096]").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  std::optional<double> also;

  bool Contains(double v) const;
  // "in [0, 0.5)", "> 0", "0 or in [8, 4096]": what a message says after "must be".
  std::string Text() const;
  // As Text, without the leading "in ": the key reference's "valid" column.
  std::string Interval() const;
};

Range AtLeast(double lo);
Range Above(double lo);
Range Closed(double lo, double hi);
Range LeftOpen(double lo, double hi);
Range RightOpen(double lo, double hi);
// `r`, and also `value` ("0 or in [8, 4096]").
Range OrValue(double value, Range r);

enum class KeyType { kString, kEnum, kBoolean, kInteger, kNumber, kDistribution, kNumberArray };

// A key's value in the Case: the text of a string or enum key, and the value of the others.
using CaseValue = std::variant<std::string, bool, int, double, Distribution, std::vector<double>>;

// How a key reaches its Case member; made by Member or EnumMember from an accessor.
struct KeyBinding {
  KeyType type = KeyType::kNumber;
  bool optional = false;             // an std::optional member: unset is "not given"
  std::vector<std::string> choices;  // enum: the names, in the order of the docs
  // Sets the member; the value has the alternative of `type` (an enum name in `choices`).
  std::function<void(Case&, CaseValue)> set;
  // The member's value, nullopt for an unset optional one.
  std::function<std::optional<CaseValue>(const Case&)> get;
};

// A range that replaces the key's range when `holds` (flight.mu at fixed controls).
struct RangeIf {
  Range range;
  std::string when;  // for the key reference, e.g. "with `trim.type = \"fixed\"`"
  std::function<bool(const Case&)> holds;
};

// One row of the table.
struct CaseKey {
  std::string key;  // dotted: "blade.targets.lag1"
  KeyBinding member;
  std::string unit;  // "" for none; shown in range messages and the key reference
  std::optional<Range> range;
  std::string doc;  // the "meaning" column of the key reference (Markdown)
  // Appended to the generated "valid" column: rules checked elsewhere (cross-key
  // validation, the model checks of study/case_check.h).
  std::string valid;
  // The "default" column, "{}" standing for the default of Case{}; empty: "{}".
  std::string default_doc;
  std::optional<RangeIf> range_if;
  // A rule of this key beyond its range, checked in table order with the ranges:
  // returns "" or the message (blade.nodes).
  std::function<std::string(const Case&)> rule;

  bool is_string() const;  // string or enum: an override value may be unquoted
  const Range* RangeFor(const Case& c) const;
};

// The binding of a number, integer, boolean, optional number or integer, distribution, number
// array or string
// member, from an accessor `[](auto& c) -> auto& { return c.blade.chord; }`.
template <class Access>
KeyBinding Member(Access access) {
  using T = std::remove_cvref_t<decltype(access(std::declval<Case&>()))>;
  KeyBinding b;
  if constexpr (std::is_same_v<T, std::optional<double>> || std::is_same_v<T, std::optional<int>>) {
    using U = typename T::value_type;
    b.type = std::is_same_v<U, int> ? KeyType::kInteger : KeyType::kNumber;
    b.optional = true;
    b.set = [access](Case& c, CaseValue v) { access(c) = std::get<U>(v); };
    b.get = [access](const Case& c) -> std::optional<CaseValue> {
      const T& v = access(c);
      if (!v) return std::nullopt;
      return CaseValue(*v);
    };
    return b;
  } else {
    if constexpr (std::is_same_v<T, std::string>)
      b.type = KeyType::kString;
    else if constexpr (std::is_same_v<T, bool>)
      b.type = KeyType::kBoolean;
    else if constexpr (std::is_same_v<T, int>)
      b.type = KeyType::kInteger;
    else if constexpr (std::is_same_v<T, double>)
      b.type = KeyType::kNumber;
    else if constexpr (std::is_same_v<T, Distribution>)
      b.type = KeyType::kDistribution;
    else if constexpr (std::is_same_v<T, std::vector<double>>)
      b.type = KeyType::kNumberArray;
    else
      static_assert(sizeof(T) == 0, "no key type for this member; enums use EnumMember");
    b.set = [access](Case& c, CaseValue v) { access(c) = std::get<T>(std::move(v)); };
    b.get = [access](const Case& c) -> std::optional<CaseValue> { return CaseValue(access(c)); };
    return b;
  }
}

// The binding of an enum member and its names.
template <class E, class Access>
KeyBinding EnumMember(Access access, std::vector<std::pair<std::string, E>> names) {
  KeyBinding b;
  b.type = KeyType::kEnum;
  for (const auto& n : names) b.choices.push_back(n.first);
  b.set = [access, names](Case& c, CaseValue v) {
    const std::string& s = std::get<std::string>(v);
    for (const auto& [name, value] : names)
      if (name == s) access(c) = value;
  };
  b.get = [access, names](const Case& c) -> std::optional<CaseValue> {
    for (const auto& [name, value] : names)
      if (value == access(c)) return CaseValue(name);
    return CaseValue(std::string());
  };
  return b;
}

// Every key of the case file, in the order of analysis/case.h.
const std::vector<CaseKey>& CaseKeys();
// The row of a dotted key, nullptr if none.
const CaseKey* FindCaseKey(std::string_view key);
// The sections (dotted tables) that hold the keys, in table order: "case", ..., "blade",
// "blade.targets", ...
const std::vector<std::string>& CaseSections();
bool IsCaseSection(std::string_view key);
// "unknown key in [blade]; valid keys: ...; did you mean 'blade.x_I'?" (or "unknown
// section; ..."), for a dotted key that is neither a key nor a section.
std::string UnknownKeyMessage(const std::string& key);

// The key reference of one section: a Markdown table with the columns key, meaning, type,
// unit, default, valid.
void WriteCaseKeyReference(std::ostream& out, const std::string& section);
// `doc` with every block between "<!-- keys:begin SECTION -->" and "<!-- keys:end -->"
// replaced by the key reference of SECTION. Throws std::runtime_error if a block is
// malformed, names no section or a section has no block.
std::string UpdateCaseKeyReference(std::string_view doc);

}  // namespace rotoraero
