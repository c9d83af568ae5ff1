// The data of a rotor case, as read from a TOML case file (docs/case-file.md).
// Everything is nondimensional as in Celi & Friedmann (1988): lengths by the rotor
// radius R, time by 1/Omega (so frequencies are per rev), mass per length by m0.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "blade/distribution.h"

namespace rotoraero {

// [blade.targets]: uncoupled rotating fundamental frequencies (per rev) from which the
// stiffnesses are solved (fem/targets.h). Each given target replaces the corresponding
// stiffness (its distribution's shape is kept, its level is solved).
struct FrequencyTargets {
  std::optional<double> flap1;     // solves EI_flap
  std::optional<double> lag1;      // solves EI_lag
  std::optional<double> torsion1;  // solves GJ
};

// [blade]
struct BladeProperties {
  Distribution mass{1.0};     // m / m0
  Distribution EI_flap{0.0};  // EI_flap / (m0 Omega^2 R^4), flapwise (out of plane)
  Distribution EI_lag{0.0};   // EI_lag / (m0 Omega^2 R^4), chordwise (in plane)
  Distribution GJ{0.0};       // GJ / (m0 Omega^2 R^4)
  Distribution km1{0.0};      // mass radius of gyration about the chord line / R
  Distribution km2{0.025};    // mass radius of gyration about the normal to the chord / R
  // Tensile (area) radius of gyration about the elastic axis / R, for the tension-torsion
  // (trapeze) stiffness N kA^2 (Hodges & Dowell 1974); 0 omits it, as [CF88] does.
  Distribution kA{0.0};
  Distribution x_I{0.0};      // centre of mass ahead of the elastic axis, in chords
  Distribution x_A{0.0};      // aerodynamic centre ahead of the elastic axis, in chords
  Distribution twist_deg{0.0};  // built-in twist, degrees, added to the root pitch
  double chord = 0.05498;     // c / R
  double root_offset = 0.0;   // e / R: distance from the rotation axis to the blade root
  double precone_deg = 0.0;   // beta_p, degrees
  // Element nodes as fractions of the blade length (from root 0 to tip 1).
  std::vector<double> nodes{0.0, 0.225, 0.45, 0.675, 0.9, 1.0};
  FrequencyTargets targets;
};

// [rotor]
struct RotorProperties {
  int blades = 4;
  double lock_number = 5.5;          // gamma = rho a c R^4 / I_b
  double solidity = 0.07;            // sigma = b c / (pi R)
  double thrust_coefficient = 0.005; // C_T (trim target)
  double lift_slope = 6.2832;        // a, per radian
  double drag_coefficient = 0.01;    // profile drag C_d0
  double flat_plate_area = 0.01;     // f / (pi R^2), equivalent parasite area
  double moment_coefficient = 0.0;   // C_m0 about the aerodynamic centre
};

// [flight]
struct FlightCondition {
  double mu = 0.0;  // advance ratio V cos(alpha) / (Omega R)
};

enum class Basis { kCoupled, kUncoupled };
enum class Coordinates { kModal, kNodal };
enum class JacobianMethod { kAutomatic, kFiniteDifference };
enum class Integrator { kAdams, kRk4 };
enum class FloquetAlgorithm { kSinglePass, kNPass };
// How each quasilinearization iteration solves its linear periodic problem
// (docs/solvers.md): Magnus propagators over the tabulated B, f, or the paper's
// integration of Eqs. (6) and (11) with `integrator`.
enum class SolutionMethod { kPropagator, kIntegrate };

// [solution]
struct SolutionOptions {
  Basis basis = Basis::kCoupled;
  // Coupled basis: number of rotating coupled modes. 12 (not the paper's 6) so the least
  // damped exponents are converged: the basis convergence study in docs/user-guide.md.
  int modes = 12;
  int modes_per_dof = 2;     // uncoupled basis: modes per degree of freedom (flap, lag, torsion)
  Coordinates coordinates = Coordinates::kModal;
  JacobianMethod jacobian = JacobianMethod::kAutomatic;
  double fd_step = 1e-6;     // h of Celi & Friedmann Eqs. (20)-(21)
  int gauss_points = 5;      // per element
  Integrator integrator = Integrator::kAdams;
  double tolerance = 1e-10;  // e_R = e_A of the ODE solver (docs/solvers.md: accuracy study)
  int rk4_steps = 720;       // steps per period of the fixed-step Runge-Kutta reference
  FloquetAlgorithm floquet = FloquetAlgorithm::kSinglePass;
  double ql_tolerance = 1e-5;  // quasilinearization: change of response and exponents
  int ql_max_iterations = 20;
  // Linearization samples per period (0: evaluate the Jacobians wherever the integrator
  // asks, as Celi & Friedmann; N: tabulate at N azimuths, trigonometric interpolation).
  int samples = 64;
  // kPropagator with samples = 0 evaluates the model at the propagators' Gauss points.
  SolutionMethod method = SolutionMethod::kPropagator;
};

// Which blade the propulsive trim balances (docs/theory.md, "Trim types").
enum class TrimType {
  kPropulsive,  // the rigid, spring-restrained blade of solve/trim.h (the paper's trim)
  kCoupled,     // the analysed blade itself: its own mean hub loads (Eqs. (A18), (H1))
  kFixed,       // no trim: the controls are given (Eq. (A26))
  kWindTunnel,  // given shaft angle: thrust and zero first-harmonic flapping (Eq. (A27))
};

// [trim]
struct TrimOptions {
  TrimType type = TrimType::kPropulsive;
  double tolerance = 1e-10;  // on the residual of the trim equations
  int max_iterations = 50;
};

enum class ModelType { kElasticBlade, kRigidFlap };

// [model]
struct ModelOptions {
  ModelType type = ModelType::kElasticBlade;
  // rigid-flap model only (Celi & Friedmann are not concerned; textbook check):
  double lock_number = 5.5;     // gamma
  double flap_frequency = 1.0;  // p, per rev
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
  SolutionOptions solution;
  TrimOptions trim;
  ControlInputs controls;
};

}  // namespace rotoraero
