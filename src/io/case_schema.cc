#include "io/case_schema.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace rotoraero {

std::string KeyNumberList(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatDouble(v[i]);
  return s + "]";
}

bool IsUnitGrid(const std::vector<double>& x) {
  if (x.size() < 2 || x.front() != 0.0 || x.back() != 1.0) return false;
  for (size_t i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1])) return false;
  }
  return true;
}

bool Range::Contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (also && v == *also) return true;
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

namespace {

// "[lo, hi)" or ">= lo", after `bounded_prefix` if bounded above, after "x or " if `also`.
std::string RangeText(const Range& r, const char* bounded_prefix) {
  std::string s;
  if (r.hi == std::numeric_limits<double>::infinity()) {
    s = (r.lo_open ? "> " : ">= ") + FormatDouble(r.lo);
  } else {
    s = fmt::format("{}{}{}, {}{}", bounded_prefix, r.lo_open ? "(" : "[", FormatDouble(r.lo),
                    FormatDouble(r.hi), r.hi_open ? ")" : "]");
  }
  return r.also ? FormatDouble(*r.also) + " or " + s : s;
}

}  // namespace

std::string Range::Text() const { return RangeText(*this, "in "); }
std::string Range::Interval() const { return RangeText(*this, ""); }

Range AtLeast(double lo) {
  Range r;
  r.lo = lo;
  return r;
}
Range Above(double lo) {
  Range r = AtLeast(lo);
  r.lo_open = true;
  return r;
}
Range Closed(double lo, double hi) {
  Range r = AtLeast(lo);
  r.hi = hi;
  return r;
}
Range LeftOpen(double lo, double hi) {
  Range r = Closed(lo, hi);
  r.lo_open = true;
  return r;
}
Range RightOpen(double lo, double hi) {
  Range r = Closed(lo, hi);
  r.hi_open = true;
  return r;
}
Range OrValue(double value, Range r) {
  r.also = value;
  return r;
}

bool CaseKey::is_string() const {
  return member.type == KeyType::kString || member.type == KeyType::kEnum;
}

const Range* CaseKey::RangeFor(const Case& c) const {
  if (range_if && range_if->holds(c)) return &range_if->range;
  return range ? &*range : nullptr;
}

namespace {

// The rule of blade.nodes beyond being numbers: a unit grid of at most kMaxElements
// elements, none shorter than kMinElementLength.
std::string NodesRule(const Case& c) {
  const std::vector<double>& nodes = c.blade.nodes;
  if (!IsUnitGrid(nodes))
    return "must be strictly increasing from 0 to 1 with at least 2 entries, got " +
           KeyNumberList(nodes);
  if (nodes.size() > kMaxElements + 1)
    return fmt::format("must have at most {} elements ({} nodes), got {} nodes", kMaxElements,
                       kMaxElements + 1, nodes.size());
  for (size_t i = 1; i < nodes.size(); ++i) {
    if (nodes[i] - nodes[i - 1] < kMinElementLength)
      return fmt::format("elements must be at least {} of the blade long, got {} between {} and {}",
                         kMinElementLength, nodes[i] - nodes[i - 1], nodes[i - 1], nodes[i]);
  }
  return "";
}

// A row of the table, built key and binding first, then what it has of the rest.
class Row {
 public:
  Row(std::string key, KeyBinding member) {
    k_.key = std::move(key);
    k_.member = std::move(member);
  }
  Row& Unit(std::string unit) {
    k_.unit = std::move(unit);
    return *this;
  }
  Row& In(Range range) {
    k_.range = range;
    return *this;
  }
  Row& Doc(std::string doc) {
    k_.doc = std::move(doc);
    return *this;
  }
  Row& Valid(std::string valid) {
    k_.valid = std::move(valid);
    return *this;
  }
  Row& Default(std::string doc) {
    k_.default_doc = std::move(doc);
    return *this;
  }
  Row& InIf(Range range, std::string when, std::function<bool(const Case&)> holds) {
    k_.range_if = RangeIf{range, std::move(when), std::move(holds)};
    return *this;
  }
  Row& Rule(std::function<std::string(const Case&)> rule) {
    k_.rule = std::move(rule);
    return *this;
  }
  operator CaseKey() const { return k_; }  // NOLINT: a row is the key it builds

