#include "io/case_reader.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "core/error.h"

namespace rotoraero {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Source name given to values parsed from overrides; Where() reports it as is.
constexpr const char* kOverrideSource = "--set";

std::string Num(double v) { return fmt::format("{}", v); }

std::string List(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Num(v[i]);
  return s + "]";
}

std::string Trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return "";
  size_t e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

// x strictly increasing from exactly 0 to exactly 1, at least 2 entries.
bool IsUnitGrid(const std::vector<double>& x) {
  if (x.size() < 2 || x.front() != 0.0 || x.back() != 1.0) return false;
  for (size_t i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1])) return false;
  }
  return true;
}

// Valid UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF).
bool IsUtf8(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int n = 0;
    unsigned lo = 0x80, hi = 0xBF;
    if (c < 0x80) n = 0;
    else if (c >= 0xC2 && c <= 0xDF) n = 1;
    else if (c == 0xE0) n = 2, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEF) n = 2, hi = c == 0xED ? 0x9F : 0xBF;
    else if (c == 0xF0) n = 3, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) n = 3;
    else if (c == 0xF4) n = 3, hi = 0x8F;
    else return false;
    if (n > 0 && i + n >= s.size()) return false;  // truncated sequence
    for (int k = 1; k <= n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if (d < (k == 1 ? lo : 0x80) || d > (k == 1 ? hi : 0xBF)) return false;
    }
    i += n + 1;
  }
  return true;
}

bool HasControl(std::string_view s) {
  return std::any_of(s.begin(), s.end(), [](char ch) {
    return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f;
  });
}

// `s` with every byte that is not part of valid UTF-8, and every control character,
// replaced by '?' (for names taken from file names).
std::string Printable(std::string_view s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    size_t n = 1;
    while (n <= 4 && i + n <= s.size() && !IsUtf8(s.substr(i, n))) ++n;
    if (n > 4 || i + n > s.size() || HasControl(s.substr(i, n))) {
      out += '?';
      ++i;
    } else {
      out += s.substr(i, n);
      i += n;
    }
  }
  return out;
}

// Bounds of the elastic blade beyond which its finite-element eigenproblem is not
// meaningful in double precision (docs/case-file.md, "Bounds of the blade").
constexpr double kMinMass = 1e-3;               // m / m0
constexpr double kMaxMass = 1e3;
constexpr double kMaxStiffness = 1e6;           // EI, GJ / (m0 Omega^2 R^4)
constexpr double kMaxTarget = 100.0;            // per rev
constexpr double kMinElementLength = 1e-4;      // fraction of the blade length
constexpr int kMaxElements = 1000;
constexpr double kMaxStiffnessRatio = 1e12;     // beta_b, beta_t of the docs
// Work limits: beyond them a run takes hours and gains nothing.
constexpr int kMaxRk4Steps = 1000000;
constexpr int kMaxIterations = 1000;

// An interval, possibly unbounded above, with an optional unit for messages.
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;
  const char* unit = "";

  bool Contains(double v) const {
    if (!std::isfinite(v)) return false;
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string Text() const {
    std::string s;
    if (hi == kInf) {
      s = (lo_open ? "> " : ">= ") + Num(lo);
    } else {
      s = fmt::format("in {}{}, {}{}", lo_open ? "(" : "[", Num(lo), Num(hi), hi_open ? ")" : "]");
    }
    if (*unit) s += std::string(" ") + unit;
    return s;
  }
};

Range AtLeast(double lo, const char* unit = "") { return {lo, kInf, false, false, unit}; }
Range Above(double lo, const char* unit = "") { return {lo, kInf, true, false, unit}; }
Range Closed(double lo, double hi, const char* unit = "") { return {lo, hi, false, false, unit}; }
Range LeftOpen(double lo, double hi, const char* unit = "") { return {lo, hi, true, false, unit}; }
Range RightOpen(double lo, double hi, const char* unit = "") { return {lo, hi, false, true, unit}; }

// Maps a dotted key to the "where" of an InputError.
using Locator = std::function<std::string(const std::string& key)>;

class Checker {
 public:
  explicit Checker(Locator where) : where_(std::move(where)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    throw InputError(where_(key), key, message);
  }
  void Check(const std::string& key, double v, const Range& r) const {
    if (!r.Contains(v)) Fail(key, "must be " + r.Text() + ", got " + Num(v));
  }
  void Check(const std::string& key, const Distribution& d, const Range& r) const {
    if (!IsUnitGrid(d.x()) || d.f().size() != d.x().size()) {
      Fail(key, "x must be strictly increasing from 0 to 1, got " + List(d.x()));
    }
    for (size_t i = 0; i < d.f().size(); ++i) {
      if (r.Contains(d.f()[i])) continue;
      std::string at = d.IsUniform() ? "" : " at x = " + Num(d.x()[i]);
      Fail(key, "must be " + r.Text() + ", got " + Num(d.f()[i]) + at);
    }
  }

