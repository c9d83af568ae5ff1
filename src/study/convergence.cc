#include "study/convergence.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.h"
#include "core/format.h"
#include "study/sweep_output.h"

namespace rotoraero {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
const char* const kLeastDamped = "least damped";

std::string BasisName(const BasisConvergence& b, int i) {
  const int n = static_cast<int>(b.axis.values[i]);
  return b.axis.key == "solution.modes" ? fmt::format("{} coupled", n)
                                        : fmt::format("{}/dof uncoupled", n);
}

// Largest |a - b| over the rows present in both bases i and j, and the row giving it.
std::pair<double, std::string> MaxDifference(const std::vector<ConvergenceRow>& rows, int i,
                                             int j) {
  double d = kNan;
  std::string worst;
  for (const ConvergenceRow& r : rows) {
    if (!r.judged) continue;
    const double x = std::abs(r.zeta[i] - r.zeta[j]);
    if (std::isfinite(x) && !(x <= d)) {
      d = x;
      worst = r.label;
    }
  }
  return {d, worst};
}

}  // namespace

SweepAxis ConvergenceBases(const Case& c) {
  if (c.solution.coordinates == Coordinates::kNodal)
    throw InputError(c.source, "solution.coordinates",
                     "--convergence grows a modal basis: it needs \"modal\" coordinates, got "
                     "\"nodal\"");
  // The mesh's limits (io/case_schema.h): 6 coupled modes, 2 per degree of freedom,
  // per element.
  const int elements = static_cast<int>(c.blade.nodes.size()) - 1;
  SweepAxis axis;
  int first, last;
  if (c.solution.basis == Basis::kCoupled) {
    axis.key = "solution.modes";
    first = std::min(6, c.solution.modes);
    last = std::min(std::max(12, c.solution.modes + 3), 6 * elements);
  } else {
    axis.key = "solution.modes_per_dof";
    first = std::min(2, c.solution.modes_per_dof);
    last = std::min(std::max(4, c.solution.modes_per_dof + 1), 2 * elements);
  }
  for (int n = first; n <= last; ++n) axis.values.push_back(n);
  return axis;
}

bool BasisConvergence::own_converged() const {
  const int last = static_cast<int>(axis.values.size()) - 1;
  return own >= 0 && own < last && std::isfinite(difference[own]) && difference[own] < tolerance;
}

bool BasisConvergence::last_step_converged() const {
  return !change.empty() && std::isfinite(change.back()) && change.back() < tolerance;
}

BasisConvergence RunBasisConvergence(
    const std::function<Case(const std::vector<std::string>&)>& load, const Case& c, double mu,
    double tolerance, int jobs) {
  BasisConvergence b;
  b.case_name = c.name;
  b.mu = mu;
  b.tolerance = tolerance;
  b.axis = ConvergenceBases(c);
  const int own_n = b.axis.key == "solution.modes" ? c.solution.modes : c.solution.modes_per_dof;
  for (size_t i = 0; i < b.axis.values.size(); ++i)
    if (b.axis.values[i] == own_n) b.own = static_cast<int>(i);
  SweepSpec spec{.mu = {mu}, .vary = {b.axis}};
  b.sweep = RunSweep(load, spec, {.jobs = jobs, .track = false});
  EvaluateBasisConvergence(&b);
  return b;
}

void EvaluateBasisConvergence(BasisConvergence* out) {
  BasisConvergence& b = *out;
  b.rows.clear();
  b.change.clear();
  b.difference.clear();
  b.worst.clear();
  b.converged_from = -1;
  const int n = static_cast<int>(b.sweep.points.size());
  std::vector<std::string> labels = {kLeastDamped};
  for (const std::string& l : SweepModeLabels(b.sweep)) labels.push_back(l);
  for (const std::string& label : labels) {
    ConvergenceRow row{label, std::vector<double>(n, kNan), std::vector<double>(n, kNan)};
    for (int i = 0; i < n; ++i) {
      const AnalysisResult& a = b.sweep.points[i].result;
      if (!a.ok()) continue;
      for (const IdentifiedMode& m : a.modes) {
        const bool match = label == kLeastDamped || m.label == label;
        if (match && !(m.zeta <= row.zeta[i])) {
          row.zeta[i] = m.zeta;
          row.omega[i] = m.omega;
        }
      }
    }
    // Judged: the modes of the smallest basis, which every basis has. The top modes of a
    // truncated basis are never converged (they lack the next mode they couple with), and
    // a mode that enters with a larger basis has no value to compare in the smaller ones.
    row.judged = label != kLeastDamped && std::isfinite(row.zeta[0]);
    b.rows.push_back(std::move(row));
  }
  for (int i = 0; i < n; ++i) {
    b.change.push_back(i == 0 ? kNan : MaxDifference(b.rows, i, i - 1).first);
    auto [d, worst] = MaxDifference(b.rows, i, n - 1);
    b.difference.push_back(i == n - 1 ? kNan : d);
    b.worst.push_back(i == n - 1 ? "" : worst);
  }
  for (int i = n - 2; i >= 0 && std::isfinite(b.difference[i]) && b.difference[i] < b.tolerance;
       --i)
    b.converged_from = i;
}