 private:
  CaseKey k_;
};

constexpr const char* kGivenOrTargeted =
    "none: give it, its target or both ([below](#stiffnesses-and-targets))";
constexpr const char* kReachable =
    "reachable ([checks that need the model](#checks-that-need-the-model))";

// Every key, in the order of analysis/case.h. A new key is one Row here: its dotted key and
// member, then what it has of unit, range, doc and notes; the reader, --set, the range
// check and the suggestions follow, and scripts/update-case-doc.sh writes its line in
// docs/case-file.md (a new section also needs its heading and keys block there). A rule
// between keys goes to io/case_validation.cc.
std::vector<CaseKey> MakeCaseKeys() {
  return {
      // [case]
      Row("case.name", Member([](auto& c) -> auto& { return c.name; }))
          .Doc("name of the case, used in output")
          .Valid("non-empty, no control characters")
          .Default("the file's stem (invalid UTF-8 and control characters shown as `?`)"),
      Row("case.description", Member([](auto& c) -> auto& { return c.description; }))
          .Doc("free text"),
      // [model]
      Row("model.type", EnumMember<ModelType>([](auto& c) -> auto& { return c.model.type; },
                                              {{"elastic-blade", ModelType::kElasticBlade},
                                               {"rigid-flap", ModelType::kRigidFlap}}))
          .Doc("`\"elastic-blade\"`: the finite-element flap-lag-torsion blade of the paper; "
               "`\"rigid-flap\"`: a rigid blade flapping about a spring-restrained root hinge "
               "(textbook check)"),
      Row("model.lock_number", Member([](auto& c) -> auto& { return c.model.lock_number; }))
          .In(AtLeast(0))
          .Doc("Lock number gamma of the rigid-flap model")
          .Valid("> 0 for `analyze`, `sweep` unless `trim.type = \"fixed\"`"),
      Row("model.flap_frequency", Member([](auto& c) -> auto& { return c.model.flap_frequency; }))
          .Unit("per rev")
          .In(Above(0))
          .Doc("rotating flap frequency p of the rigid-flap model")
          .Valid(">= 1 for a trim, > 1 for `trim.type = \"coupled\"`"),
      // [blade]
      Row("blade.mass", Member([](auto& c) -> auto& { return c.blade.mass; }))
          .Unit("m0")
          .In(Closed(kMinMass, kMaxMass))
          .Doc("mass per unit length m"),
      Row("blade.EI_flap", Member([](auto& c) -> auto& { return c.blade.EI_flap; }))
          .Unit("m0 Omega^2 R^4")
          .In(Closed(0, kMaxStiffness))
          .Doc("flapwise (out-of-plane) bending stiffness")
          .Valid("see [bounds](#bounds-of-the-blade)")
          .Default(kGivenOrTargeted),
      Row("blade.EI_lag", Member([](auto& c) -> auto& { return c.blade.EI_lag; }))
          .Unit("m0 Omega^2 R^4")
          .In(Closed(0, kMaxStiffness))
          .Doc("chordwise (in-plane) bending stiffness")
          .Valid("see [bounds](#bounds-of-the-blade)")
          .Default(kGivenOrTargeted),
      Row("blade.GJ", Member([](auto& c) -> auto& { return c.blade.GJ; }))
          .Unit("m0 Omega^2 R^4")
          .In(Closed(0, kMaxStiffness))
          .Doc("torsional stiffness")
          .Valid("see [bounds](#bounds-of-the-blade)")
          .Default(kGivenOrTargeted),
      Row("blade.km1", Member([](auto& c) -> auto& { return c.blade.km1; }))
          .Unit("R")
          .In(Closed(0, 0.5))
          .Doc("mass radius of gyration about the chord line"),
      Row("blade.km2", Member([](auto& c) -> auto& { return c.blade.km2; }))
          .Unit("R")
          .In(Closed(0, 0.5))
          .Doc("mass radius of gyration about the normal to the chord")
          .Valid("elastic blade: > 0 where `km1` is 0"),
      Row("blade.kA", Member([](auto& c) -> auto& { return c.blade.kA; }))
          .Unit("R")
          .In(Closed(0, 0.5))
          .Doc("tensile (area) radius of gyration about the elastic axis, for the "
               "tension-torsion (trapeze) stiffness N kA^2 ([theory.md](theory.md), Eq. S4)")
          .Default("{} (omitted, as in Celi & Friedmann)"),
      Row("blade.x_I", Member([](auto& c) -> auto& { return c.blade.x_I; }))
          .Unit("chords")
          .In(Closed(-0.5, 0.5))
          .Doc("offset of the centre of mass ahead of the elastic axis"),
      Row("blade.x_A", Member([](auto& c) -> auto& { return c.blade.x_A; }))
          .Unit("chords")
          .In(Closed(-0.5, 0.5))
          .Doc("offset of the aerodynamic centre ahead of the elastic axis"),
      Row("blade.twist_deg", Member([](auto& c) -> auto& { return c.blade.twist_deg; }))
          .Unit("deg")
          .In(Closed(-45, 45))
          .Doc("built-in twist, added to the root pitch"),
      Row("blade.chord", Member([](auto& c) -> auto& { return c.blade.chord; }))
          .Unit("R")
          .In(LeftOpen(0, 0.5))
          .Doc("blade chord c"),
      Row("blade.root_offset", Member([](auto& c) -> auto& { return c.blade.root_offset; }))
          .Unit("R")
          .In(RightOpen(0, 0.5))
          .Doc("distance e from the rotation axis to the blade root"),
      Row("blade.precone_deg", Member([](auto& c) -> auto& { return c.blade.precone_deg; }))
          .Unit("deg")
          .In(Closed(-15, 15))
          .Doc("precone angle beta_p"),
      Row("blade.nodes", Member([](auto& c) -> auto& { return c.blade.nodes; }))
          .Doc("finite-element nodes as fractions of the blade length")
          .Valid(
              fmt::format("strictly increasing from 0 to 1, 2 to {} entries, elements >= {} long",
                          kMaxElements + 1, FormatDouble(kMinElementLength)))
          .Rule(NodesRule),
      // [blade.targets]
      Row("blade.targets.flap1", Member([](auto& c) -> auto& { return c.blade.targets.flap1; }))
          .Unit("per rev")
          .In(LeftOpen(0, kMaxTarget))
          .Doc("first uncoupled flap frequency; solves `EI_flap`")
          .Valid(kReachable),
      Row("blade.targets.lag1", Member([](auto& c) -> auto& { return c.blade.targets.lag1; }))
          .Unit("per rev")
          .In(LeftOpen(0, kMaxTarget))
          .Doc("first uncoupled lag frequency; solves `EI_lag`")
          .Valid(kReachable),
      Row("blade.targets.torsion1",
          Member([](auto& c) -> auto& { return c.blade.targets.torsion1; }))
          .Unit("per rev")
          .In(LeftOpen(0, kMaxTarget))
          .Doc("first uncoupled torsion frequency; solves `GJ`")
          .Valid(kReachable),
      // [rotor]
      Row("rotor.blades", Member([](auto& c) -> auto& { return c.rotor.blades; }))
          .In(AtLeast(1))
          .Doc("number of blades b"),
      Row("rotor.lock_number", Member([](auto& c) -> auto& { return c.rotor.lock_number; }))
          .In(AtLeast(0))
          .Doc("Lock number gamma = rho a c R^4 / I_b; 0 means no air")
          .Valid("> 0 for `trim`, `analyze`, `sweep` unless `trim.type = \"fixed\"`"),
      Row("rotor.solidity", Member([](auto& c) -> auto& { return c.rotor.solidity; }))
          .In(LeftOpen(0, 1))
          .Doc("sigma = b c / (pi R)"),
      Row("rotor.thrust_coefficient",
          Member([](auto& c) -> auto& { return c.rotor.thrust_coefficient; }))
          .In(Above(0))
          .Doc("C_T, the trim target"),
      Row("rotor.lift_slope", Member([](auto& c) -> auto& { return c.rotor.lift_slope; }))
          .Unit("per rad")
          .In(Above(0))
          .Doc("lift-curve slope a"),
      Row("rotor.drag_coefficient",
          Member([](auto& c) -> auto& { return c.rotor.drag_coefficient; }))
          .In(AtLeast(0))
          .Doc("profile drag coefficient C_d0"),
      Row("rotor.flat_plate_area", Member([](auto& c) -> auto& { return c.rotor.flat_plate_area; }))
          .In(AtLeast(0))
          .Doc("equivalent parasite area f / (pi R^2)"),
      Row("rotor.moment_coefficient",
          Member([](auto& c) -> auto& { return c.rotor.moment_coefficient; }))
          .In(Closed(-1, 1))
          .Doc("C_m0, pitching moment about the aerodynamic centre"),
      Row("rotor.tip_mach", Member([](auto& c) -> auto& { return c.rotor.tip_mach; }))
          .In(RightOpen(0, 0.95))
          .Doc("tip Mach number Omega R / a_sound; the section's Mach number is "
               "`tip_mach` sqrt(u_T^2 + u_P^2) (docs/theory.md Eq. (T1)); 0: incompressible"),
      // [flight]
      // Beyond mu = 1 only at fixed controls: no trim exists there (docs/theory.md, Eq. (A26)).
      Row("flight.mu", Member([](auto& c) -> auto& { return c.flight.mu; }))
          .In(Closed(0, 1))
          .Doc("advance ratio V cos(alpha) / (Omega R)")
          .Valid("the same for `analyze --mu`")
          .InIf(Closed(0, 3), "with `trim.type = \"fixed\"`",
                [](const Case& c) { return c.trim.type == TrimType::kFixed; }),
      // [aero]
      Row("aero.model",
          EnumMember<SectionModelType>([](auto& c) -> auto& { return c.aero.model; },
                                       {{"quasi-steady", SectionModelType::kQuasiSteady},
                                        {"table", SectionModelType::kTable}}))
          .Doc("section aerodynamic model (`aero/factory.h`): `\"quasi-steady\"`, Greenberg's "
               "quasi-steady strip theory (docs/theory.md, \"Section aerodynamics\"); "
               "`\"table\"`, the C81 airfoil table `aero.table` (docs/theory.md, \"Airfoil "
               "tables\")"),
      Row("aero.table", Member([](auto& c) -> auto& { return c.aero.table_path; }))
          .Doc("C81 airfoil table file ([below](#airfoil-tables)), relative to the case file's "
               "directory (through `--set`: to the current directory)")
          .Valid("a readable C81 file; required by `model = \"table\"`")
          .Default("none"),
      Row("aero.prandtl_glauert", Member([](auto& c) -> auto& { return c.aero.prandtl_glauert; }))
          .Doc("quasi-steady model: divide the circulatory lift slope by sqrt(1 - M^2) at the "
               "section's Mach number (docs/theory.md Eq. (T2))")
          .Valid("`false` with `model = \"table\"` (the table has its own Mach dependence)")
          .Rule([](const Case& c) -> std::string {
            if (c.aero.prandtl_glauert && c.aero.model == SectionModelType::kTable)
              return "applies to aero.model = \"quasi-steady\" only; the table interpolates "
                     "in Mach";
            return "";
          }),
      // [solution]
      Row("solution.basis",
          EnumMember<Basis>([](auto& c) -> auto& { return c.solution.basis; },
                            {{"coupled", Basis::kCoupled}, {"uncoupled", Basis::kUncoupled}}))
          .Doc("modal basis: `\"coupled\"` rotating coupled modes, `\"uncoupled\"` uncoupled modes "
               "per degree of freedom"),
      Row("solution.modes", Member([](auto& c) -> auto& { return c.solution.modes; }))
          .In(AtLeast(1))
          .Doc("number of coupled modes (coupled basis); the default is converged for the least "
               "damped exponents of the shipped blades, the paper used 6 "
               "([user-guide.md](user-guide.md#basis-convergence))")
          .Valid(fmt::format("modal coordinates: <= {} x elements", kDofsPerElement))
          .Default(fmt::format("{{}} (at most {} x elements when not given)", kDofsPerElement)),
      Row("solution.modes_per_dof",
          Member([](auto& c) -> auto& { return c.solution.modes_per_dof; }))
          .In(AtLeast(1))
          .Doc("modes per degree of freedom, flap, lag and torsion (uncoupled basis)")
          .Valid(fmt::format("modal coordinates: <= {} x elements", kDofsPerElementAndDof)),
      Row("solution.coordinates",
          EnumMember<Coordinates>([](auto& c) -> auto& { return c.solution.coordinates; },
                                  {{"modal", Coordinates::kModal}, {"nodal", Coordinates::kNodal}}))
          .Doc("`\"modal\"`: the modal transformation of the paper; `\"nodal\"`: all nodal "
               "degrees of freedom, the complete basis (stiff baseline: about 1 s in hover, 7 s "
               "at mu = 0.3; exponents to 1e-5 per rev, "
               "[solvers.md](solvers.md#propagator-method))"),
      Row("solution.jacobian",
          EnumMember<JacobianMethod>(
              [](auto& c) -> auto& { return c.solution.jacobian; },
              {{"ad", JacobianMethod::kAutomatic}, {"fd", JacobianMethod::kFiniteDifference}}))
          .Doc("aerodynamic derivatives: `\"ad\"` automatic differentiation, `\"fd\"` finite "
               "differences, Eqs. (20)-(21)"),
      Row("solution.fd_step", Member([](auto& c) -> auto& { return c.solution.fd_step; }))
          .In(LeftOpen(0, 0.1))
          .Doc("finite-difference increment h"),
      Row("solution.gauss_points", Member([](auto& c) -> auto& { return c.solution.gauss_points; }))
          .In(Closed(3, 10))
          .Doc("Gauss points per element"),
      Row("solution.integrator",
          EnumMember<Integrator>([](auto& c) -> auto& { return c.solution.integrator; },
                                 {{"adams", Integrator::kAdams}, {"rk4", Integrator::kRk4}}))
          .Doc("ODE solver: `\"adams\"` (variable-step Adams, CVODE) or `\"rk4\"` (fixed-step "
               "reference)"),
      Row("solution.tolerance", Member([](auto& c) -> auto& { return c.solution.tolerance; }))
          .In(LeftOpen(0, 0.1))
          .Doc("relative and absolute tolerance e_R = e_A of the ODE solver (default from the "
               "accuracy study in [solvers.md](solvers.md))"),
      Row("solution.rk4_steps", Member([](auto& c) -> auto& { return c.solution.rk4_steps; }))
          .In(Closed(1, kMaxRk4Steps))
          .Doc("steps per period of the Runge-Kutta integrator")
          .Valid("see [checks that need the model](#checks-that-need-the-model)"),
      Row("solution.floquet",
          EnumMember<FloquetAlgorithm>([](auto& c) -> auto& { return c.solution.floquet; },
                                       {{"single-pass", FloquetAlgorithm::kSinglePass},
                                        {"n-pass", FloquetAlgorithm::kNPass}}))
          .Doc("transition matrix: `\"single-pass\"` (the paper's) or `\"n-pass\"` (classic)"),
      Row("solution.ql_tolerance", Member([](auto& c) -> auto& { return c.solution.ql_tolerance; }))
          .In(LeftOpen(0, 0.1))
          .Doc("quasilinearization convergence: change of response and exponents"),
      Row("solution.ql_max_iterations",
          Member([](auto& c) -> auto& { return c.solution.ql_max_iterations; }))
          .In(Closed(1, kMaxIterations))
          .Doc("quasilinearization iteration limit"),
      Row("solution.samples", Member([](auto& c) -> auto& { return c.solution.samples; }))
          .In(OrValue(0, Closed(8, 4096)))
          .Doc("linearization samples per period: 0 evaluates the model's Jacobians wherever "
               "the integrator asks (as Celi & Friedmann); N tabulates them at N equally spaced "
               "azimuths and interpolates trigonometrically; with `method = \"propagator\"`, 0 "
               "evaluates them at the propagators' Gauss points"),
      Row("solution.jump_samples", Member([](auto& c) -> auto& { return c.solution.jump_samples; }))
          .In(OrValue(0, Closed(8, 4096)))
          .Doc("linearization samples per period where the loads jump (reversed flow) along "
               "the first iterate, with `locate_jumps` and `method = \"propagator\"`: the "
               "table and the response then use max(`samples`, `jump_samples`), since the "
               "interpolation error there falls only algebraically in N "
               "([solvers.md](solvers.md#propagator-method)); 0: always `samples`")
          .Default("128; 0 with `coordinates = \"nodal\"` (its check to 2e-3 per rev needs "
                   "no more)"),
      Row("solution.locate_jumps", Member([](auto& c) -> auto& { return c.solution.locate_jumps; }))
          .Doc("with `method = \"propagator\"`: locate where the model's loads jump (reversed "
               "flow begins or ends at a station), interpolate B, f and the response with those "
               "jumps removed and end the propagators' intervals there "
               "([solvers.md](solvers.md#propagator-method), Eqs. P6-P7); `false`, and always "
               "with `\"integrate\"`: the plain trigonometric interpolant, whose error then "
               "falls only like 1/N"),
      Row("solution.method",
          EnumMember<SolutionMethod>([](auto& c) -> auto& { return c.solution.method; },
                                     {{"propagator", SolutionMethod::kPropagator},
                                      {"integrate", SolutionMethod::kIntegrate}}))
          .Doc("how each quasilinearization iteration solves its linear periodic problem: "
               "`\"propagator\"` (fourth-order Magnus propagators over the tabulated B and f, "
               "[solvers.md](solvers.md#propagator-method)) or `\"integrate\"` (the paper's: "
               "`integrator` on Eqs. (6) and (11))"),
      Row("solution.start",
          EnumMember<ResponseStart>([](auto& c) -> auto& { return c.solution.start; },
                                    {{"auto", ResponseStart::kAuto},
                                     {"rigid", ResponseStart::kRigid},
                                     {"plain-table", ResponseStart::kPlainTable}}))
          .Doc("how the quasilinearization starts where the loads jump (with `locate_jumps` "
               "and `method = \"propagator\"`): `\"rigid\"` from the rigid blade on the "
               "full table (the paper's start; `rotoraero paper` uses it); `\"plain-table\"` "
               "the first iterations on the plain table of `samples` until the response "
               "changes by less than 0.5, then the full table from that response "
               "([solvers.md](solvers.md#quasilinearization-solveperiodicresponse), \"Plain-table "
               "start\"); `\"auto\"`: `\"plain-table\"` "
               "in modal coordinates, `\"rigid\"` in nodal ones"),
      // [trim]
      Row("trim.type", EnumMember<TrimType>([](auto& c) -> auto& { return c.trim.type; },
                                            {{"propulsive", TrimType::kPropulsive},
                                             {"coupled", TrimType::kCoupled},
                                             {"fixed", TrimType::kFixed},
                                             {"wind-tunnel", TrimType::kWindTunnel}}))
          .Doc("`\"propulsive\"`: rigid-blade propulsive trim (the paper's); `\"coupled\"`: the "
               "same trim with the analysed blade's own mean hub loads (Eq. (A25); rigid-flap: "
               "needs `model.flap_frequency` > 1); `\"wind-tunnel\"`: given "
               "`controls.shaft_deg`, target thrust and zero first-harmonic tip flapping (A27); "
               "`\"fixed\"`: given controls, no trim (A26). docs/theory.md, \"Trim types\""),
      Row("trim.tolerance", Member([](auto& c) -> auto& { return c.trim.tolerance; }))
          .In(LeftOpen(0, 0.1))
          .Doc("on the residual of the trim equations"),
      Row("trim.max_iterations", Member([](auto& c) -> auto& { return c.trim.max_iterations; }))
          .In(Closed(1, kMaxIterations))
          .Doc("trim iteration limit"),
      Row("trim.jacobian",
          EnumMember<TrimJacobian>(
              [](auto& c) -> auto& { return c.trim.jacobian; },
              {{"broyden", TrimJacobian::kBroyden}, {"newton", TrimJacobian::kNewton}}))
          .Doc("the Jacobian of the response trims (`coupled`, `wind-tunnel`, `fixed`): "
               "`\"broyden\"`: finite differences (`trim.differences`), then Broyden's "
               "rank-one updates while their steps halve the residual; `\"newton\"`: central "
               "differences at every step. The rigid-blade trims always evaluate theirs. "
               "docs/theory.md, \"Trim types\""),
      Row("trim.differences",
          EnumMember<TrimDifferences>(
              [](auto& c) -> auto& { return c.trim.differences; },
              {{"central", TrimDifferences::kCentral}, {"forward", TrimDifferences::kForward}}))
          .Doc("the finite differences of the response trims' Jacobians with `trim.jacobian "
               "= \"broyden\"`: `\"central\"` (10 responses for the coupled trim), "
               "`\"forward\"` from the residual already known (5 responses; may end at a "
               "different point within the trim tolerance, or find a solution central's path "
               "misses). Newton's are always central. docs/theory.md, \"Trim types\""),
      // [controls]
      Row("controls.theta0_deg", Member([](auto& c) -> auto& { return c.controls.theta0_deg; }))
          .Unit("deg")
          .In(Closed(-45, 45))
          .Doc("collective theta0 (root pitch, the twist added)")
          .Valid("required by `fixed`"),
      Row("controls.theta1c_deg", Member([](auto& c) -> auto& { return c.controls.theta1c_deg; }))
          .Unit("deg")
          .In(Closed(-45, 45))
          .Doc("lateral cyclic theta1c (cos psi)")
          .Valid("required by `fixed`"),
      Row("controls.theta1s_deg", Member([](auto& c) -> auto& { return c.controls.theta1s_deg; }))
          .Unit("deg")
          .In(Closed(-45, 45))
          .Doc("longitudinal cyclic theta1s (sin psi)")
          .Valid("required by `fixed`"),
      Row("controls.shaft_deg", Member([](auto& c) -> auto& { return c.controls.shaft_deg; }))
          .Unit("deg")
          .In(Closed(-60, 60))
          .Doc("alpha_R, angle of attack of the hub plane, positive nose up")
          .Valid("required by `wind-tunnel`; `fixed`: for the momentum inflow; refused by "
                 "`propulsive` and `coupled` (they solve it)"),
      Row("controls.lambda", Member([](auto& c) -> auto& { return c.controls.lambda; }))
          .In(Closed(-1, 1))
          .Doc("inflow ratio, positive down")
          .Valid("`fixed` needs it or `shaft_deg` (then Glauert's inflow with the blade's own "
                 "thrust); `wind-tunnel`: given inflow instead of Glauert's"),
      // [inflow]
      Row("inflow.model", EnumMember<InflowModel>([](auto& c) -> auto& { return c.inflow.model; },
                                                  {{"uniform", InflowModel::kUniform},
                                                   {"linear", InflowModel::kLinear},
                                                   {"dynamic", InflowModel::kDynamic}}))
          .Doc("inflow over the disc (`aero/inflow.h`): `\"uniform\"` Glauert's momentum inflow, "
               "`\"linear\"` Drees' first-harmonic variation of it, `\"dynamic\"` Pitt-Peters "
               "dynamic inflow states coupled to the blade (docs/theory.md, \"Inflow models\")")
          .Valid("`\"linear\"`, `\"dynamic\"`: elastic blade only; `\"dynamic\"` needs air"),
  };
}

// Section of a dotted key ("blade.targets.lag1" -> "blade.targets"), "" for top level.
std::string Parent(std::string_view key) {
  size_t dot = key.rfind('.');
  return dot == std::string_view::npos ? "" : std::string(key.substr(0, dot));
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

}  // namespace

const std::vector<CaseKey>& CaseKeys() {
  static const auto* keys = new std::vector<CaseKey>(MakeCaseKeys());
  return *keys;
}

const CaseKey* FindCaseKey(std::string_view key) {
  for (const CaseKey& k : CaseKeys()) {
    if (k.key == key) return &k;
  }
  return nullptr;
}

const std::vector<std::string>& CaseSections() {
  static const auto* sections = [] {
    auto* s = new std::vector<std::string>;
    for (const CaseKey& k : CaseKeys()) {
      // Every enclosing table of the key, outermost first.
      for (size_t dot = k.key.find('.'); dot != std::string::npos; dot = k.key.find('.', dot + 1)) {
        std::string section = k.key.substr(0, dot);
        if (std::find(s->begin(), s->end(), section) == s->end()) s->push_back(section);
      }
    }
    return s;
  }();
  return *sections;
}

bool IsCaseSection(std::string_view key) {
  const auto& s = CaseSections();
  return std::find(s.begin(), s.end(), key) != s.end();
}

std::string UnknownKeyMessage(const std::string& key) {
  std::string parent = Parent(key);
  std::vector<std::string> names;
  for (const std::string& s : CaseSections()) {
    if (Parent(s) == parent) names.push_back(s);
  }
  for (const CaseKey& k : CaseKeys()) {
    if (Parent(k.key) == parent) names.push_back(k.key);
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
  } else if (!IsCaseSection(parent)) {
    message = "unknown key";
  } else {
    message = "unknown key in [" + parent + "]; valid keys: " + valid;
  }
  if (!best.empty()) message += "; did you mean '" + best + "'?";
  return message;
}

namespace {

const char* TypeName(const KeyBinding& b) {
  switch (b.type) {
    case KeyType::kString:
      return "string";
    case KeyType::kEnum:
      return "enum";
    case KeyType::kBoolean:
      return "boolean";
    case KeyType::kInteger:
      return b.optional ? "integer, optional" : "integer";
    case KeyType::kNumber:
      return b.optional ? "number, optional" : "number";
    case KeyType::kDistribution:
      return "distribution";
    case KeyType::kNumberArray:
      return "array of numbers";
  }
  return "";
}

std::string DefaultText(const CaseKey& k) {
  const std::optional<CaseValue> v = k.member.get(Case{});
  std::string text = "none";
  if (v) {
    text = std::visit(
        [&](const auto& x) -> std::string {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, std::string>) {
            return "`\"" + x + "\"`";
          } else if constexpr (std::is_same_v<T, bool>) {
            return x ? "`true`" : "`false`";
          } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double>) {
            return FormatDouble(x);
          } else if constexpr (std::is_same_v<T, Distribution>) {
            if (x.IsUniform()) return FormatDouble(x.f().front());
            return "`{x = " + KeyNumberList(x.x()) + ", value = " + KeyNumberList(x.f()) + "}`";
          } else {
            return "`" + KeyNumberList(x) + "`";
          }
        },
        *v);
  }
  if (k.default_doc.empty()) return text;
  std::string doc = k.default_doc;
  if (size_t at = doc.find("{}"); at != std::string::npos) doc.replace(at, 2, text);
  return doc;
}