 private:
  Locator where_;
};

// A stiffness and the frequency target that may replace its level.
struct TargetLink {
  const char* stiffness;
  const char* target;
  Distribution BladeProperties::*distribution;
  std::optional<double> FrequencyTargets::*frequency;
};

constexpr TargetLink kTargetLinks[] = {
    {"blade.EI_flap", "blade.targets.flap1", &BladeProperties::EI_flap, &FrequencyTargets::flap1},
    {"blade.EI_lag", "blade.targets.lag1", &BladeProperties::EI_lag, &FrequencyTargets::lag1},
    {"blade.GJ", "blade.targets.torsion1", &BladeProperties::GJ, &FrequencyTargets::torsion1},
};

// Degrees of freedom per element after the root constraints: flap and lag (displacement,
// slope) and torsion (end rotation, midelement rotation), each 2 per element.
constexpr int kDofsPerElement = 6;
constexpr int kDofsPerElementAndDof = 2;

// [controls] against trim.type (docs/case-file.md): what a type needs, and nothing it
// would silently ignore.
void CheckControls(const Case& c, const Checker& k) {
  const ControlInputs& u = c.controls;
  const TrimType t = c.trim.type;
  auto range = [&](const char* key, const std::optional<double>& v, const Range& r) {
    if (v) k.Check(key, *v, r);
  };
  range("controls.theta0_deg", u.theta0_deg, Closed(-45, 45, "deg"));
  range("controls.theta1c_deg", u.theta1c_deg, Closed(-45, 45, "deg"));
  range("controls.theta1s_deg", u.theta1s_deg, Closed(-45, 45, "deg"));
  range("controls.shaft_deg", u.shaft_deg, Closed(-60, 60, "deg"));
  range("controls.lambda", u.lambda, Closed(-1, 1));
  if (t == TrimType::kFixed) {
    const std::pair<const char*, const std::optional<double>*> needed[] = {
        {"controls.theta0_deg", &u.theta0_deg},
        {"controls.theta1c_deg", &u.theta1c_deg},
        {"controls.theta1s_deg", &u.theta1s_deg}};
    for (const auto& [key, v] : needed)
      if (!*v) k.Fail(key, "required by trim.type = \"fixed\" (the controls are given)");
    if (!u.lambda && !u.shaft_deg)
      k.Fail("controls.lambda",
             "trim.type = \"fixed\" needs the inflow: give controls.lambda, or "
             "controls.shaft_deg for the momentum-theory inflow");
  } else if (t == TrimType::kWindTunnel) {
    if (!u.shaft_deg)
      k.Fail("controls.shaft_deg", "required by trim.type = \"wind-tunnel\" (the given shaft angle)");
  } else if (u.shaft_deg) {
    k.Fail("controls.shaft_deg",
           "the propulsive trim solves the shaft angle; give it only with trim.type = "
           "\"fixed\" or \"wind-tunnel\"");
  }
}

