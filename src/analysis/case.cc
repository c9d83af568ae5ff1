#include "analysis/case.h"

#include <cmath>

namespace rotoraero {

QuasilinearizationOptions QuasilinearizationOptionsFrom(const SolutionOptions& solution) {
  QuasilinearizationOptions options;
  options.ode.method = solution.integrator;
  options.ode.tolerance = solution.tolerance;
  options.ode.rk4_steps = solution.rk4_steps;
  options.floquet = solution.floquet;
  options.tolerance = solution.ql_tolerance;
  options.max_iterations = solution.ql_max_iterations;
  options.samples = solution.samples;
  // The nodal model is a check on the modal basis to 2e-3 per rev (issue 11): `samples`
  // serve it where the loads jump (stiff, mu = 0.3: its labelled exponents within 3e-7 of
  // 128 samples', 23 % less CPU; docs/solvers.md "Nodal model").
  options.jump_samples = solution.jump_samples.value_or(
      solution.coordinates == Coordinates::kNodal ? 0 : options.jump_samples);
  options.locate_jumps = solution.locate_jumps;
  options.method = solution.method;
  options.predictive_stop = solution.method == SolutionMethod::kPropagator;
  // Its modes up to ~800/rev need 4096 intervals for 2e-7 but 1024 for 1e-5.
  if (solution.coordinates == Coordinates::kNodal) options.propagator_accuracy = 1e-5;
  // The nodal model's step doubling, at a deformed linearization, asks twice the intervals
  // it asks at the rigid blade (its ~800/rev modes), so it starts from the rigid blade.
  const bool plain =
      solution.start == ResponseStart::kPlainTable ||
      (solution.start == ResponseStart::kAuto && solution.coordinates == Coordinates::kModal);
  if (plain) options.plain_start = kPlainStartChange;
  return options;
}

BladeSystemOptions SystemOptionsFrom(const SolutionOptions& o) {
  BladeSystemOptions s;
  s.jacobian = o.jacobian;
  s.fd_step = o.fd_step;
  return s;
}

BasisOptions BasisOptionsFrom(const SolutionOptions& o) {
  return {.basis = o.basis,
          .modes = o.modes,
          .modes_per_dof = o.modes_per_dof,
          .coordinates = o.coordinates};
}

TrimSolverOptions TrimSolverOptionsFrom(const TrimOptions& o) {
  return {.tolerance = o.tolerance, .max_iterations = o.max_iterations};
}

Structure BuildStructure(const Case& c) { return BuildStructure(c.blade, c.solution.gauss_points); }

std::unique_ptr<BladeSystem> MakeBladeSystem(const Case& c, const Structure& s,
                                             const OperatingPoint& point,
                                             const BladeSystemOptions& options,
                                             std::vector<Mode>* chosen) {
  return MakeBladeSystem(s, c.rotor, c.aero, BasisOptionsFrom(c.solution), point, options, chosen);
}

OperatingPoint OperatingPointOf(const TrimVector& x, double mu, const InflowOptions& inflow) {
  OperatingPoint p{.theta0 = x(kTrimTheta0),
                   .theta1c = x(kTrimTheta1c),
                   .theta1s = x(kTrimTheta1s),
                   .mu = mu,
                   .lambda = x(kTrimLambda)};
  if (inflow.model == InflowModel::kLinear) {
    // Drees' harmonics scale the induced part of the inflow (Eq. (I4)).
    const double induced = x(kTrimLambda) + mu * std::tan(x(kTrimAlphaR));
    const InflowGradients k = DreesGradients(mu, x(kTrimLambda));
    p.lambda_c = k.k_x * induced;
    p.lambda_s = k.k_y * induced;
  }
  return p;
}

RigidFlapParameters RigidFlapParametersOf(const Case& c, const RigidFlapControls& controls) {
  RigidFlapParameters p;
  p.lock_number = c.model.lock_number;
  p.flap_frequency = c.model.flap_frequency;
  p.mu = c.flight.mu;
  p.theta0 = controls.theta0;
  p.theta1c = controls.theta1c;
  p.theta1s = controls.theta1s;
  p.twist = controls.twist;
  p.inflow = controls.inflow;
  return p;
}

}  // namespace rotoraero
