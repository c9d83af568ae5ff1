#include "solve/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "core/constants.h"
#include "core/error.h"
#include "fem/modes.h"
#include "model/rigid_flap.h"

namespace rotoraero {

namespace {

// Runs `f` in phase `p`.
template <class F>
auto InPhase(Phase p, F&& f) {
  PhaseScope scope(p);
  return f();
}

// The first uncoupled rotating flap frequency of the case's blade at zero pitch.
double FlapFrequency(const Structure& s) {
  ModeSet un = ComputeModes(s.mesh, {.uncoupled = true, .theta = 0.0});
  return ModesOfType(un, "flap", 1).at(0).frequency;
}

// Records the trim and, if it converged, the operating point it gives; false (with the
// failure set) otherwise.
bool TakeTrim(TrimResult trim, double mu, AnalysisResult* r) {
  r->mu = mu;
  r->trim = std::move(trim);
  if (!r->trim.converged) {
    r->failure = "trim: " + r->trim.message;
    return false;
  }
  r->point = {.theta0 = r->trim.theta0, .theta1c = r->trim.theta1c,
              .theta1s = r->trim.theta1s, .mu = mu, .lambda = r->trim.lambda};
  return true;
}

// `m` is the second real multiplier of the mode `keeper` (a pair locked at j/2 per rev).
void JoinLockedPair(const IdentifiedMode& keeper, IdentifiedMode* m) {
  m->label = keeper.label;
  m->type = keeper.type;
  m->reference = keeper.reference;
  m->participation = m->participations(m->reference);
  m->omega = keeper.omega;
  m->ambiguous = true;
  m->note = "real multiplier pair of " + keeper.label + " (frequency locked at " +
            fmt::format("{:g}", keeper.omega) + "/rev)";
}

// Tracking matches eigenvectors one by one, so the two real multipliers of a pair locked
// at j/2 per rev can take two labels, leaving a complex mode unlabelled. The pair is one
// mode: it keeps the label whose previous real part is nearest the pair's mean (the
// trace, 2 zeta, is continuous through the lock), and the complex mode takes the other.
void ResolveLockedPairs(const std::vector<IdentifiedMode>& previous,
                        std::vector<IdentifiedMode>* modes) {
  auto previous_zeta = [&](const std::string& label) {
    double sum = 0.0;
    int n = 0;
    for (const IdentifiedMode& p : previous)
      if (p.label == label) {
        sum += p.zeta;
        ++n;
      }
    return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
  };
  auto previous_omega = [&](const std::string& label) {
    for (const IdentifiedMode& p : previous)
      if (p.label == label) return p.omega;
    return std::numeric_limits<double>::quiet_NaN();
  };
  for (size_t a = 0; a < modes->size(); ++a)
    for (size_t b = a + 1; b < modes->size(); ++b) {
      IdentifiedMode& ma = (*modes)[a];
      IdentifiedMode& mb = (*modes)[b];
      if (!ma.is_real || !mb.is_real || ma.label.empty() || mb.label.empty() ||
          ma.label == mb.label || std::abs(ma.omega_principal - mb.omega_principal) > 1e-12)
        continue;
      auto free = std::find_if(modes->begin(), modes->end(), [](const IdentifiedMode& m) {
        return m.label.empty() && !m.is_real;
      });
      const double za = previous_zeta(ma.label), zb = previous_zeta(mb.label);
      if (free == modes->end() || !std::isfinite(za) || !std::isfinite(zb)) continue;
      const double mean = 0.5 * (ma.zeta + mb.zeta);
      IdentifiedMode& keeper = std::abs(za - mean) <= std::abs(zb - mean) ? ma : mb;
      IdentifiedMode& other = &keeper == &ma ? mb : ma;
      // The complex mode takes the other label, on the branch nearest its previous frequency.
      IdentifiedMode& c = *free;
      c.label = other.label;
      c.type = other.type;
      c.reference = other.reference;
      c.participation = c.participations(c.reference);
      const double target = previous_omega(other.label);
      double best = c.omega;
      for (int j = static_cast<int>(std::floor(target)) - 1; j <= std::ceil(target) + 1; ++j)
        for (double w : {j + c.omega_principal, j - c.omega_principal})
          if (w >= 0 && std::abs(w - target) < std::abs(best - target)) best = w;
      c.omega = best;
      c.ambiguous = true;
      c.note = "takes '" + other.label + "' from the real pair of '" + keeper.label + "'";
      JoinLockedPair(keeper, &other);
    }
}

}  // namespace

std::vector<IdentifiedMode> LabelModes(const std::vector<FloquetExponent>& exponents,
                                       const ModeReference& reference,
                                       const std::vector<IdentifiedMode>* previous) {
  // Displacement content only: in mass-normalized modal coordinates |a_r|^2 is the
  // share of kinetic energy at the mode's own frequency; dividing velocities by the
  // reference frequencies would inflate low-frequency references (docs/theory.md).
  ModeIdentificationOptions mo;
  mo.use_velocity = false;
  std::vector<IdentifiedMode> modes = previous && !previous->empty()
                                          ? TrackModes(*previous, exponents, reference, mo)
                                          : IdentifyModes(exponents, reference, mo);
  if (previous && !previous->empty()) ResolveLockedPairs(*previous, &modes);
  // A complex pair whose frequency locks onto j/2 per rev splits into two real
  // multipliers; both belong to the same mode, so the second takes the first's label.
  for (IdentifiedMode& m : modes) {
    if (!m.label.empty() || !m.is_real) continue;
    for (const IdentifiedMode& other : modes)
      if (&other != &m && other.is_real && !other.label.empty() &&
          std::abs(other.omega_principal - m.omega_principal) < 1e-12) {
        JoinLockedPair(other, &m);
        break;
      }
  }
  return modes;
}

TrimResult TrimCase(const Case& c, const Structure& s, double mu) {
  if (c.rotor.lock_number <= 0.0)
    throw InputError(c.source, "rotor.lock_number",
                     "trim needs air: the Lock number must be > 0, got 0");
  RigidBladeRotor rotor = RigidBladeRotorFromCase(c.rotor, FlapFrequency(s));
  rotor.precone = c.blade.precone_deg * kDegToRad;
  return TrimRigidBlade(rotor, mu, c.trim);
}

namespace {

void AnalyzeElastic(const Case& c, const Structure& s, double mu,
                    const AnalysisOptions& options, AnalysisResult* out) {
  AnalysisResult& r = *out;
  if (!TakeTrim(InPhase(Phase::kTrim, [&] { return TrimCase(c, s, mu); }), mu, &r)) return;

  // Modes at the trimmed collective (Celi & Friedmann), then the blade system.
  auto system = InPhase(Phase::kModes, [&] {
    return MakeBladeSystem(c, s, r.point, SystemOptionsFrom(c.solution), &r.basis_modes);
  });
  r.response = InPhase(Phase::kSolver, [&] {
    return SolvePeriodicResponse(*system, QuasilinearizationOptionsFrom(c.solution));
  });
  if (!r.response.converged) r.failure = "quasilinearization: " + r.response.message;

  r.reference = system->Modes();
  if (!r.response.exponents().empty())
    r.modes = LabelModes(r.response.exponents(), r.reference, options.previous);

  // Tip response.
  const Mesh& mesh = s.mesh;
  const double tip = mesh.length();
  Eigen::RowVectorXd rw = mesh.FieldRow(kW, tip) * system->basis();
  Eigen::RowVectorXd rv = mesh.FieldRow(kV, tip) * system->basis();
  Eigen::RowVectorXd rp = mesh.FieldRow(kPhi, tip) * system->basis();
  const int n = system->num_coordinates();
  if (!r.response.response.empty()) {
    for (int i = 0; i < options.tip_points; ++i) {
      double psi = 2 * kPi * i / (options.tip_points - 1);
      Eigen::VectorXd y = r.response.q(psi).head(n);
      r.tip.psi_deg.push_back(psi * kRadToDeg);
      r.tip.flap.push_back(rw.dot(y));
      r.tip.lag.push_back(rv.dot(y));
      r.tip.torsion_deg.push_back(rp.dot(y) * kRadToDeg);
    }
  }
}

void AnalyzeRigid(const Case& c, double mu, AnalysisResult* out) {
  AnalysisResult& r = *out;
  RotorProperties rotor = c.rotor;
  rotor.lock_number = c.model.lock_number;
  TrimResult trim = InPhase(Phase::kTrim, [&] {
    return TrimRigidBlade(RigidBladeRotorFromCase(rotor, c.model.flap_frequency), mu, c.trim);
  });
  if (!TakeTrim(std::move(trim), mu, &r)) return;
  Case at = c;
  at.flight.mu = mu;
  RigidFlap system(at, {.theta0 = r.trim.theta0, .theta1c = r.trim.theta1c,
                        .theta1s = r.trim.theta1s, .twist = 0.0, .inflow = r.trim.lambda});
  r.response = InPhase(Phase::kSolver, [&] {
    return SolvePeriodicResponse(system, QuasilinearizationOptionsFrom(c.solution));
  });
  if (!r.response.converged) r.failure = "quasilinearization: " + r.response.message;
  r.reference = system.Modes();
  if (!r.response.exponents().empty())
    r.modes = IdentifyModes(r.response.exponents(), r.reference);
  if (!r.response.response.empty()) {
    for (int i = 0; i < 73; ++i) {
      double psi = 2 * kPi * i / 72;
      r.tip.psi_deg.push_back(psi * kRadToDeg);
      r.tip.flap.push_back(r.response.q(psi)(0));
      r.tip.lag.push_back(0.0);
      r.tip.torsion_deg.push_back(0.0);
    }
  }
}

}  // namespace

AnalysisResult Analyze(const Case& c, const Structure& s, double mu,
                       const AnalysisOptions& options) {
  AnalysisResult r;
  PhaseProfiler profiler;
  AnalyzeElastic(c, s, mu, options, &r);
  r.times = profiler.times();
  return r;
}

AnalysisResult AnalyzeRigidFlap(const Case& c, double mu) {
  if (c.model.lock_number <= 0.0)
    throw InputError(c.source, "model.lock_number",
                     "trim needs air: the Lock number must be > 0, got 0");
  AnalysisResult r;
  PhaseProfiler profiler;
  AnalyzeRigid(c, mu, &r);
  r.times = profiler.times();
  return r;
}

}  // namespace rotoraero
