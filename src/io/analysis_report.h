// Output of the `trim` and `analyze` commands: JSON for programs, tables for people,
// CSV files for plotting.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "analysis/analysis.h"

namespace rotoraero {

// {"mu":..,"theta0_deg":..,"theta1c_deg":..,"theta1s_deg":..,"alpha_deg":..,
//  "lambda":..,"iterations":..,"converged":..,"residual":..,"message":..}
nlohmann::json TrimJson(double mu, const TrimResult& t);
std::string TrimTable(const std::string& case_name, double mu, const TrimResult& t,
                      const std::string& title = "Propulsive trim");

// trim.hub_loads of the analyze document: {"available", "blades", "CT", "CH", "CY", "CMx",
// "CMy", "vibratory": {"per_rev", "CT", ...}} or {"available": false, "note"}.
nlohmann::json HubLoadsJson(const RotorHubLoads& h);
// The hub-load lines of the analyze table: the blade's mean loads beside the trim
// model's, and the N_b/rev amplitudes.
std::string HubLoadsTable(const AnalysisResult& r);

// The analyze command's document (see docs/user-guide.md).
nlohmann::json AnalysisJson(const std::string& case_name, const AnalysisResult& r);
std::string AnalysisTable(const std::string& case_name, const AnalysisResult& r);

// DIR/tip_response.csv and DIR/exponents.csv (full precision).
void WriteAnalysisCsv(const std::string& dir, const AnalysisResult& r);

}  // namespace rotoraero
