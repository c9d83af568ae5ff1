#include "io/analysis_report.h"

#include <fmt/format.h>
#include <cmath>
#include <filesystem>

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "io/table_writer.h"

namespace rotoraero {

namespace {

// `v` with `decimals` places, or in exponent form from 1e6 in magnitude (a diverged
// iterate), never 90 digits; "nan", "inf" if not finite; right-aligned in `width`.
std::string Cell(double v, int width, int decimals) {
  const std::string text = std::abs(v) < 1e6  ? Fixed(v, decimals)
                           : std::isfinite(v) ? Scientific(v, 3)
                                              : FormatDouble(v);
  return fmt::format("{:>{}}", text, width);
}

constexpr const char* kNotAResult = "last iterate, NOT A RESULT";

// The "termination" and "reason" fields of a solver's JSON (core/solver_summary.h).
void PutTermination(const SolverSummary& s, nlohmann::json* j) {
  (*j)["termination"] = std::string(TerminationName(s.termination));
  (*j)["reason"] = std::string(ReasonName(s.reason));
}

}  // namespace

nlohmann::json TrimJson(double mu, const TrimResult& t) {
  nlohmann::json j = {{"mu", mu},
                      {"theta0_deg", t.theta0 * kRadToDeg},
                      {"theta1c_deg", t.theta1c * kRadToDeg},
                      {"theta1s_deg", t.theta1s * kRadToDeg},
                      {"alpha_deg", t.alpha_R * kRadToDeg},
                      {"lambda", t.lambda},
                      {"iterations", t.iterations},
                      {"converged", t.converged()},
                      {"residual", t.residuals.cwiseAbs().maxCoeff()},
                      {"residual_history", t.residual_history},
                      {"message", t.message}};
  PutTermination(t, &j);
  return j;
}

std::string TrimTable(const std::string& case_name, double mu, const TrimResult& t,
                      const std::string& title) {
  std::string s = fmt::format("{} of '{}' at mu = {}{}\n\n", title, case_name, mu,
                              t.converged() ? "" : fmt::format(" ({})", kNotAResult));
  s += fmt::format("  collective  theta0   {} deg\n", Cell(t.theta0 * kRadToDeg, 10, 4));
  s += fmt::format("  cyclic      theta1c  {} deg\n", Cell(t.theta1c * kRadToDeg, 10, 4));
  s += fmt::format("  cyclic      theta1s  {} deg\n", Cell(t.theta1s * kRadToDeg, 10, 4));
  s += fmt::format("  rotor angle alpha_R  {} deg (positive nose up)\n",
                   Cell(t.alpha_R * kRadToDeg, 10, 4));
  s += fmt::format("  inflow      lambda   {}\n", Cell(t.lambda, 10, 6));
  s += fmt::format("\n  {} after {} Newton iterations, max |residual| = {:.2e}\n",
                   t.converged() ? "converged" : "NOT CONVERGED", t.iterations,
                   t.residuals.cwiseAbs().maxCoeff());
  if (!t.converged()) s += "  " + t.message + "\n";
  return s;
}

namespace {

// Whether the exponent of `m` is above the round-off floor of the transition matrix
// (FloquetExponent::trusted, docs/solvers.md).
bool Trusted(const IdentifiedMode& m, const std::vector<FloquetExponent>& exponents) {
  return m.exponent < 0 || m.exponent >= static_cast<int>(exponents.size()) ||
         exponents[m.exponent].trusted;
}

nlohmann::json ExponentsJson(const std::vector<IdentifiedMode>& modes,
                             const std::vector<FloquetExponent>& exponents) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : modes) {
    nlohmann::json e = {{"mode", m.label},
                        {"real", m.zeta},
                        {"imag", m.omega},
                        {"branch_confidence", m.branch_confidence},
                        {"participation", m.participation},
                        {"ambiguous", m.ambiguous},
                        {"trusted", Trusted(m, exponents)}};
    // A pair locked at j/2 per rev: one mode, two real multipliers (`real` the larger).
    if (m.locked) e["reals"] = {m.zeta, m.locked_zeta};
    if (!m.note.empty()) e["note"] = m.note;
    a.push_back(e);
  }
  return a;
}

const char* TrimTypeName(TrimType t) {
  switch (t) {
    case TrimType::kCoupled:
      return "coupled";
    case TrimType::kWindTunnel:
      return "wind-tunnel";
    case TrimType::kFixed:
      return "fixed";
    case TrimType::kPropulsive:
      break;
  }
  return "propulsive";
}

nlohmann::json CoefficientsJson(const HubLoadCoefficients& h) {
  return {{"CT", h.CT}, {"CH", h.CH}, {"CY", h.CY}, {"CMx", h.CMx}, {"CMy", h.CMy}};
}

}  // namespace

nlohmann::json HubLoadsJson(const RotorHubLoads& h) {
  if (!h.available) return {{"available", false}, {"note", h.note}};
  nlohmann::json j = CoefficientsJson(h.mean);
  j["available"] = true;
  j["blades"] = h.blades;
  nlohmann::json v = CoefficientsJson(h.vibratory);
  v["per_rev"] = h.blades;
  j["vibratory"] = v;
  return j;
}

