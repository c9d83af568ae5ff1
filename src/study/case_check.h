// The checks of a case that need its models, shared by the CLI (apps/commands/) and the
// Python package (python/): run by LoadCase as part of validation, so a problem names the
// key's file and line (or --set) before any work.
#pragma once

#include <optional>
#include <string>

#include "analysis/case.h"
#include "fem/structure.h"
#include "io/case_reader.h"

namespace rotoraero {

// What a command does with a case.
enum class CaseUse { kModes, kTrim, kAnalysis };

// The frequency targets reachable, the structural eigenproblem sound, air for a trim, a
// flap frequency a trim accepts, and a stable RK4 step. `structure` receives the elastic
// blade's model, built once; `warning`, if given, a warning to print before the work (an
// RK4 step within the stability limit that still damps the basis's highest mode
// noticeably).
CaseCheck ModelCheck(CaseUse use, std::optional<Structure>* structure = nullptr,
                     std::string* warning = nullptr);

// ModelCheck for a command that needs the elastic-blade model (modes, trim).
CaseCheck ElasticModelCheck(CaseUse use, std::optional<Structure>* structure = nullptr);

// The advance ratio `mu` of an analysis, given as `option` (e.g. "--mu"), within its
// range for the case's trim type: [0, 1], or [0, 3] with trim.type = "fixed" (no trim
// exists beyond 1). Throws InputError.
void CheckAnalysisMu(const Case& c, double mu, const std::string& option);

// A warning for a model whose analysis takes minutes ("" if none): too many elements in
// nodal coordinates or too many degrees of freedom.
std::string SizeWarning(const Case& c, const Structure& s);

}  // namespace rotoraero
