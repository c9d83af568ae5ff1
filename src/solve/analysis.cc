#include "solve/analysis.h"

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"

#include <algorithm>
#include <functional>
#include <limits>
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

// The periodic response of the analysed blade at trim unknowns x and its hub loads.
struct CoupledEvaluation {
  QuasilinearizationReport response;
  RotorHubLoads loads;
};
using CoupledSolve =
    std::function<CoupledEvaluation(const TrimVector& x, const PeriodicInterpolant* warm)>;

// Central-difference step of the coupled trim's Jacobian (rad, inflow ratio): its
// truncation error (h^2 ~ 1e-8, relative) and the response's convergence error over h
// (~1e-12 / 1e-4 in C_T) both far below the 1e-6 the loads are trimmed to.
constexpr double kCoupledStep = 1e-4;
// The response tolerance of the coupled trim's evaluations, at most (the hub loads must
// be repeatable well below the trim tolerance for the difference Jacobian).
constexpr double kCoupledResponseTolerance = 1e-8;

QuasilinearizationOptions CoupledResponseOptions(const SolutionOptions& s) {
  QuasilinearizationOptions o = QuasilinearizationOptionsFrom(s);
  o.tolerance = std::min(o.tolerance, kCoupledResponseTolerance);
  return o;
}

// The coupled trim (docs/theory.md, "Trim types", Eq. (A25)): the propulsive trim
// equations R1-R5 with the analysed blade's own mean hub loads (H1) in place of the
// rigid blade's, Newton with a central-difference Jacobian, from the rigid trim; every
// evaluation is a converged periodic response started from the previous one. An
// evaluation that does not converge gives a non-finite residual (the step is refused,
// or the trim fails with its history).
TrimResult CoupledTrim(const Case& c, double mu, const TrimResult& rigid,
                       const CoupledSolve& solve) {
  const PropulsiveTrimTarget target{mu, c.rotor.thrust_coefficient, c.rotor.flat_plate_area};
  PeriodicInterpolant warm;
  bool have_warm = false;
  HubLoadsFunction loads = [&](const TrimVector& x) {
    CoupledEvaluation e = solve(x, have_warm ? &warm : nullptr);
    if (!e.response.converged || !e.loads.available) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return HubLoads{nan, nan, nan, nan};
    }
    warm = e.response.response;
    have_warm = true;
    return HubLoads{.thrust = e.loads.mean.CT, .h_force = e.loads.mean.CH,
                    .pitch_moment = e.loads.mean.CMy, .roll_moment = e.loads.mean.CMx};
  };
  TrimResult t = TrimPropulsive(target, loads, rigid.x(), c.trim, kCoupledStep);
  t.message = "coupled " + t.message;
  return t;
}

void AnalyzeElastic(const Case& c, const Structure& s, double mu,
                    const AnalysisOptions& options, AnalysisResult* out) {
  AnalysisResult& r = *out;
  if (!TakeTrim(InPhase(Phase::kTrim, [&] { return TrimCase(c, s, mu); }), mu, &r)) return;

  // Modes at the trimmed collective (Celi & Friedmann), then the blade system.
  auto system = InPhase(Phase::kModes, [&] {
    return MakeBladeSystem(c, s, r.point, SystemOptionsFrom(c.solution), &r.basis_modes);
  });
  if (c.trim.type == TrimType::kCoupled) {
    // The basis stays that of the rigid trim's collective: the trimmed loads are those
    // of the response reported.
    const QuasilinearizationOptions qo = CoupledResponseOptions(c.solution);
    const CoupledSolve solve = [&](const TrimVector& x, const PeriodicInterpolant* warm) {
      system->set_operating_point({.theta0 = x(kTrimTheta0), .theta1c = x(kTrimTheta1c),
                                   .theta1s = x(kTrimTheta1s), .mu = mu,
                                   .lambda = x(kTrimLambda)});
      CoupledEvaluation e;
      e.response = SolvePeriodicResponse(*system, qo, warm);
      if (e.response.converged)
        e.loads = ElasticBladeHubLoads(*system, e.response, c.rotor.blades);
      return e;
    };
    TrimResult coupled = InPhase(Phase::kTrim, [&] { return CoupledTrim(c, mu, r.trim, solve); });
    r.rigid_trim = r.trim;
    if (!TakeTrim(std::move(coupled), mu, &r)) return;
    system->set_operating_point(r.point);
    r.response = InPhase(Phase::kSolver, [&] { return solve(r.trim.x(), nullptr).response; });
  } else {
    r.response = InPhase(Phase::kSolver, [&] {
      return SolvePeriodicResponse(*system, QuasilinearizationOptionsFrom(c.solution));
    });
  }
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
  if (c.trim.type == TrimType::kCoupled) {
    const QuasilinearizationOptions qo = CoupledResponseOptions(c.solution);
    const CoupledSolve solve = [&](const TrimVector& x, const PeriodicInterpolant* warm) {
      RigidFlap sys(at, {.theta0 = x(kTrimTheta0), .theta1c = x(kTrimTheta1c),
                         .theta1s = x(kTrimTheta1s), .twist = 0.0, .inflow = x(kTrimLambda)});
      CoupledEvaluation e;
      e.response = SolvePeriodicResponse(sys, qo, warm);
      if (e.response.converged) e.loads = RigidFlapHubLoads(sys, c.rotor, e.response);
      return e;
    };
    TrimResult coupled = InPhase(Phase::kTrim, [&] { return CoupledTrim(c, mu, r.trim, solve); });
    r.rigid_trim = r.trim;
    if (!TakeTrim(std::move(coupled), mu, &r)) return;
  }
  RigidFlap system(at, {.theta0 = r.trim.theta0, .theta1c = r.trim.theta1c,
                        .theta1s = r.trim.theta1s, .twist = 0.0, .inflow = r.trim.lambda});
  const QuasilinearizationOptions qo = c.trim.type == TrimType::kCoupled
                                           ? CoupledResponseOptions(c.solution)
                                           : QuasilinearizationOptionsFrom(c.solution);
  r.response = InPhase(Phase::kSolver, [&] { return SolvePeriodicResponse(system, qo); });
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
  if (c.trim.type == TrimType::kCoupled && !(c.model.flap_frequency > 1.0))
    throw InputError(c.source, "model.flap_frequency",
                     "trim.type = \"coupled\" trims hub moments and needs a flap spring: must be "
                     "> 1 per rev, got " + Num(c.model.flap_frequency));
  AnalysisResult r;
  PhaseProfiler profiler;
  AnalyzeRigid(c, mu, &r);
  r.times = profiler.times();
  return r;
}

}  // namespace rotoraero
