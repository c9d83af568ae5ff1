// A rotor case as the analysis takes it (docs/case-file.md): the blade and rotor data
// (blade/blade.h) and the analysis-level options. The solver and model options take
// their defaults from the structs of the solvers and models that own them, so that each
// default exists once: the case file's defaults are the library's.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aero/factory.h"
#include "aero/inflow.h"
#include "blade/blade.h"
#include "fem/structure.h"
#include "model/blade_system.h"
#include "model/rigid_flap.h"
#include "solve/ode.h"
#include "solve/quasilinearization.h"
#include "solve/trim.h"

namespace rotoraero {

// How the quasilinearization starts (docs/solvers.md "Plain-table start"): kAuto is
// kPlainTable in modal coordinates and kRigid in nodal ones.
enum class ResponseStart { kAuto, kRigid, kPlainTable };

// [solution]
struct SolutionOptions {
  Basis basis = BasisOptions{}.basis;
  // Coupled basis: number of rotating coupled modes (model/blade_system.h).
  int modes = BasisOptions{}.modes;
  int modes_per_dof = BasisOptions{}.modes_per_dof;  // uncoupled basis, per degree of freedom
  Coordinates coordinates = BasisOptions{}.coordinates;
  JacobianMethod jacobian = BladeSystemOptions{}.jacobian;
  double fd_step = BladeSystemOptions{}.fd_step;  // h of Celi & Friedmann Eqs. (20)-(21)
  int gauss_points = 5;                           // per element
  Integrator integrator = OdeOptions{}.method;
  double tolerance = OdeOptions{}.tolerance;  // e_R = e_A of the ODE solver
  int rk4_steps = OdeOptions{}.rk4_steps;
  FloquetAlgorithm floquet = QuasilinearizationOptions{}.floquet;
  double ql_tolerance = QuasilinearizationOptions{}.tolerance;
  int ql_max_iterations = QuasilinearizationOptions{}.max_iterations;
  int samples = QuasilinearizationOptions{}.samples;  // linearization samples per period
  // Where the loads jump; unset: 128 in modal coordinates, 0 (`samples`) in nodal ones
  // (QuasilinearizationOptionsFrom).
  std::optional<int> jump_samples;
  bool locate_jumps = QuasilinearizationOptions{}.locate_jumps;  // docs/solvers.md Eq. P6
  SolutionMethod method = QuasilinearizationOptions{}.method;
  ResponseStart start = ResponseStart::kAuto;
};

// Which blade the propulsive trim balances (docs/theory.md, "Trim types").
enum class TrimType {
  kPropulsive,  // the rigid, spring-restrained blade of model/rigid_rotor.h (the paper's trim)
  kCoupled,     // the analysed blade itself: its own mean hub loads (Eqs. (A18), (H1))
  kFixed,       // no trim: the controls are given (Eq. (A26))
  kWindTunnel,  // given shaft angle: thrust and zero first-harmonic flapping (Eq. (A27))
};

// The finite differences of Broyden's Jacobians of the response trims (docs/theory.md,
// "Trim types"); Newton's are always central.
enum class TrimDifferences { kForward, kCentral };

// [trim]
struct TrimOptions {
  TrimType type = TrimType::kPropulsive;
  double tolerance = TrimSolverOptions{}.tolerance;  // on the residual of the trim equations
  int max_iterations = TrimSolverOptions{}.max_iterations;
  // The response trims' (coupled, wind-tunnel, fixed) Jacobian updates; the rigid-blade
  // and propulsive trims always evaluate theirs (cheap).
  TrimJacobian jacobian = TrimJacobian::kBroyden;
  TrimDifferences differences = TrimDifferences::kCentral;
};

enum class ModelType { kElasticBlade, kRigidFlap };

// [model]
struct ModelOptions {
  ModelType type = ModelType::kElasticBlade;
  // rigid-flap model only (Celi & Friedmann are not concerned; textbook check):
  double lock_number = RigidFlapParameters{}.lock_number;        // gamma
  double flap_frequency = RigidFlapParameters{}.flap_frequency;  // p, per rev
};

// [controls]: the given controls of trim.type = "fixed", the shaft angle of "wind-tunnel",
// the initial guesses of the trims. Unset keys are not given.
struct ControlInputs {
  std::optional<double> theta0_deg;   // collective, degrees
  std::optional<double> theta1c_deg;  // lateral cyclic (cos psi), degrees
  std::optional<double> theta1s_deg;  // longitudinal cyclic (sin psi), degrees
  std::optional<double> shaft_deg;    // alpha_R, hub-plane angle of attack, nose up, degrees
  std::optional<double> lambda;       // inflow ratio, positive down
};

struct Case {
  std::string source;  // the file it was read from ("" if built in code)
  std::string name;    // [case] name, or the file's stem
  std::string description;
  ModelOptions model;
  BladeProperties blade;
  RotorProperties rotor;
  FlightCondition flight;
  AeroOptions aero;      // [aero]: the section aerodynamic model (aero/factory.h)
  InflowOptions inflow;  // [inflow]: the inflow model over the disc (aero/inflow.h)
  SolutionOptions solution;
  TrimOptions trim;
  ControlInputs controls;
};

// --- The solver and model options of a case ------------------------------------------

// solution.integrator, tolerance, rk4_steps, floquet, ql_tolerance, ql_max_iterations,
// samples, method (the propagator method with the predictive stop).
QuasilinearizationOptions QuasilinearizationOptionsFrom(const SolutionOptions& solution);
// The response change below which a plain-table start hands over to the full table
// (QuasilinearizationOptions::plain_start; docs/solvers.md "Plain-table start").
inline constexpr double kPlainStartChange = 0.5;
// solution.jacobian, fd_step.
BladeSystemOptions SystemOptionsFrom(const SolutionOptions& o);
// solution.basis, modes, modes_per_dof, coordinates.
BasisOptions BasisOptionsFrom(const SolutionOptions& o);
// trim.tolerance, max_iterations.
TrimSolverOptions TrimSolverOptionsFrom(const TrimOptions& o);

// --- Models of a case ----------------------------------------------------------------

// The case's blade with its targets resolved and its mesh (solution.gauss_points).
// Throws InputError for an unreachable target.
Structure BuildStructure(const Case& c);

// The blade system of a case at an operating point (section model [aero], air of
// [rotor]), with the basis of ChooseBasis at the point's collective; `chosen`, if
// given, receives the basis's modes.
std::unique_ptr<BladeSystem> MakeBladeSystem(const Case& c, const Structure& s,
                                             const OperatingPoint& point,
                                             const BladeSystemOptions& options,
                                             std::vector<Mode>* chosen = nullptr);

// The operating point of trim unknowns x at advance ratio mu with the inflow model of
// [inflow]: for "linear", the Drees harmonics (docs/theory.md Eq. (I3)) of the induced
// inflow lambda_i = lambda + mu tan(alpha_R) (Eq. (I4)).
OperatingPoint OperatingPointOf(const TrimVector& x, double mu, const InflowOptions& inflow);

// The rigid flapping blade of a rigid-flap case: gamma = model.lock_number,
// p = model.flap_frequency, mu = flight.mu, with the given controls and inflow.
RigidFlapParameters RigidFlapParametersOf(const Case& c, const RigidFlapControls& controls = {});

}  // namespace rotoraero