std::string HubLoadsTable(const AnalysisResult& r) {
  const RotorHubLoads& h = r.hub_loads;
  if (!h.available) return fmt::format("\nHub loads: not available ({})\n", h.note);
  std::string s = fmt::format(
      "\nHub loads of the analysed blade, from its periodic response, {} blades\n"
      "(C_T, C_H, C_Y by rho pi R^2 (Omega R)^2, moments by rho pi R^3 (Omega R)^2; C_H aft,\n"
      "C_Y advancing side, C_My nose up, C_Mx advancing side down)\n",
      h.blades);
  s += fmt::format("  {:<6} {:>13} {:>13} {:>15}\n", "", "mean", "trim model",
                   fmt::format("{}/rev ampl.", h.blades));
  auto row = [&](const char* name, double mean, double trim, bool has_trim, double vib) {
    s += fmt::format("  {:<6} {:>13.6e} {:>13} {:>15.6e}\n", name, mean,
                     has_trim ? fmt::format("{:.6e}", trim) : std::string("-"), vib);
  };
  const bool t = r.trim.converged();
  row("C_T", h.mean.CT, r.trim.hub.thrust, t, h.vibratory.CT);
  row("C_H", h.mean.CH, r.trim.hub.h_force, t, h.vibratory.CH);
  row("C_Y", h.mean.CY, 0.0, false, h.vibratory.CY);
  row("C_Mx", h.mean.CMx, r.trim.hub.roll_moment, t, h.vibratory.CMx);
  row("C_My", h.mean.CMy, r.trim.hub.pitch_moment, t, h.vibratory.CMy);
  return s;
}

nlohmann::json AnalysisJson(const std::string& case_name, const AnalysisResult& r) {
  nlohmann::json j;
  j["case"] = case_name;
  j["mu"] = r.mu;
  j["trim"] = TrimJson(r.mu, r.trim);
  j["trim"]["type"] = TrimTypeName(r.trim_type);
  j["trim"]["hub_loads"] = HubLoadsJson(r.hub_loads);
  if (!r.rigid_trim.residual_history.empty())
    j["trim"]["rigid_trim"] = TrimJson(r.mu, r.rigid_trim);
  j["response"] = {
      {"converged", r.response.converged()},
      {"iterations", r.response.iterations()},
      {"message", r.response.message},
      {"psi_deg", r.tip.psi_deg},
      {"tip", {{"flap", r.tip.flap}, {"lag", r.tip.lag}, {"torsion_deg", r.tip.torsion_deg}}}};
  PutTermination(r.response, &j["response"]);
  bool stable = r.ok() && !r.modes.empty();  // a failed run's last iterate is no verdict
  for (const auto& m : r.modes) stable = stable && m.zeta < 0.0;
  auto number = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
  };
  j["stability"] = {{"stable", stable},
                    {"exponents", ExponentsJson(r.modes, r.response.floquet.exponents)},
                    {"trace_check",
                     {{"sum_exponents", number(r.trace.sum_exponents)},
                      {"mean_trace", number(r.trace.mean_trace)}}}};
  nlohmann::json h = nlohmann::json::array();
  for (const auto& it : r.response.history) {
    nlohmann::json ex = nlohmann::json::array();
    for (const auto& e : it.exponents) ex.push_back({{"real", e.zeta}, {"imag", e.omega}});
    h.push_back(
        {{"iteration", it.iteration},
         {"change", it.response_change},
         {"exponent_change", std::isfinite(it.exponent_change) ? nlohmann::json(it.exponent_change)
                                                               : nlohmann::json(nullptr)},
         {"function_evaluations", it.function_evaluations},
         {"model_evaluations", it.model_evaluations},
         {"seconds", it.seconds},
         {"plain_start", it.plain_start},
         {"exponents", ex}});
  }
  j["history"] = h;
  j["ok"] = r.ok();
  PutTermination(r.status(), &j);
  if (!r.failure.empty()) j["failure"] = r.failure;
  return j;
}

