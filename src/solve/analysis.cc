#include "solve/analysis.h"

#include "core/constants.h"
#include "core/error.h"
#include "fem/modes.h"
#include "model/rigid_flap.h"
#include "solve/mode_continuation.h"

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

}  // namespace

std::vector<IdentifiedMode> LabelModes(const QuasilinearizationReport& response,
                                       const ModeReference& reference) {
  return LabelByContinuation(response.exponents(), response.linearization, reference);
}

TraceCheck CheckTrace(const QuasilinearizationReport& response) {
  TraceCheck t;
  const int n = static_cast<int>(response.exponents().size());
  if (n == 0 || response.linearization.dimension() != n * n) return t;
  t.sum_exponents = 0.0;
  for (const FloquetExponent& e : response.exponents()) t.sum_exponents += e.zeta;
  // Liouville: ln det Phi(2 pi) = int_0^2pi tr B dpsi, so sum eta = mean of tr B (per rev);
  // the mean of the samples is that of the trigonometric interpolant.
  const Eigen::MatrixXd& samples = response.linearization.sample_matrix();
  double trace = 0.0;
  for (int j = 0; j < samples.cols(); ++j)
    for (int i = 0; i < n; ++i) trace += samples(i * n + i, j);
  t.mean_trace = trace / samples.cols();
  return t;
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
  if (!r.response.exponents().empty()) {
    r.modes = InPhase(Phase::kSolver, [&] { return LabelModes(r.response, r.reference); });
    r.trace = CheckTrace(r.response);
  }
  if (r.response.converged) {
    r.hub_loads = ElasticBladeHubLoads(*system, r.response, c.rotor.blades);
  } else {
    r.hub_loads.note = "the periodic response did not converge";
  }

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
  if (!r.response.exponents().empty()) {
    r.modes = LabelModes(r.response, r.reference);
    r.trace = CheckTrace(r.response);
  }
  if (r.response.converged) {
    r.hub_loads = RigidFlapHubLoads(system, c.rotor, r.response);
  } else {
    r.hub_loads.note = "the periodic response did not converge";
  }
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
