#include "io/modes_report.h"

#include <fmt/format.h>
#include <algorithm>

namespace rotoraero {

namespace {

std::vector<double> ShapeStations(const Mesh& mesh) {
  std::vector<double> x;
  const auto& n = mesh.node_x();
  for (size_t i = 0; i + 1 < n.size(); ++i) {
    x.push_back(n[i]);
    x.push_back(0.5 * (n[i] + n[i + 1]));
  }
  x.push_back(n.back());
  return x;
}

}  // namespace

nlohmann::json ModesJson(const std::string& case_name, const Structure& s, const ModeSet& set,
                         const ModesReportOptions& o) {
  nlohmann::json j;
  j["case"] = case_name;
  j["collective_deg"] = o.collective_deg;
  j["uncoupled"] = o.uncoupled;
  j["elements"] = s.mesh.num_elements();
  j["stiffness"] = {{"EI_flap", s.targets.blade.EI_flap.f()},
                    {"EI_lag", s.targets.blade.EI_lag.f()},
                    {"GJ", s.targets.blade.GJ.f()},
                    {"x", s.targets.blade.GJ.x()}};
  const auto xs = ShapeStations(s.mesh);
  nlohmann::json modes = nlohmann::json::array();
  const int n = std::min<int>(o.count, static_cast<int>(set.modes.size()));
  for (int i = 0; i < n; ++i) {
    const Mode& m = set.modes[i];
    std::vector<double> w, v, phi;
    for (double x : xs) {
      w.push_back(s.mesh.FieldRow(kW, x).dot(m.shape));
      v.push_back(s.mesh.FieldRow(kV, x).dot(m.shape));
      phi.push_back(s.mesh.FieldRow(kPhi, x).dot(m.shape));
    }
    modes.push_back(
        {{"index", i + 1},
         {"label", m.label},
         {"type", m.type},
         {"frequency", m.frequency},
         {"energy",
          {{"flap", m.energy_flap}, {"lag", m.energy_lag}, {"torsion", m.energy_torsion}}},
         {"shape", {{"x", xs}, {"flap", w}, {"lag", v}, {"torsion_rad", phi}}}});
  }
  j["modes"] = modes;
  return j;
}

std::string ModesTable(const std::string& case_name, const Structure& s, const ModeSet& set,
                       const ModesReportOptions& o) {
  std::string out = fmt::format(
      "Rotating {} modes of '{}' at {:.3f} deg root pitch, {} elements\n\n",
      o.uncoupled ? "uncoupled" : "coupled", case_name, o.collective_deg, s.mesh.num_elements());
  out += fmt::format("{:>4}  {:<10} {:>12}   {:>7} {:>7} {:>7}\n", "#", "mode", "freq (/rev)",
                     "flap", "lag", "torsion");
  const int n = std::min<int>(o.count, static_cast<int>(set.modes.size()));
  for (int i = 0; i < n; ++i) {
    const Mode& m = set.modes[i];
    out += fmt::format("{:>4}  {:<10} {:>12.5f}   {:>7.3f} {:>7.3f} {:>7.3f}\n", i + 1, m.label,
                       m.frequency, m.energy_flap, m.energy_lag, m.energy_torsion);
  }
  out += "\nEnergy columns: fraction of the mode's strain energy in flap, lag and torsion.\n";
  return out;
}

}  // namespace rotoraero