void CheckFields(const Case& c, const Checker& k) {
  k.Check("model.lock_number", c.model.lock_number, AtLeast(0));
  k.Check("model.flap_frequency", c.model.flap_frequency, Above(0, "per rev"));

  const BladeProperties& b = c.blade;
  k.Check("blade.mass", b.mass, Closed(kMinMass, kMaxMass));
  k.Check("blade.EI_flap", b.EI_flap, Closed(0, kMaxStiffness));
  k.Check("blade.EI_lag", b.EI_lag, Closed(0, kMaxStiffness));
  k.Check("blade.GJ", b.GJ, Closed(0, kMaxStiffness));
  k.Check("blade.km1", b.km1, Closed(0, 0.5));
  k.Check("blade.km2", b.km2, Closed(0, 0.5));
  k.Check("blade.kA", b.kA, Closed(0, 0.5));
  k.Check("blade.x_I", b.x_I, Closed(-0.5, 0.5, "chords"));
  k.Check("blade.x_A", b.x_A, Closed(-0.5, 0.5, "chords"));
  k.Check("blade.twist_deg", b.twist_deg, Closed(-45, 45, "deg"));
  k.Check("blade.chord", b.chord, LeftOpen(0, 0.5));
  k.Check("blade.root_offset", b.root_offset, RightOpen(0, 0.5));
  k.Check("blade.precone_deg", b.precone_deg, Closed(-15, 15, "deg"));
  if (!IsUnitGrid(b.nodes)) {
    k.Fail("blade.nodes",
           "must be strictly increasing from 0 to 1 with at least 2 entries, got " + List(b.nodes));
  }
  if (b.nodes.size() > kMaxElements + 1) {
    k.Fail("blade.nodes", fmt::format("must have at most {} elements ({} nodes), got {} nodes",
                                      kMaxElements, kMaxElements + 1, b.nodes.size()));
  }
  for (size_t i = 1; i < b.nodes.size(); ++i) {
    if (b.nodes[i] - b.nodes[i - 1] < kMinElementLength) {
      k.Fail("blade.nodes",
             fmt::format("elements must be at least {} of the blade long, got {} between {} and {}",
                         kMinElementLength, b.nodes[i] - b.nodes[i - 1], b.nodes[i - 1],
                         b.nodes[i]));
    }
  }
  for (const TargetLink& l : kTargetLinks) {
    if (auto f = b.targets.*l.frequency) k.Check(l.target, *f, LeftOpen(0, kMaxTarget, "per rev"));
  }

  const RotorProperties& r = c.rotor;
  k.Check("rotor.blades", r.blades, AtLeast(1));
  k.Check("rotor.lock_number", r.lock_number, AtLeast(0));
  k.Check("rotor.solidity", r.solidity, LeftOpen(0, 1));
  k.Check("rotor.thrust_coefficient", r.thrust_coefficient, Above(0));
  k.Check("rotor.lift_slope", r.lift_slope, Above(0, "per rad"));
  k.Check("rotor.drag_coefficient", r.drag_coefficient, AtLeast(0));
  k.Check("rotor.flat_plate_area", r.flat_plate_area, AtLeast(0));
  k.Check("rotor.moment_coefficient", r.moment_coefficient, Closed(-1, 1));

  // Beyond mu = 1 only at fixed controls: no trim exists there (docs/theory.md, Eq. (A26)).
  k.Check("flight.mu", c.flight.mu, Closed(0, c.trim.type == TrimType::kFixed ? 3 : 1));

  const SolutionOptions& s = c.solution;
  k.Check("solution.modes", s.modes, AtLeast(1));
  k.Check("solution.modes_per_dof", s.modes_per_dof, AtLeast(1));
  k.Check("solution.fd_step", s.fd_step, LeftOpen(0, 0.1));
  k.Check("solution.gauss_points", s.gauss_points, Closed(3, 10));
  k.Check("solution.tolerance", s.tolerance, LeftOpen(0, 0.1));
  k.Check("solution.rk4_steps", s.rk4_steps, Closed(1, kMaxRk4Steps));
  k.Check("solution.ql_tolerance", s.ql_tolerance, LeftOpen(0, 0.1));
  k.Check("solution.ql_max_iterations", s.ql_max_iterations, Closed(1, kMaxIterations));
  if (s.samples != 0 && (s.samples < 8 || s.samples > 4096))
    k.Fail("solution.samples", fmt::format("must be 0 or in [8, 4096], got {}", s.samples));

  k.Check("trim.tolerance", c.trim.tolerance, LeftOpen(0, 0.1));
  k.Check("trim.max_iterations", c.trim.max_iterations, Closed(1, kMaxIterations));
  CheckControls(c, k);
}

double Max(const Distribution& d) { return *std::max_element(d.f().begin(), d.f().end()); }
double Min(const Distribution& d) { return *std::min_element(d.f().begin(), d.f().end()); }

// The stiffness of the shortest element against its inertia, bounded from above over
// the span (max stiffness, min mass and inertia): beta_b = EI / (m L^4) and
// beta_t = GJ / (m (km1^2 + km2^2) L^2) are, within a factor of order 100, the squares of
// the element's highest frequencies. A stiffness solved from a target is checked by the
// eigenproblem itself (fem/modes.h).
void CheckStiffnessRatios(const BladeProperties& b, const Checker& k) {
  double length = 1.0;
  for (size_t i = 1; i < b.nodes.size(); ++i) length = std::min(length, b.nodes[i] - b.nodes[i - 1]);
  const double mass = Min(b.mass);
  // km1^2 + km2^2 >= (km1 + km2)^2 / 2, and km1 + km2 is linear between the breakpoints.
  std::vector<double> xs = b.km1.x();
  xs.insert(xs.end(), b.km2.x().begin(), b.km2.x().end());
  double inertia = kInf;
  for (double x : xs) inertia = std::min(inertia, 0.5 * std::pow(b.km1(x) + b.km2(x), 2));
  struct Ratio {
    const char* key;
    const Distribution& stiffness;
    bool targeted;
    double per_stiffness;  // beta / stiffness
  } ratios[] = {
      {"blade.EI_flap", b.EI_flap, b.targets.flap1.has_value(), 1.0 / (mass * std::pow(length, 4))},
      {"blade.EI_lag", b.EI_lag, b.targets.lag1.has_value(), 1.0 / (mass * std::pow(length, 4))},
      {"blade.GJ", b.GJ, b.targets.torsion1.has_value(),
       1.0 / (mass * inertia * length * length)},
  };
  for (const Ratio& r : ratios) {
    if (r.targeted) continue;
    const double beta = Max(r.stiffness) * r.per_stiffness;
    if (beta > kMaxStiffnessRatio) {
      k.Fail(r.key, fmt::format("too stiff for the mass, inertia and shortest element "
                                "({:.3g} of the blade): stiffness / inertia ratio {:.3g} > {:.0e} "
                                "(docs/case-file.md, bounds of the blade); use a lower "
                                "stiffness, fewer elements or more inertia",
                                length, beta, kMaxStiffnessRatio));
    }
  }
}

