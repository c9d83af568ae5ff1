#include "study/case_check.h"

#include <cmath>

#include <fmt/format.h>

#include "core/constants.h"
#include "core/error.h"
#include "fem/modes.h"
#include "io/case_schema.h"
#include "model/blade_system.h"

namespace rotoraero {

namespace {

// The highest frequency (per rev) of the analysis basis at zero pitch: the last chosen
// mode in modal coordinates, the mesh's highest in nodal ones.
double HighestBasisFrequency(const Case& c, const Structure& s) {
  if (c.solution.coordinates == Coordinates::kNodal) {
    ModeSet all = ComputeModes(s.mesh, {.uncoupled = false, .theta = 0.0});
    return all.modes.back().frequency;
  }
  return ChooseBasis(s, BasisOptionsFrom(c.solution), 0.0).chosen.back().frequency;
}

// Classic RK4 is stable on the imaginary axis for |lambda h| <= 2 sqrt(2) (Hairer &
// Wanner, Solving ODEs II, Sec. IV.2): the basis's highest frequency omega (per rev)
// needs rk4_steps >= 2 pi omega / 2.83 per period.
constexpr double kRk4ImaginaryLimit = 2.8284271247461903;

// Numerical damping (per rev) of RK4 on an undamped mode of frequency omega with step
// h: |R(i omega h)| = 1 - (omega h)^6 / 144 + O((omega h)^8) per step.
double Rk4Damping(double omega, double h) { return std::pow(omega * h, 6) / 144.0 / h; }

// Numerical damping of the highest basis mode above which the RK4 run is announced.
constexpr double kRk4DampingWarning = 1e-3;

// Elements (in nodal coordinates) or dense degrees of freedom beyond which an analysis
// takes minutes.
constexpr int kSlowNodalElements = 100;
constexpr int kSlowDofs = 1200;

}  // namespace

CaseCheck ModelCheck(CaseUse use, std::optional<Structure>* structure, std::string* warning) {
  return [use, structure, warning](const Case& c) {
    const bool rigid = c.model.type == ModelType::kRigidFlap;
    // Fixed controls need neither air nor a trimmable flap spring (docs/theory.md (A26)).
    const bool fixed = use == CaseUse::kAnalysis && c.trim.type == TrimType::kFixed;
    if (use != CaseUse::kModes && !fixed) {
      const char* key = rigid ? "model.lock_number" : "rotor.lock_number";
      const double gamma = rigid ? c.model.lock_number : c.rotor.lock_number;
      if (!(gamma > 0))
        throw InputError(
            "", key,
            "0 means no air: the modes command works without air, trim and "
            "analyze need a Lock number > 0 except analyze with trim.type = \"fixed\"");
      if (rigid && c.model.flap_frequency < 1.0)
        throw InputError("", "model.flap_frequency",
                         fmt::format("the rigid-flap trim needs a flap frequency >= 1 per rev "
                                     "(a blade with a flap spring), got {}",
                                     c.model.flap_frequency));
      if (rigid && use == CaseUse::kAnalysis && c.trim.type == TrimType::kCoupled &&
          !(c.model.flap_frequency > 1.0))
        throw InputError("", "model.flap_frequency",
                         fmt::format("trim.type = \"coupled\" trims hub moments and needs a flap "
                                     "spring: must be > 1 per rev, got {}",
                                     c.model.flap_frequency));
    }
    // The trim command is the rigid-blade propulsive trim; the trims of the analysed
    // blade exist only as part of an analysis (their residuals are its hub loads).
    if (use == CaseUse::kTrim && c.trim.type != TrimType::kPropulsive)
      throw InputError("", "trim.type",
                       "the trim command runs the rigid-blade propulsive trim only; the "
                       "\"coupled\", \"wind-tunnel\" and \"fixed\" trims are run by analyze");
    if (rigid) return;
    Structure s = BuildStructure(c);
    if (use != CaseUse::kModes && c.solution.integrator == Integrator::kRk4) {
      const double omega = HighestBasisFrequency(c, s);
      const double step = 2 * kPi / c.solution.rk4_steps;
      if (omega * step > kRk4ImaginaryLimit) {
        const double needed = std::ceil(2 * kPi * omega / kRk4ImaginaryLimit);
        throw InputError("", "solution.rk4_steps",
                         fmt::format("{} steps per period are beyond RK4's stability limit "
                                     "(|lambda h| <= 2.83) for the basis's highest frequency "
                                     "{:.4g}/rev; use at least {:.0f}",
                                     c.solution.rk4_steps, omega, needed));
      }
      if (warning && Rk4Damping(omega, step) > kRk4DampingWarning) {
        // Steps for a numerical damping of kRk4DampingWarning / 10.
        const double h = std::pow(14.4 * kRk4DampingWarning / std::pow(omega, 6), 0.2);
        *warning = fmt::format(
            "'solution.rk4_steps': {} steps per period damp the basis's highest mode "
            "({:.4g}/rev) by about {:.2g}/rev numerically, (omega h)^6 / (144 h); use at least "
            "{:.0f} steps for {:.0e}/rev",
            c.solution.rk4_steps, omega, Rk4Damping(omega, step), std::ceil(2 * kPi / h),
            kRk4DampingWarning / 10);
      }
    }
    if (structure) structure->emplace(std::move(s));
  };
}

CaseCheck ElasticModelCheck(CaseUse use, std::optional<Structure>* structure) {
  return [use, structure](const Case& k) {
    if (k.model.type != ModelType::kElasticBlade)
      throw InputError("", "model.type", "this command needs the elastic-blade model");
    ModelCheck(use, structure)(k);
  };
}

std::string SizeWarning(const Case& c, const Structure& s) {
  const int dofs = s.mesh.num_dofs();
  const int elements = static_cast<int>(c.blade.nodes.size()) - 1;
  const bool nodal = c.solution.coordinates == Coordinates::kNodal;
  if ((nodal && elements > kSlowNodalElements) || dofs > kSlowDofs)
    return fmt::format("{} elements, {} degrees of freedom{}: this may take minutes", elements,
                       dofs, nodal ? " in nodal coordinates" : "");
  return "";
}

void CheckAnalysisMu(const Case& c, double mu, const std::string& option) {
  // The range of flight.mu for the case's trim type (io/case_schema.h).
  const Range& range = *FindCaseKey("flight.mu")->RangeFor(c);
  if (!range.Contains(mu))
    throw InputError(
        fmt::format("{} {}: must be {} (up to 3 with trim.type = "
                    "\"fixed\": no trim exists beyond 1)",
                    option, mu, range.Text()));
}

}  // namespace rotoraero
