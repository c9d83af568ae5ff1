// rotoraero as a C++ library: the textbook rigid flapping blade and the paper's stiff
// in-plane elastic blade, each trimmed and analysed (periodic response, Floquet
// exponents) through the public API, printing the trim and the least damped exponent.
//
//   analyze_example [CASES_DIR]     (default: the installed share/rotoraero/cases)
//
// Exit status 0 if both analyses converge and the rigid blade's hover exponents are the
// closed-form ones; 1 otherwise; 2 for a case file that cannot be read.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include <rotoraero/analysis/analysis.h>
#include <rotoraero/core/constants.h>
#include <rotoraero/core/error.h>
#include <rotoraero/fem/structure.h>
#include <rotoraero/io/case_reader.h>

namespace {

namespace ra = rotoraero;

// The exponent with the largest real part (per rev).
const ra::IdentifiedMode* LeastDamped(const ra::AnalysisResult& r) {
  auto it = std::max_element(r.modes.begin(), r.modes.end(),
                             [](const auto& a, const auto& b) { return a.zeta < b.zeta; });
  return it == r.modes.end() ? nullptr : &*it;
}

// Prints the trim and the least damped exponent; false if the analysis failed.
bool Print(const char* what, const ra::AnalysisResult& r) {
  if (!r.ok()) {
    std::fprintf(stderr, "%s, mu = %.2f: analysis failed: %s\n", what, r.mu, r.failure.c_str());
    return false;
  }
  const ra::TrimResult& t = r.trim;
  std::printf("%s, mu = %.2f\n", what, r.mu);
  std::printf(
      "  trim: theta0 %.4f deg, theta1c %.4f deg, theta1s %.4f deg, alpha_R %.4f deg, "
      "lambda %.5f (%d Newton steps)\n",
      t.theta0 * ra::kRadToDeg, t.theta1c * ra::kRadToDeg, t.theta1s * ra::kRadToDeg,
      t.alpha_R * ra::kRadToDeg, t.lambda, t.iterations);
  const ra::IdentifiedMode* m = LeastDamped(r);
  if (m == nullptr) {
    std::fprintf(stderr, "%s: no exponents\n", what);
    return false;
  }
  std::printf("  least damped exponent: %s %.6f %+.6fi per rev (%zu modes)\n", m->label.c_str(),
              m->zeta, m->omega, r.modes.size());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cases = argc > 1 ? argv[1] : ROTORAERO_CASES_DIR;
  try {
    bool ok = true;

    // Rigid flapping blade (cases/rigid-flap.toml: gamma = 5.5, p = 1.125/rev). In hover
    // beta'' + (gamma/8) beta' + p^2 beta = 0, so the exponents are
    // -gamma/16 +- i sqrt(p^2 - (gamma/16)^2).
    const ra::Case flap = ra::LoadCase(cases + "/rigid-flap.toml");
    const ra::AnalysisResult hover = ra::AnalyzeRigidFlap(flap, 0.0);
    ok = Print("rigid flap", hover) && ok;
    if (const ra::IdentifiedMode* m = LeastDamped(hover)) {
      const double gamma = flap.model.lock_number, p = flap.model.flap_frequency;
      const double zeta = -gamma / 16.0, omega = std::sqrt(p * p - zeta * zeta);
      // Either exponent of the conjugate pair: compare |omega|.
      const bool exact =
          std::abs(m->zeta - zeta) < 1e-6 && std::abs(std::abs(m->omega) - omega) < 1e-6;
      std::printf("  closed form: %.6f %+.6fi: %s\n", zeta, omega, exact ? "agrees" : "DIFFERS");
      ok = exact && ok;
    } else {
      std::printf("  closed form: no exponent to compare\n");
      ok = false;
    }
    ok = Print("rigid flap", ra::AnalyzeRigidFlap(flap, 0.3)) && ok;

    // The elastic stiff in-plane blade (Celi & Friedmann 1988) with the paper's six
    // coupled modes, a case file overridden as with the CLI's --set.
    const ra::Case blade = ra::LoadCase(cases + "/stiff-inplane.toml", {"solution.modes=6"});
    const ra::Structure structure = ra::BuildStructure(blade);
    const ra::AnalysisResult elastic = ra::Analyze(blade, structure, 0.3);
    ok = Print("elastic blade (stiff in-plane)", elastic) && ok;
    if (elastic.ok()) {
      // Liouville: the exponents sum to the mean of tr B of the linearization.
      const ra::TraceCheck& tc = elastic.trace;
      const bool liouville = std::abs(tc.sum_exponents - tc.mean_trace) <
                             1e-4 * std::max(1.0, std::abs(tc.mean_trace));
      std::printf("  sum of the exponents %.6f, mean of tr B %.6f: %s\n", tc.sum_exponents,
                  tc.mean_trace, liouville ? "agree" : "DIFFER");
      ok = liouville && ok;
    }
    return ok ? 0 : 1;
  } catch (const ra::InputError& e) {
    std::fprintf(stderr, "analyze_example: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "analyze_example: %s\n", e.what());
    return 1;
  }
}