// Rules between fields of the elastic-blade model.
void CheckElasticBlade(const Case& c, const Checker& k) {
  const BladeProperties& b = c.blade;
  // Torsion needs inertia: km1^2 + km2^2 > 0. Both are piecewise linear and >= 0, so
  // checking the union of their breakpoints suffices.
  std::vector<double> xs = b.km1.x();
  xs.insert(xs.end(), b.km2.x().begin(), b.km2.x().end());
  for (double x : xs) {
    if (b.km1(x) == 0.0 && b.km2(x) == 0.0) {
      k.Fail("blade.km2", "km1 and km2 are both 0 at x = " + Num(x) +
                              ", so torsion has no inertia; km2 must be > 0 there");
    }
  }
  CheckStiffnessRatios(b, k);
  const SolutionOptions& s = c.solution;
  if (s.coordinates != Coordinates::kModal) return;
  int elements = static_cast<int>(b.nodes.size()) - 1;
  if (s.basis == Basis::kCoupled && s.modes > kDofsPerElement * elements) {
    k.Fail("solution.modes",
           fmt::format("must be <= {} ({} degrees of freedom per element, {} "
                       "elements), got {}",
                       kDofsPerElement * elements, kDofsPerElement, elements, s.modes));
  }
  if (s.basis == Basis::kUncoupled && s.modes_per_dof > kDofsPerElementAndDof * elements) {
    k.Fail("solution.modes_per_dof",
           fmt::format("must be <= {} ({} per element and degree of freedom, {} elements), got {}",
                       kDofsPerElementAndDof * elements, kDofsPerElementAndDof, elements,
                       s.modes_per_dof));
  }
}

void Validate(const Case& c, const Checker& k) {
  CheckFields(c, k);
  if (c.model.type == ModelType::kElasticBlade) CheckElasticBlade(c, k);
}

std::string Describe(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "string \"" + n.as_string()->get() + "\"";
    case toml::node_type::integer:
      return "integer " + std::to_string(n.as_integer()->get());
    case toml::node_type::floating_point:
      return "float " + Num(n.as_floating_point()->get());
    case toml::node_type::boolean:
      return std::string("boolean ") + (n.as_boolean()->get() ? "true" : "false");
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}

