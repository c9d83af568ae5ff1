// One complete analysis of a case at an advance ratio: propulsive trim, rotating modes
// at the trimmed collective, periodic response by quasilinearization and Floquet
// stability with labelled exponents (Celi & Friedmann 1988, the whole procedure).
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "analysis/case.h"
#include "analysis/trim.h"
#include "core/phase_timer.h"
#include "fem/structure.h"
#include "model/blade_system.h"
#include "model/hub_loads.h"
#include "solve/mode_continuation.h"
#include "solve/mode_identification.h"
#include "solve/quasilinearization.h"
#include "solve/trim.h"

namespace rotoraero {

// Tip response over one period.
struct TipResponse {
  std::vector<double> psi_deg;
  std::vector<double> flap, lag, torsion_deg;  // w/R, v/R, phi (degrees) at the tip
};

struct AnalysisResult {
  double mu = 0.0;
  TrimType trim_type = TrimType::kPropulsive;
  TrimResult trim;  // the trim the blade is analysed at (trim.type)
  // coupled, wind-tunnel: the rigid-blade trim they started from (where it converged).
  TrimResult rigid_trim;
  OperatingPoint point;
  std::vector<Mode> basis_modes;  // the modes of the basis (coupled or uncoupled)
  ModeReference reference;        // what the exponents are labelled against
  QuasilinearizationReport response;
  std::vector<IdentifiedMode> modes;  // labelled exponents of the converged linearization
  TraceCheck trace;
  TipResponse tip;
  // The analysed blade's own hub loads from its converged periodic response
  // (model/hub_loads.h); not available without air or without a converged response.
  RotorHubLoads hub_loads;
  PhaseTimes times;  // exclusive CPU time by phase of this analysis (Celi & Friedmann Fig. 2)
  bool ok() const { return trim.converged() && response.converged(); }
  // How it ended: the trim's summary if the trim did not converge (the response then did
  // not run), else the response's. A point that threw (study/sweep.h) has a trim not run.
  const SolverSummary& status() const {
    return trim.converged() ? static_cast<const SolverSummary&>(response) : trim;
  }
  std::string failure;  // why not ok (the failed stage's message, or the exception's)
};

struct AnalysisOptions {
  int tip_points = 73;  // azimuths of the tip response, 0 to 360 deg inclusive
};

// Structure of a case (targets resolved, mesh built): shareable between points.
// The rigid-blade trim takes the blade's uncoupled first flap frequency. The trims are
// those of analysis/trim.h; the labels and the trace check those of
// solve/mode_continuation.h and solve/mode_identification.h.
AnalysisResult Analyze(const Case& c, const Structure& s, double mu,
                       const AnalysisOptions& options = {});

// The analysis of a case by trim.type (docs/theory.md, "Trim types"): propulsive, the
// rigid-blade trim; coupled, wind-tunnel and fixed, trims of the analysed model's own
// periodic response (each evaluation a converged response), the modal basis at the
// rigid trim's (or the given) collective.
//
// The textbook rigid flapping blade ([model] type = "rigid-flap"): trimmed with the same
// rigid-blade propulsive trim (Lock number and flap frequency of [model]), then its
// periodic response and Floquet exponents through the same solvers. The tip response's
// flap is beta (the tip of a unit-radius rigid blade), lag and torsion are zero.
AnalysisResult AnalyzeRigidFlap(const Case& c, double mu);

}  // namespace rotoraero
