// The trim drivers of an analysis (docs/theory.md, "Propulsive trim", "Trim types"):
// the rigid-blade propulsive trim (model/rigid_rotor.h), the propulsive trim of any
// hub-load model, and the trims of the analysed model's own periodic response
// (trim.type coupled, wind-tunnel, fixed), all solved by the Newton solver of
// solve/trim.h. Non-convergence is reported in the TrimResult, not thrown.
#pragma once

#include <functional>

#include "analysis/case.h"
#include "fem/structure.h"
#include "model/hub_loads.h"
#include "model/propulsive_trim.h"
#include "model/rigid_rotor.h"
#include "solve/quasilinearization.h"
#include "solve/trim.h"

namespace rotoraero {

// The rigid-blade propulsive trim at advance ratio mu in [0, 1]. Throws InputError for
// invalid input; non-convergence is reported in the result.
// `initial`, if given, replaces RigidBladeInitialGuess (e.g. the case's [controls]).
TrimResult TrimRigidBlade(const RigidBladeRotor& rotor, double mu,
                          const TrimSolverOptions& options = {},
                          const TrimVector* initial = nullptr);

// Trims with the hub loads of `hub_loads` (Jacobian by central differences), starting
// from `initial` (e.g. the rigid-blade trim). Throws InputError for an invalid target.
// fd_step: the central-difference step of the Jacobian (larger than the default for hub
// loads that carry the error of an iterative solution).
TrimResult TrimPropulsive(const PropulsiveTrimTarget& target, const HubLoadsFunction& hub_loads,
                          const TrimVector& initial, const TrimSolverOptions& options,
                          double fd_step = 1e-6);

// x with the case's [controls] in place where given (degrees to radians).
TrimVector ControlGuess(const Case& c, TrimVector x);

// The rigid-blade propulsive trim of `rotor`, from the case's [controls] where given.
TrimResult RigidTrim(const Case& c, const RigidBladeRotor& rotor, double mu);

// The rigid-blade propulsive trim alone (whatever trim.type), from the case's [controls]
// where given; the rigid blade takes the blade's uncoupled first flap frequency.
TrimResult TrimCase(const Case& c, const Structure& s, double mu);

// --- Trims of the analysed model's periodic response ---------------------------------

// The periodic response of the analysed blade at trim unknowns x, its hub loads and
// its first-harmonic (tip) flapping.
struct CoupledEvaluation {
  QuasilinearizationReport response;
  RotorHubLoads loads;
  double flap1c = 0.0, flap1s = 0.0;
};
using CoupledSolve =
    std::function<CoupledEvaluation(const TrimVector& x, const PeriodicInterpolant* warm)>;

// The quasilinearization options of a response trim's evaluations: the case's, to a
// response change of at most 1e-5, converged on the response alone.
QuasilinearizationOptions CoupledResponseOptions(const SolutionOptions& s);

// The mean hub loads of a rotor as the trim equations take them.
HubLoads MeanLoads(const RotorHubLoads& h);

// The trims of the analysed model itself (trim.type coupled, wind-tunnel, fixed) from
// the unknowns `initial` (for fixed: the given controls); `air`: the model has air.
// `response`, if given, receives the trim's last response if it is at the returned
// unknowns (empty otherwise): the start of the reported response.
TrimResult ResponseTrim(const Case& c, double mu, const TrimVector& initial,
                        const CoupledSolve& solve, bool air,
                        PeriodicInterpolant* response = nullptr);

// The unknowns a response trim starts from: the rigid trim where it converged (coupled,
// wind-tunnel), the case's [controls] over them; for wind-tunnel and fixed the given
// shaft angle, and the inflow given or Glauert's (A17) at the target thrust.
TrimVector ResponseTrimStart(const Case& c, double mu, const TrimResult* rigid,
                             const TrimVector& fallback);

}  // namespace rotoraero
