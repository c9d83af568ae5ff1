#include "analysis/analysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <tuple>

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "fem/modes.h"
#include "model/dynamic_inflow.h"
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

// Records the trim and, if it converged, the operating point it gives; false (with the
// failure set) otherwise.
bool TakeTrim(TrimResult trim, double mu, const InflowOptions& inflow, AnalysisResult* r) {
  r->mu = mu;
  r->trim = std::move(trim);
  if (!r->trim.converged()) {
    r->failure = r->trim.message;  // names the trim ("trim did not converge in ...")
    return false;
  }
  r->point = OperatingPointOf(r->trim.x(), mu, inflow);
  return true;
}

// First harmonics (cos, sin) of a periodic function sampled at 64 azimuths.
template <class F>
std::pair<double, double> FirstHarmonics(F&& f) {
  constexpr int m = 64;
  double c = 0.0, s = 0.0;
  for (int k = 0; k < m; ++k) {
    const double psi = 2 * kPi * k / m, v = f(psi);
    c += 2.0 / m * v * std::cos(psi);
    s += 2.0 / m * v * std::sin(psi);
  }
  return {c, s};
}

// The periodic response of a quasilinearization report, for the hub loads.
PeriodicResponse ResponseOf(const QuasilinearizationReport& r) {
  if (r.response.empty()) return {};
  return {[&r](double psi) { return r.q(psi); }, [&r](double psi) { return r.qdot(psi); },
          [&r](const std::vector<double>& psi, Eigen::MatrixXd* q) {
            r.response.EvaluateAt(psi, q, nullptr);
          }};
}

// Fills the trim's loads with the analysed model's own (types other than propulsive).
void TrimLoadsFromResponse(AnalysisResult* r) {
  if (!r->hub_loads.available) return;
  r->trim.hub = MeanLoads(r->hub_loads);
  r->trim.weight_coefficient = r->trim.hub.thrust * std::cos(r->trim.alpha_R) -
                               r->trim.hub.h_force * std::sin(r->trim.alpha_R);
}

// The mode reference of the dynamic-inflow state [y, y', d]: the blade's, its
// continuation start extended by the inflow block -M^-1 L^-1 (no labels: the three
// inflow exponents are left unlabelled). No start: labelled by participation.
ModeReference InflowModeReference(const ModeReference& blade, int n,
                                  const DynamicInflowParameters& p) {
  ModeReference r = blade;
  const Eigen::MatrixXd a0 = ContinuationStart(blade, 2 * n);
  if (a0.size() == 0) return r;
  r.start = Eigen::MatrixXd::Zero(2 * n + 3, 2 * n + 3);
  r.start.topLeftCorner(2 * n, 2 * n) = a0;
  r.start.bottomRightCorner(3, 3) = -p.apparent_mass.inverse() * p.static_gain.inverse();
  return r;
}