// Converts TOML nodes to values, reporting errors at the node's source line.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  std::string Where(const toml::node& n) const {
    const toml::source_region& r = n.source();
    if (r.path && *r.path == kOverrideSource) return kOverrideSource;
    if (r.begin.line == 0) return source_;
    return source_ + ":" + std::to_string(r.begin.line);
  }

  [[noreturn]] void Fail(const toml::node& n, const std::string& key,
                         const std::string& message) const {
    throw InputError(Where(n), key, message);
  }

  double Number(const toml::node& n, const std::string& key) const {
    if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = n.as_floating_point()) return f->get();
    Fail(n, key, "expected a number, got " + Describe(n));
  }

  int Integer(const toml::node& n, const std::string& key) const {
    const auto* i = n.as_integer();
    if (!i) Fail(n, key, "expected an integer, got " + Describe(n));
    int64_t v = i->get();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      Fail(n, key, "integer out of range, got " + std::to_string(v));
    }
    return static_cast<int>(v);
  }

  std::string String(const toml::node& n, const std::string& key) const {
    const auto* s = n.as_string();
    if (!s) Fail(n, key, "expected a string, got " + Describe(n));
    return s->get();
  }

  template <class E>
  E Enum(const toml::node& n, const std::string& key,
         const std::vector<std::pair<std::string, E>>& names) const {
    std::string s = String(n, key);
    std::string valid;
    for (const auto& [name, value] : names) {
      if (name == s) return value;
      valid += (valid.empty() ? "\"" : ", \"") + name + "\"";
    }
    Fail(n, key, "must be one of " + valid + ", got \"" + s + "\"");
  }

  std::vector<double> NumberArray(const toml::node& n, const std::string& key) const {
    const toml::array* a = n.as_array();
    if (!a) Fail(n, key, "expected an array of numbers, got " + Describe(n));
    std::vector<double> v;
    for (const toml::node& e : *a) v.push_back(Number(e, key));
    return v;
  }

  // A number (uniform) or a table {x = [...], value = [...]}.
  Distribution Dist(const toml::node& n, const std::string& key) const {
    if (n.is_number()) return Distribution(Number(n, key));
    const toml::table* t = n.as_table();
    if (!t) {
      Fail(n, key, "expected a number or a table {x = [...], value = [...]}, got " + Describe(n));
    }
    for (const auto& [k, v] : *t) {
      if (k.str() != "x" && k.str() != "value") {
        Fail(v, key + "." + std::string(k.str()),
             "unknown key; a distribution table has only 'x' and 'value'");
      }
    }
    const toml::node* xn = t->get("x");
    const toml::node* fn = t->get("value");
    if (!xn || !fn) Fail(n, key, "a distribution table needs both 'x' and 'value'");
    std::vector<double> x = NumberArray(*xn, key + ".x");
    std::vector<double> f = NumberArray(*fn, key + ".value");
    if (!IsUnitGrid(x)) {
      Fail(*xn, key + ".x",
           "must be strictly increasing from 0 to 1 with at least 2 entries, got " + List(x));
    }
    if (f.size() != x.size()) {
      Fail(*fn, key + ".value",
           fmt::format("must have as many entries as x ({}), got {}", x.size(), f.size()));
    }
    return Distribution(std::move(x), std::move(f));
  }

 private:
  std::string source_;
};

// One leaf key of the case file.
struct Field {
  std::string key;  // dotted
  bool is_string;   // string or enum: an override value may be unquoted
  std::function<void(const Reader&, const toml::node&, const std::string&, Case&)> set;
};

template <class Get>
Field NumberField(std::string key, Get get) {
  return {std::move(key), false,
          [get](const Reader& r, const toml::node& n, const std::string& k, Case& c) {
            *get(c) = r.Number(n, k);
          }};
}

template <class Get>
Field IntegerField(std::string key, Get get) {
  return {std::move(key), false,
          [get](const Reader& r, const toml::node& n, const std::string& k, Case& c) {
            *get(c) = r.Integer(n, k);
          }};
}

template <class Get>
Field StringField(std::string key, Get get) {
  return {std::move(key), true,
          [get](const Reader& r, const toml::node& n, const std::string& k, Case& c) {
            *get(c) = r.String(n, k);
          }};
}

template <class E, class Get>
Field EnumField(std::string key, Get get, std::vector<std::pair<std::string, E>> names) {
  return {std::move(key), true,
          [get, names](const Reader& r, const toml::node& n, const std::string& k, Case& c) {
            *get(c) = r.Enum(n, k, names);
          }};
}

template <class Get>
Field DistributionField(std::string key, Get get) {
  return {std::move(key), false,
          [get](const Reader& r, const toml::node& n, const std::string& k, Case& c) {
            *get(c) = r.Dist(n, k);
          }};
}

template <class Get>
Field ArrayField(std::string key, Get get) {
  return {std::move(key), false,
          [get](const Reader& r, const toml::node& n, const std::string& k, Case& c) {
            *get(c) = r.NumberArray(n, k);
          }};
}

const std::vector<std::string>& Sections() {
  static const auto* sections = new std::vector<std::string>{
      "case", "model", "blade", "blade.targets", "rotor", "flight", "solution", "trim",
      "controls"};
  return *sections;
}