std::string ValidText(const CaseKey& k) {
  std::string text;
  if (k.member.type == KeyType::kEnum) {
    for (const std::string& c : k.member.choices)
      text += (text.empty() ? "`\"" : ", `\"") + c + "\"`";
  } else if (k.range) {
    text = k.range->Interval();
    if (k.range_if) text += "; " + k.range_if->range.Interval() + " " + k.range_if->when;
  }
  if (!k.valid.empty()) text += (text.empty() ? "" : "; ") + k.valid;
  return text.empty() ? "any" : text;
}

constexpr std::string_view kBegin = "<!-- keys:begin ";
constexpr std::string_view kBeginEnd = " -->\n";
constexpr std::string_view kEnd = "<!-- keys:end -->";

}  // namespace

void WriteCaseKeyReference(std::ostream& out, const std::string& section) {
  out << "| key | meaning | type | unit | default | valid |\n"
      << "| --- | --- | --- | --- | --- | --- |\n";
  for (const CaseKey& k : CaseKeys()) {
    if (Parent(k.key) != section) continue;
    const std::string unit = !k.unit.empty() ? k.unit : k.is_string() || !k.range ? "" : "-";
    out << "| `" << k.key.substr(section.size() + 1) << "` | " << k.doc << " | "
        << TypeName(k.member) << " | " << unit << " | " << DefaultText(k) << " | " << ValidText(k)
        << " |\n";
  }
}