void AnalyzeElastic(const Case& c, const Structure& s, double mu, const AnalysisOptions& options,
                    AnalysisResult* out) {
  AnalysisResult& r = *out;
  r.mu = mu;
  r.trim_type = c.trim.type;
  const bool air = c.rotor.lock_number > 0.0;
  TrimVector start;
  if (c.trim.type != TrimType::kFixed) {
    TrimResult rigid = InPhase(Phase::kTrim, [&] { return TrimCase(c, s, mu); });
    if (c.trim.type == TrimType::kPropulsive) {
      if (!TakeTrim(std::move(rigid), mu, c.inflow, &r)) return;
      start = r.trim.x();
    } else {
      start = ResponseTrimStart(c, mu, &rigid, rigid.x());
      r.rigid_trim = std::move(rigid);
    }
  } else {
    start = ResponseTrimStart(c, mu, nullptr, TrimVector::Zero());
  }

  // Modes at the (starting) collective (Celi & Friedmann), then the blade system. A
  // response trim keeps this basis, so that the reported response is the one trimmed.
  auto system = InPhase(Phase::kModes, [&] {
    return MakeBladeSystem(c, s, OperatingPointOf(start, mu, c.inflow),
                           SystemOptionsFrom(c.solution), &r.basis_modes);
  });
  const Mesh& mesh = s.mesh;
  const double tip = mesh.length();
  const int n = system->num_coordinates();
  const Eigen::RowVectorXd rw = mesh.FieldRow(kW, tip) * system->basis();
  PeriodicInterpolant trimmed;  // a response trim's last response, at the trim
  if (c.trim.type != TrimType::kPropulsive) {
    const QuasilinearizationOptions qo = CoupledResponseOptions(c.solution);
    const CoupledSolve solve = [&](const TrimVector& x, const PeriodicInterpolant* warm) {
      system->set_operating_point(OperatingPointOf(x, mu, c.inflow));
      CoupledEvaluation e;
      e.response = SolvePeriodicResponse(*system, qo, warm);
      if (e.response.converged()) {
        e.loads = ElasticBladeHubLoads(*system, ResponseOf(e.response), c.rotor.blades);
        std::tie(e.flap1c, e.flap1s) =
            FirstHarmonics([&](double psi) { return rw.dot(e.response.q(psi).head(n)); });
      }
      return e;
    };
    TrimResult t =
        InPhase(Phase::kTrim, [&] { return ResponseTrim(c, mu, start, solve, air, &trimmed); });
    if (!TakeTrim(std::move(t), mu, c.inflow, &r)) return;
  }
  // The reported response and exponents: the case's own solution options, as any
  // analysis; after a response trim from its last response (docs/theory.md, "Trim types").
  system->set_operating_point(r.point);
  r.response = InPhase(Phase::kSolver, [&] {
    return SolvePeriodicResponse(*system, QuasilinearizationOptionsFrom(c.solution), &trimmed);
  });
  if (!r.response.converged()) r.failure = "quasilinearization: " + r.response.message;

  r.reference = system->Modes();
  if (r.response.converged()) {
    r.hub_loads = ElasticBladeHubLoads(*system, ResponseOf(r.response), c.rotor.blades);
  } else {
    r.hub_loads.note = "the periodic response did not converge";
  }
  std::unique_ptr<DynamicInflowSystem> coupled;
  if (c.inflow.model == InflowModel::kDynamic && r.response.converged()) {
    // Pitt-Peters perturbation states about the trim (docs/theory.md Eq. (I8)), forced by
    // the loads minus those of the trimmed response; the hub loads stay the trim's.
    const Eigen::Matrix3Xd reference =
        DiscLoadSamples(*system, c.rotor.blades, ResponseOf(r.response));
    const double induced = r.point.lambda + mu * std::tan(r.trim.alpha_R);
    const double v_t = std::hypot(mu, r.point.lambda);
    if (!(v_t > 0.0) || !(mu * mu + r.point.lambda * (r.point.lambda + induced) > 0.0)) {
      r.failure =
          "dynamic inflow: the Pitt-Peters gain needs a mass flow through the disc "
          "(V_T, V_m > 0), got mu = " +
          Num(mu) + ", lambda = " + Num(r.point.lambda);
      return;
    }
    const DynamicInflowParameters p =
        PittPetersParameters(c.rotor.blades, mu, r.point.lambda, induced, reference);
    coupled =
        std::make_unique<DynamicInflowSystem>(*system, p, InflowModeReference(r.reference, n, p));
    r.reference = coupled->Modes();
    r.response = InPhase(Phase::kSolver, [&] {
      return SolvePeriodicResponse(*coupled, QuasilinearizationOptionsFrom(c.solution));
    });
    if (!r.response.converged())
      r.failure = "quasilinearization (dynamic inflow): " + r.response.message;
  }
  if (!r.response.exponents().empty()) {
    r.modes = InPhase(Phase::kSolver, [&] { return LabelModes(r.response, r.reference); });
    r.trace = CheckTrace(r.response);
  }

  if (c.trim.type != TrimType::kPropulsive) TrimLoadsFromResponse(&r);

  // Tip response.
  Eigen::RowVectorXd rv = mesh.FieldRow(kV, tip) * system->basis();
  Eigen::RowVectorXd rp = mesh.FieldRow(kPhi, tip) * system->basis();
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
  r.mu = mu;
  r.trim_type = c.trim.type;
  RotorProperties rotor = c.rotor;
  rotor.lock_number = c.model.lock_number;
  const bool air = c.model.lock_number > 0.0;
  Case at = c;
  at.flight.mu = mu;
  auto controls = [](const TrimVector& x) {
    return RigidFlapControls{.theta0 = x(kTrimTheta0),
                             .theta1c = x(kTrimTheta1c),
                             .theta1s = x(kTrimTheta1s),
                             .twist = 0.0,
                             .inflow = x(kTrimLambda)};
  };
  if (c.trim.type == TrimType::kPropulsive) {
    TrimResult trim = InPhase(Phase::kTrim, [&] {
      return RigidTrim(c, RigidBladeRotorFromCase(rotor, c.model.flap_frequency), mu);
    });
    if (!TakeTrim(std::move(trim), mu, c.inflow, &r)) return;
  }
  PeriodicInterpolant trimmed;  // a response trim's last response, at the trim
  if (c.trim.type != TrimType::kPropulsive) {
    TrimVector start;
    if (c.trim.type == TrimType::kFixed) {
      start = ResponseTrimStart(c, mu, nullptr, TrimVector::Zero());
    } else {
      const RigidBladeRotor rb = RigidBladeRotorFromCase(rotor, c.model.flap_frequency);
      TrimResult rigid = InPhase(Phase::kTrim, [&] { return RigidTrim(c, rb, mu); });
      start = ResponseTrimStart(c, mu, &rigid, RigidBladeInitialGuess(rb, mu));
      r.rigid_trim = std::move(rigid);
    }
    const QuasilinearizationOptions qo = CoupledResponseOptions(c.solution);
    const CoupledSolve solve = [&](const TrimVector& x, const PeriodicInterpolant* warm) {
      RigidFlap sys(RigidFlapParametersOf(at, controls(x)));
      CoupledEvaluation e;
      e.response = SolvePeriodicResponse(sys, qo, warm);
      if (e.response.converged()) {
        e.loads = RigidFlapHubLoads(sys, c.rotor, ResponseOf(e.response));
        std::tie(e.flap1c, e.flap1s) =
            FirstHarmonics([&](double psi) { return e.response.q(psi)(0); });
      }
      return e;
    };
    TrimResult t =
        InPhase(Phase::kTrim, [&] { return ResponseTrim(c, mu, start, solve, air, &trimmed); });
    if (!TakeTrim(std::move(t), mu, c.inflow, &r)) return;
  }
  RigidFlap system(RigidFlapParametersOf(at, controls(r.trim.x())));
  r.response = InPhase(Phase::kSolver, [&] {
    return SolvePeriodicResponse(system, QuasilinearizationOptionsFrom(c.solution), &trimmed);
  });
  if (!r.response.converged()) r.failure = "quasilinearization: " + r.response.message;
  r.reference = system.Modes();
  if (!r.response.exponents().empty()) {
    r.modes = LabelModes(r.response, r.reference);
    r.trace = CheckTrace(r.response);
  }
  if (r.response.converged()) {
    r.hub_loads = RigidFlapHubLoads(system, c.rotor, ResponseOf(r.response));
  } else {
    r.hub_loads.note = "the periodic response did not converge";
  }
  if (c.trim.type != TrimType::kPropulsive) TrimLoadsFromResponse(&r);
  if (!r.response.response.empty()) {
    std::vector<double> azimuths(73);
    for (int i = 0; i < 73; ++i) azimuths[i] = 2 * kPi * i / 72;
    Eigen::MatrixXd q;
    r.response.response.EvaluateAt(azimuths, &q, nullptr);
    for (int i = 0; i < 73; ++i) {
      r.tip.psi_deg.push_back(azimuths[i] * kRadToDeg);
      r.tip.flap.push_back(q(0, i));
      r.tip.lag.push_back(0.0);
      r.tip.torsion_deg.push_back(0.0);
    }
  }
}

}  // namespace