// Every key of the case file, in the order of case.h.
const std::vector<Field>& Schema() {
  static const auto* schema = new std::vector<Field>{
      StringField("case.name", [](Case& c) { return &c.name; }),
      StringField("case.description", [](Case& c) { return &c.description; }),
      EnumField<ModelType>(
          "model.type", [](Case& c) { return &c.model.type; },
          {{"elastic-blade", ModelType::kElasticBlade}, {"rigid-flap", ModelType::kRigidFlap}}),
      NumberField("model.lock_number", [](Case& c) { return &c.model.lock_number; }),
      NumberField("model.flap_frequency", [](Case& c) { return &c.model.flap_frequency; }),
      DistributionField("blade.mass", [](Case& c) { return &c.blade.mass; }),
      DistributionField("blade.EI_flap", [](Case& c) { return &c.blade.EI_flap; }),
      DistributionField("blade.EI_lag", [](Case& c) { return &c.blade.EI_lag; }),
      DistributionField("blade.GJ", [](Case& c) { return &c.blade.GJ; }),
      DistributionField("blade.km1", [](Case& c) { return &c.blade.km1; }),
      DistributionField("blade.km2", [](Case& c) { return &c.blade.km2; }),
      DistributionField("blade.kA", [](Case& c) { return &c.blade.kA; }),
      DistributionField("blade.x_I", [](Case& c) { return &c.blade.x_I; }),
      DistributionField("blade.x_A", [](Case& c) { return &c.blade.x_A; }),
      DistributionField("blade.twist_deg", [](Case& c) { return &c.blade.twist_deg; }),
      NumberField("blade.chord", [](Case& c) { return &c.blade.chord; }),
      NumberField("blade.root_offset", [](Case& c) { return &c.blade.root_offset; }),
      NumberField("blade.precone_deg", [](Case& c) { return &c.blade.precone_deg; }),
      ArrayField("blade.nodes", [](Case& c) { return &c.blade.nodes; }),
      NumberField("blade.targets.flap1", [](Case& c) { return &c.blade.targets.flap1; }),
      NumberField("blade.targets.lag1", [](Case& c) { return &c.blade.targets.lag1; }),
      NumberField("blade.targets.torsion1", [](Case& c) { return &c.blade.targets.torsion1; }),
      IntegerField("rotor.blades", [](Case& c) { return &c.rotor.blades; }),
      NumberField("rotor.lock_number", [](Case& c) { return &c.rotor.lock_number; }),
      NumberField("rotor.solidity", [](Case& c) { return &c.rotor.solidity; }),
      NumberField("rotor.thrust_coefficient", [](Case& c) { return &c.rotor.thrust_coefficient; }),
      NumberField("rotor.lift_slope", [](Case& c) { return &c.rotor.lift_slope; }),
      NumberField("rotor.drag_coefficient", [](Case& c) { return &c.rotor.drag_coefficient; }),
      NumberField("rotor.flat_plate_area", [](Case& c) { return &c.rotor.flat_plate_area; }),
      NumberField("rotor.moment_coefficient", [](Case& c) { return &c.rotor.moment_coefficient; }),
      NumberField("flight.mu", [](Case& c) { return &c.flight.mu; }),
      EnumField<Basis>("solution.basis", [](Case& c) { return &c.solution.basis; },
                       {{"coupled", Basis::kCoupled}, {"uncoupled", Basis::kUncoupled}}),
      IntegerField("solution.modes", [](Case& c) { return &c.solution.modes; }),
      IntegerField("solution.modes_per_dof", [](Case& c) { return &c.solution.modes_per_dof; }),
      EnumField<Coordinates>("solution.coordinates",
                             [](Case& c) { return &c.solution.coordinates; },
                             {{"modal", Coordinates::kModal}, {"nodal", Coordinates::kNodal}}),
      EnumField<JacobianMethod>(
          "solution.jacobian", [](Case& c) { return &c.solution.jacobian; },
          {{"ad", JacobianMethod::kAutomatic}, {"fd", JacobianMethod::kFiniteDifference}}),
      NumberField("solution.fd_step", [](Case& c) { return &c.solution.fd_step; }),
      IntegerField("solution.gauss_points", [](Case& c) { return &c.solution.gauss_points; }),
      EnumField<Integrator>("solution.integrator", [](Case& c) { return &c.solution.integrator; },
                            {{"adams", Integrator::kAdams}, {"rk4", Integrator::kRk4}}),
      NumberField("solution.tolerance", [](Case& c) { return &c.solution.tolerance; }),
      IntegerField("solution.rk4_steps", [](Case& c) { return &c.solution.rk4_steps; }),
      EnumField<FloquetAlgorithm>(
          "solution.floquet", [](Case& c) { return &c.solution.floquet; },
          {{"single-pass", FloquetAlgorithm::kSinglePass}, {"n-pass", FloquetAlgorithm::kNPass}}),
      NumberField("solution.ql_tolerance", [](Case& c) { return &c.solution.ql_tolerance; }),
      IntegerField("solution.ql_max_iterations",
                   [](Case& c) { return &c.solution.ql_max_iterations; }),
      IntegerField("solution.samples", [](Case& c) { return &c.solution.samples; }),
      EnumField<SolutionMethod>("solution.method", [](Case& c) { return &c.solution.method; },
                                {{"propagator", SolutionMethod::kPropagator},
                                 {"integrate", SolutionMethod::kIntegrate}}),
      EnumField<TrimType>("trim.type", [](Case& c) { return &c.trim.type; },
                          {{"propulsive", TrimType::kPropulsive},
                           {"coupled", TrimType::kCoupled},
                           {"fixed", TrimType::kFixed},
                           {"wind-tunnel", TrimType::kWindTunnel}}),
      NumberField("trim.tolerance", [](Case& c) { return &c.trim.tolerance; }),
      IntegerField("trim.max_iterations", [](Case& c) { return &c.trim.max_iterations; }),
      NumberField("controls.theta0_deg", [](Case& c) { return &c.controls.theta0_deg; }),
      NumberField("controls.theta1c_deg", [](Case& c) { return &c.controls.theta1c_deg; }),
      NumberField("controls.theta1s_deg", [](Case& c) { return &c.controls.theta1s_deg; }),
      NumberField("controls.shaft_deg", [](Case& c) { return &c.controls.shaft_deg; }),
      NumberField("controls.lambda", [](Case& c) { return &c.controls.lambda; }),
  };
  return *schema;
}