std::string AnalysisTable(const std::string& case_name, const AnalysisResult& r) {
  std::string s;
  if (r.trim_type != TrimType::kPropulsive) {
    s += fmt::format("Trim type '{}': {}\n", TrimTypeName(r.trim_type),
                     r.trim_type == TrimType::kCoupled
                         ? "the propulsive trim with the analysed blade's own mean hub loads"
                     : r.trim_type == TrimType::kWindTunnel
                         ? "given shaft angle; thrust and zero 1/rev flapping of the analysed blade"
                         : "the given controls; inflow given or from momentum theory");
  }
  if (!r.rigid_trim.residual_history.empty()) {
    s += fmt::format(
        "started from the rigid-blade trim (theta0 {:.4f}, theta1c {:.4f}, theta1s {:.4f}, "
        "alpha_R {:.4f} deg, lambda {:.6f})\n",
        r.rigid_trim.theta0 * kRadToDeg, r.rigid_trim.theta1c * kRadToDeg,
        r.rigid_trim.theta1s * kRadToDeg, r.rigid_trim.alpha_R * kRadToDeg, r.rigid_trim.lambda);
  }
  if (r.trim_type != TrimType::kPropulsive) {
    s += "  Newton iterate  max |residual|\n";
    for (size_t i = 0; i < r.trim.residual_history.size(); ++i)
      s += fmt::format("  {:>14} {:>15.3e}\n", i, r.trim.residual_history[i]);
    s += "\n";
  }
  s += TrimTable(case_name, r.mu, r.trim,
                 r.trim_type == TrimType::kFixed ? "Fixed controls" : "Trim");
  if (!r.trim.converged()) return s;
  s += fmt::format("\nPeriodic response: {} in {} quasilinearization iterations\n",
                   r.response.converged() ? "converged" : "NOT CONVERGED", r.response.iterations());
  if (!r.response.converged()) s += "  " + r.response.message + "\n";
  s += fmt::format("  {:>4} {:>14} {:>14} {:>10}\n", "iter", "change", "func. evals", "seconds");
  for (const auto& it : r.response.history)
    s += fmt::format("  {:>4} {:>14.3e} {:>14} {:>10.3f}{}\n", it.iteration, it.response_change,
                     it.function_evaluations, it.seconds,
                     it.plain_start ? "  plain-table start" : "");
  if (!r.tip.psi_deg.empty()) {
    double tmin = 1e300, tmax = -1e300;
    for (double t : r.tip.torsion_deg) {
      tmin = std::min(tmin, t);
      tmax = std::max(tmax, t);
    }
    s += fmt::format("  tip torsion between {} and {} deg{}\n", Cell(tmin, 0, 4), Cell(tmax, 0, 4),
                     r.response.converged() ? "" : fmt::format(" ({})", kNotAResult));
  }
  s += fmt::format(
      "\nFloquet characteristic exponents (per rev; stable if real part < 0, neutral within "
      "1e-6;\nbranch: share of the dominant harmonic of the periodic eigenvector, 1 with "
      "constant coefficients){}\n",
      r.response.converged() ? "" : fmt::format(" ({})", kNotAResult));
  s += fmt::format("  {:<10} {:>12} {:>12} {:>7}\n", "mode", "real", "imag", "branch");
  auto line = [](std::string l) {
    while (!l.empty() && l.back() == ' ') l.pop_back();
    return l + "\n";
  };
  auto verdict = [&](double zeta) {
    // Within the exponents' accuracy of 0 (a blade in vacuum, an undamped mode), the
    // sign is round-off: neither stable nor unstable.
    if (!r.response.converged()) return "-";
    if (std::abs(zeta) <= FloquetExponent::kTrustedZetaError) return "neutral";
    return zeta < 0 ? "stable" : "UNSTABLE";
  };
  for (const auto& m : r.modes) {
    s += line(fmt::format("  {:<10} {} {} {:>7.2f}  {:<9} {}", m.label.empty() ? "?" : m.label,
                          Cell(m.zeta, 12, 5), Cell(m.omega, 12, 5), m.branch_confidence,
                          verdict(m.zeta),
                          (Trusted(m, r.response.floquet.exponents)
                               ? ""
                               : "(not trusted: below the round-off of Phi(2 pi)) ") +
                              (m.ambiguous ? "(ambiguous: " + m.note + ")" : m.note)));
    if (m.locked)
      s +=
          fmt::format("  {:<10} {} {} {:>7}  {:<9} second real multiplier\n", "",
                      Cell(m.locked_zeta, 12, 5), Cell(m.omega, 12, 5), "", verdict(m.locked_zeta));
  }
  if (std::isfinite(r.trace.sum_exponents))
    s += fmt::format("  trace check: sum of the exponents {:.6f}, mean of tr B {:.6f}\n",
                     r.trace.sum_exponents, r.trace.mean_trace);
  s += HubLoadsTable(r);
  return s;
}

void WriteAnalysisCsv(const std::string& dir, const AnalysisResult& r) {
  CsvTable tip({"psi_deg", "flap", "lag", "torsion_deg"});
  for (size_t i = 0; i < r.tip.psi_deg.size(); ++i)
    tip.AddRow({r.tip.psi_deg[i], r.tip.flap[i], r.tip.lag[i], r.tip.torsion_deg[i]});
  WriteCsv(std::filesystem::path(dir) / "tip_response.csv", tip);
  // One row per exponent: a locked pair gives two rows with its label.
  CsvTable ex({"mode", "real", "imag", "participation", "ambiguous"});
  for (const auto& m : r.modes) {
    ex.AddRow({m.label, m.zeta, m.omega, m.participation, std::int64_t{m.ambiguous ? 1 : 0}});
    if (m.locked)
      ex.AddRow(
          {m.label, m.locked_zeta, m.omega, m.participation, std::int64_t{m.ambiguous ? 1 : 0}});
  }
  WriteCsv(std::filesystem::path(dir) / "exponents.csv", ex);
}

}  // namespace rotoraero