AnalysisResult Analyze(const Case& c, const Structure& s, double mu,
                       const AnalysisOptions& options) {
  if (c.inflow.model == InflowModel::kDynamic && !(c.rotor.lock_number > 0.0))
    throw InputError(c.source, "inflow.model",
                     "\"dynamic\" needs air: the Lock number must be > 0, got 0");
  AnalysisResult r;
  PhaseProfiler profiler;
  AnalyzeElastic(c, s, mu, options, &r);
  r.times = profiler.times();
  return r;
}

AnalysisResult AnalyzeRigidFlap(const Case& c, double mu) {
  if (c.model.lock_number <= 0.0 && c.trim.type != TrimType::kFixed)
    throw InputError(c.source, "model.lock_number",
                     "trim needs air: the Lock number must be > 0, got 0");
  if (c.inflow.model != InflowModel::kUniform)
    throw InputError(c.source, "inflow.model",
                     "the rigid-flap model has uniform inflow only: must be \"uniform\"");
  if (c.trim.type == TrimType::kCoupled && !(c.model.flap_frequency > 1.0))
    throw InputError(c.source, "model.flap_frequency",
                     "trim.type = \"coupled\" trims hub moments and needs a flap spring: must be "
                     "> 1 per rev, got " +
                         Num(c.model.flap_frequency));
  AnalysisResult r;
  PhaseProfiler profiler;
  AnalyzeRigid(c, mu, &r);
  r.times = profiler.times();
  return r;
}

}  // namespace rotoraero