bool IsSection(const std::string& key) {
  const auto& s = Sections();
  return std::find(s.begin(), s.end(), key) != s.end();
}

const Field* FindField(const std::string& key) {
  for (const Field& f : Schema()) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

// Section of a dotted key ("blade.targets.lag1" -> "blade.targets"), "" for top level.
std::string Parent(const std::string& key) {
  size_t dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

std::string Lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// "unknown key ..." with the valid keys of its section and the closest match.
std::string UnknownKeyMessage(const std::string& key) {
  std::string parent = Parent(key);
  std::vector<std::string> names;
  for (const std::string& s : Sections()) {
    if (Parent(s) == parent) names.push_back(s);
  }
  for (const Field& f : Schema()) {
    if (Parent(f.key) == parent) names.push_back(f.key);
  }
  std::string valid;
  std::string best;
  size_t best_distance = 3;
  for (const std::string& n : names) {
    std::string leaf = parent.empty() ? n : n.substr(parent.size() + 1);
    valid += (valid.empty() ? "" : ", ") + leaf;
    size_t d = EditDistance(Lower(n), Lower(key));
    if (d < best_distance) best_distance = d, best = n;
  }
  std::string message;
  if (parent.empty()) {
    message = "unknown section; valid sections: " + valid;
  } else if (!IsSection(parent)) {
    message = "unknown key";
  } else {
    message = "unknown key in [" + parent + "]; valid keys: " + valid;
  }
  if (!best.empty()) message += "; did you mean '" + best + "'?";
  return message;
}

// Converts every entry of `t` into `c`, recording the dotted keys given.
void Walk(const Reader& r, const toml::table& t, const std::string& prefix, Case& c,
          std::set<std::string>& given) {
  for (const auto& [k, node] : t) {
    std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (IsSection(key)) {
      const toml::table* sub = node.as_table();
      if (!sub) r.Fail(node, key, "expected a table [" + key + "], got " + Describe(node));
      Walk(r, *sub, key, c, given);
      continue;
    }
    const Field* f = FindField(key);
    if (!f) r.Fail(node, key, UnknownKeyMessage(key));
    f->set(r, node, key, c);
    given.insert(key);
  }
}

// A TOML basic string holding `s`.
std::string Quote(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') {
      q += '\\';
      q += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
      q += fmt::format("\\u{:04X}", static_cast<unsigned char>(ch));
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

// Sets the value of "section.key=value" in `root`; the value keeps the source "--set".
void ApplyOverride(const Reader& r, toml::table& root, const std::string& text) {
  size_t eq = text.find('=');
  std::string key = eq == std::string::npos ? "" : Trim(text.substr(0, eq));
  std::string value = eq == std::string::npos ? "" : Trim(text.substr(eq + 1));
  if (key.empty() || value.empty()) {
    throw InputError(kOverrideSource, key,
                     "malformed override '" + text + "': expected section.key=value");
  }
  if (IsSection(key)) {
    throw InputError(kOverrideSource, key,
                     "override '" + text + "': [" + key +
                         "] is a section; set its keys one at a time (" + key + ".<key>=...)");
  }
  const Field* f = FindField(key);
  if (!f) {
    throw InputError(kOverrideSource, key, "override '" + text + "': " + UnknownKeyMessage(key));
  }
  if (!IsUtf8(value)) throw InputError(kOverrideSource, key, "the value is not valid UTF-8");
  toml::table doc;
  try {
    doc = toml::parse("v = " + value, std::string_view(kOverrideSource));
    if (f->is_string && !doc["v"].is_string()) {
      doc = toml::parse("v = " + Quote(value), std::string_view(kOverrideSource));
    }
  } catch (const toml::parse_error& e) {
    if (!f->is_string) {
      throw InputError(kOverrideSource, key,
                       "override '" + text +
                           "': cannot parse the value as TOML: " + std::string(e.description()));
    }
    doc = toml::parse("v = " + Quote(value), std::string_view(kOverrideSource));
  }
  if (doc.size() != 1) {
    throw InputError(kOverrideSource, key,
                     "malformed override '" + text + "': the value must be a single TOML value");
  }
  toml::table* t = &root;
  std::string path;
  for (size_t begin = 0, dot; (dot = key.find('.', begin)) != std::string::npos; begin = dot + 1) {
    std::string part = key.substr(begin, dot - begin);
    path += (path.empty() ? "" : ".") + part;
    toml::node* sub = t->get(part);
    if (!sub) sub = t->insert(part, toml::table{}).first->second.as_table();
    if (!sub->is_table())
      r.Fail(*sub, path, "expected a table [" + path + "], got " + Describe(*sub));
    t = sub->as_table();
  }
  std::string leaf = key.substr(key.rfind('.') + 1);
  doc.get("v")->visit([&](auto&& n) { t->insert_or_assign(leaf, std::move(n)); });
}

// Where of a dotted key: its node, else its nearest given section, else the file.
Locator NodeLocator(const Reader& r, const toml::table& root) {
  return [&r, &root](const std::string& key) {
    for (std::string k = key; !k.empty(); k = Parent(k)) {
      toml::node_view<const toml::node> v = toml::at_path(root, k);
      if (v) return r.Where(*v.node());
    }
    return r.source();
  };
}

}  // namespace

Case ParseCase(std::string_view toml_text, const std::string& source_name,
               const std::vector<std::string>& overrides, const CaseCheck& check) {
  std::string source = source_name.empty() ? "<text>" : source_name;
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(source));
  } catch (const toml::parse_error& e) {
    throw InputError(source + ":" + std::to_string(e.source().begin.line), "",
                     "TOML syntax error: " + std::string(e.description()));
  }
  Reader reader(source);
  for (const std::string& o : overrides) ApplyOverride(reader, root, o);

  Case c;
  c.source = source_name;
  c.name = Printable(std::filesystem::path(source_name).stem().string());
  if (c.name.empty()) c.name = "case";
  std::set<std::string> given;
  Walk(reader, root, "", c, given);
  // The default coupled basis (case.h), capped at all the modes a small mesh has.
  if (!given.count("solution.modes") && c.blade.nodes.size() >= 2)
    c.solution.modes = std::min(
        c.solution.modes, kDofsPerElement * (static_cast<int>(c.blade.nodes.size()) - 1));

  Checker checker(NodeLocator(reader, root));
  if (c.name.empty()) checker.Fail("case.name", "must not be empty");
  if (!IsUtf8(c.name)) checker.Fail("case.name", "must be valid UTF-8");
  if (HasControl(c.name)) checker.Fail("case.name", "must not contain control characters");
  for (const TargetLink& l : kTargetLinks) {
    bool targeted = (c.blade.targets.*l.frequency).has_value();
    bool direct = given.count(l.stiffness) > 0;
    // A target with no shape (none given, or zero everywhere) scales a uniform one, as
    // fem/targets.h does.
    Distribution& d = c.blade.*l.distribution;
    bool zero = std::all_of(d.f().begin(), d.f().end(), [](double v) { return v == 0.0; });
    if (targeted && (!direct || zero)) d = Distribution(1.0);
    if (c.model.type == ModelType::kElasticBlade && !targeted && !direct) {
      checker.Fail(l.stiffness, std::string("not given; set it directly (0 is allowed) or ") +
                                    "through " + l.target);
    }
  }
  Validate(c, checker);
  if (check) {
    try {
      check(c);
    } catch (const InputError& e) {
      if (!e.where().empty() || e.key().empty()) throw;
      checker.Fail(e.key(), e.message());
    }
  }
  return c;
}

Case LoadCase(const std::string& path, const std::vector<std::string>& overrides,
              const CaseCheck& check) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(path, "", "cannot read the case file: no such file");
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path, "", "cannot read the case file: not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(path, "", "cannot read the case file");
  return ParseCase(text.str(), path, overrides, check);
}

void ValidateCase(const Case& c) {
  Validate(c, Checker([&c](const std::string&) { return c.source; }));
}

}  // namespace rotoraero
