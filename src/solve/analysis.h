// One complete analysis of a case at an advance ratio: propulsive trim, rotating modes
// at the trimmed collective, periodic response by quasilinearization and Floquet
// stability with labelled exponents (Celi & Friedmann 1988, the whole procedure).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "blade/case.h"
#include "core/phase_timer.h"
#include "fem/structure.h"
#include "model/blade_system.h"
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
  TrimResult trim;
  OperatingPoint point;
  std::vector<Mode> basis_modes;  // the modes of the basis (coupled or uncoupled)
  ModeReference reference;        // what the exponents are labelled against
  QuasilinearizationReport response;
  std::vector<IdentifiedMode> modes;  // labelled exponents of the converged linearization
  TipResponse tip;
  PhaseTimes times;  // exclusive CPU time by phase of this analysis (Celi & Friedmann Fig. 2)
  bool ok() const { return trim.converged && response.converged; }
  std::string failure;  // why not ok
};

struct AnalysisOptions {
  int tip_points = 73;  // azimuths of the tip response, 0 to 360 deg inclusive
  // Sweep tracking: label the exponents by matching the previous point's modes.
  const std::vector<IdentifiedMode>* previous = nullptr;
};

// Structure of a case (targets resolved, mesh built): shareable between points.
// The rigid-blade trim takes the blade's uncoupled first flap frequency.
AnalysisResult Analyze(const Case& c, const Structure& s, double mu,
                       const AnalysisOptions& options = {});

// Labels the exponents of a converged linearization: from `reference` alone, or by
// tracking `previous` (a neighbouring point of a sweep) when given and not empty. The
// two real multipliers of a mode whose frequency locks onto j/2 per rev both take its
// label.
std::vector<IdentifiedMode> LabelModes(const std::vector<FloquetExponent>& exponents,
                                       const ModeReference& reference,
                                       const std::vector<IdentifiedMode>* previous = nullptr);

// The trim alone.
TrimResult TrimCase(const Case& c, const Structure& s, double mu);

// The textbook rigid flapping blade ([model] type = "rigid-flap"): trimmed with the same
// rigid-blade propulsive trim (Lock number and flap frequency of [model]), then its
// periodic response and Floquet exponents through the same solvers. The tip response's
// flap is beta (the tip of a unit-radius rigid blade), lag and torsion are zero.
AnalysisResult AnalyzeRigidFlap(const Case& c, double mu);

}  // namespace rotoraero