std::string UpdateCaseKeyReference(std::string_view doc) {
  std::string out;
  std::vector<std::string> done;
  size_t pos = 0;
  for (size_t begin; (begin = doc.find(kBegin, pos)) != std::string_view::npos;) {
    const size_t name = begin + kBegin.size();
    const size_t name_end = doc.find(kBeginEnd, name);
    const size_t end = doc.find(kEnd, name);
    if (name_end == std::string_view::npos || end == std::string_view::npos || end < name_end)
      throw std::runtime_error("case key reference: malformed block at offset " +
                               std::to_string(begin));
    const std::string section(doc.substr(name, name_end - name));
    if (!IsCaseSection(section))
      throw std::runtime_error("case key reference: no section [" + section + "]");
    bool has_keys = false;
    for (const CaseKey& k : CaseKeys()) has_keys = has_keys || Parent(k.key) == section;
    if (!has_keys)
      throw std::runtime_error("case key reference: section [" + section + "] has no keys");
    std::ostringstream table;
    WriteCaseKeyReference(table, section);
    out += doc.substr(pos, name_end + kBeginEnd.size() - pos);
    out += table.str();
    out += kEnd;
    pos = end + kEnd.size();
    done.push_back(section);
  }
  out += doc.substr(pos);
  for (const CaseKey& k : CaseKeys()) {
    const std::string section = Parent(k.key);
    if (std::find(done.begin(), done.end(), section) == done.end())
      throw std::runtime_error("case key reference: no block for section [" + section + "]");
  }
  return out;
}

}  // namespace rotoraero