std::string ConvergenceTable(const BasisConvergence& b) {
  const int n = static_cast<int>(b.sweep.points.size());
  std::string s = fmt::format(
      "Basis convergence of '{}' at mu = {}: real part of the least damped exponent of each "
      "mode (per rev)\n\n  {:<14}",
      b.case_name, b.mu, "mode");
  for (int i = 0; i < n; ++i) s += fmt::format(" {:>10}", static_cast<int>(b.axis.values[i]));
  s += fmt::format("   ({})\n", b.axis.key);
  for (const ConvergenceRow& r : b.rows) {
    s += fmt::format("  {:<14}", r.label + (r.judged ? " *" : ""));
    for (double z : r.zeta) s += fmt::format(" {:>10}", Fixed(z, 5, true));
    s += "\n";
  }
  auto line = [&](const char* title, const std::vector<double>& v) {
    s += fmt::format("  {:<14}", title);
    for (double x : v) s += fmt::format(" {:>10}", Scientific(x, 1));
    s += "\n";
  };
  line("max change", b.change);
  line("max diff.", b.difference);
  s += fmt::format("  {:<14}", "seconds");
  for (const SweepPointResult& p : b.sweep.points) s += fmt::format(" {:>10.2f}", p.seconds);
  s += "\n\n";
  s += "  *: judged (the modes of the smallest basis); max change: largest change of their "
       "real parts from the\n  previous basis; max diff.: from the largest basis\n";
  for (const SweepPointResult& p : b.sweep.points)
    if (!p.result.ok())
      s += fmt::format("  {} failed: {}\n", BasisName(b, p.point.index), p.result.failure);
  const int last = n - 1;
  s += fmt::format("  tolerance {} per rev: ", b.tolerance);
  if (b.converged_from >= 0)
    s += fmt::format("every basis from {} on is within it of the largest ({})",
                     BasisName(b, b.converged_from), BasisName(b, last));
  else
    s += fmt::format("no basis smaller than the largest ({}) is within it", BasisName(b, last));
  s += fmt::format("; the last step changed the real parts by {} ({}).\n",
                   Scientific(b.change[last], 1),
                   b.last_step_converged() ? "converged" : "NOT converged");
  if (b.own >= 0 && b.own < last)
    s += fmt::format("  the case's basis ({}) differs from the largest by {} ({}): {}.\n",
                     BasisName(b, b.own), Scientific(b.difference[b.own], 1), b.worst[b.own],
                     b.own_converged() ? "converged" : "NOT converged");
  else if (b.own == last)
    s += fmt::format("  the case's basis ({}) is the largest tried: judge it by the last step.\n",
                     BasisName(b, b.own));
  return s;
}

nlohmann::json ConvergenceJson(const BasisConvergence& b) {
  nlohmann::json bases = nlohmann::json::array();
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  for (size_t i = 0; i < b.sweep.points.size(); ++i) {
    const SweepPointResult& p = b.sweep.points[i];
    nlohmann::json modes = nlohmann::json::array();
    for (const ConvergenceRow& r : b.rows)
      if (std::isfinite(r.zeta[i]))
        modes.push_back(
            {{"mode", r.label}, {"real", r.zeta[i]}, {"imag", r.omega[i]}, {"judged", r.judged}});
    bases.push_back({{b.axis.key, static_cast<int>(b.axis.values[i])},
                     {"ok", p.result.ok()},
                     {"failure", p.result.failure},
                     {"seconds", p.seconds},
                     {"change", num(b.change[i])},
                     {"difference", num(b.difference[i])},
                     {"worst", b.worst[i]},
                     {"exponents", modes}});
  }
  const int last = static_cast<int>(b.axis.values.size()) - 1;
  return {{"case", b.case_name},
          {"mu", b.mu},
          {"key", b.axis.key},
          {"tolerance", b.tolerance},
          {"bases", bases},
          {"converged_from", b.converged_from >= 0
                                 ? nlohmann::json(static_cast<int>(b.axis.values[b.converged_from]))
                                 : nlohmann::json()},
          {"last_step_converged", b.last_step_converged()},
          {"case_basis",
           b.own >= 0 ? nlohmann::json(static_cast<int>(b.axis.values[b.own])) : nlohmann::json()},
          {"case_basis_converged",
           b.own >= 0 && b.own < last ? nlohmann::json(b.own_converged()) : nlohmann::json()}};
}

}  // namespace rotoraero
