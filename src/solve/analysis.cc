#include "solve/analysis.h"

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
  if (!r->trim.converged()) {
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

TrimVector ControlGuess(const Case& c, TrimVector x) {
  const ControlInputs& u = c.controls;
  if (u.theta0_deg) x(kTrimTheta0) = *u.theta0_deg * kDegToRad;
  if (u.theta1c_deg) x(kTrimTheta1c) = *u.theta1c_deg * kDegToRad;
  if (u.theta1s_deg) x(kTrimTheta1s) = *u.theta1s_deg * kDegToRad;
  if (u.shaft_deg) x(kTrimAlphaR) = *u.shaft_deg * kDegToRad;
  if (u.lambda) x(kTrimLambda) = *u.lambda;
  return x;
}

namespace {

// The rigid-blade propulsive trim of `rotor`, from the case's [controls] where given.
TrimResult RigidTrim(const Case& c, const RigidBladeRotor& rotor, double mu) {
  const TrimVector initial = ControlGuess(c, RigidBladeInitialGuess(rotor, mu));
  return TrimRigidBlade(rotor, mu, c.trim, &initial);
}

}  // namespace

TrimResult TrimCase(const Case& c, const Structure& s, double mu) {
  if (!(c.rotor.lock_number > 0.0))
    throw InputError(c.source, "rotor.lock_number",
                     "trim needs air: the Lock number must be > 0, got 0");
  RigidBladeRotor rotor = RigidBladeRotorFromCase(c.rotor, FlapFrequency(s));
  rotor.precone = c.blade.precone_deg * kDegToRad;
  return RigidTrim(c, rotor, mu);
}

namespace {

// The periodic response of the analysed blade at trim unknowns x, its hub loads and
// its first-harmonic (tip) flapping.
struct CoupledEvaluation {
  QuasilinearizationReport response;
  RotorHubLoads loads;
  double flap1c = 0.0, flap1s = 0.0;
};
using CoupledSolve =
    std::function<CoupledEvaluation(const TrimVector& x, const PeriodicInterpolant* warm)>;

// The response trims' evaluations: quasilinearization to a change of at most 1e-5 (the
// analysis default; quadratic convergence leaves the iterate's own error far smaller),
// whose floor is the integrator's reproducibility (~1.5e-6 relative for the stiff blade
// in hover with a small cyclic: the adaptive step sequence differs between iterations),
// so that the mean hub loads repeat to ~1e-9 or better in C_T. Hence the Jacobian's
// central-difference step h = 1e-4 (rad, inflow ratio: noise / h ~ 1e-5, truncation
// h^2 ~ 1e-8, relative) and a floor of 1e-9 on the trim tolerance of these trims
// (docs/theory.md, "Trim types").
constexpr double kCoupledStep = 1e-4;
constexpr double kCoupledResponseTolerance = 1e-5;
constexpr double kResponseTrimTolerance = 1e-9;

// An evaluation of a response trim needs the response only: accepted once the response
// has converged, even if the exponents (which may jump where a pair locks at j/2 per rev,
// e.g. flap1 in hover) have not.
bool ResponseConverged(const QuasilinearizationReport& r) {
  return r.converged() || (!r.history.empty() && !r.response.empty() &&
                           r.history.back().response_change < kCoupledResponseTolerance);
}

QuasilinearizationOptions CoupledResponseOptions(const SolutionOptions& s) {
  QuasilinearizationOptions o = QuasilinearizationOptionsFrom(s);
  o.tolerance = std::min(o.tolerance, kCoupledResponseTolerance);
  return o;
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

HubLoads MeanLoads(const RotorHubLoads& h) {
  return {.thrust = h.mean.CT, .h_force = h.mean.CH, .pitch_moment = h.mean.CMy,
          .roll_moment = h.mean.CMx};
}

// The trim equations of the analysed model's periodic response (docs/theory.md, "Trim
// types", Eqs. (A25)-(A27)): residual rows from one evaluation at x, warm-started from
// the last good one; Newton with central differences in the unknowns not `pinned` (a
// pinned unknown has the row x_j - given_j: its column is e_j, its step zero). An
// evaluation whose response does not converge gives a non-finite residual (the step is
// halved, or the trim fails with its residual history).
class ResponseTrimEquations : public TrimEquations {
 public:
  using Rows = std::function<TrimVector(const TrimVector& x, const CoupledEvaluation& e)>;
  ResponseTrimEquations(CoupledSolve solve, Rows rows, std::array<bool, kTrimSize> pinned)
      : solve_(std::move(solve)), rows_(std::move(rows)), pinned_(pinned) {}

  TrimVector Residual(const TrimVector& x) const override {
    CoupledEvaluation e = solve_(x, have_warm_ ? &warm_ : nullptr);
    if (!ResponseConverged(e.response)) {
      failure_ = "the periodic response at theta0 " + Num(x(kTrimTheta0) * kRadToDeg) +
                 " theta1c " + Num(x(kTrimTheta1c) * kRadToDeg) + " theta1s " +
                 Num(x(kTrimTheta1s) * kRadToDeg) + " deg, lambda " + Num(x(kTrimLambda)) +
                 ": " + e.response.message;
      return TrimVector::Constant(std::numeric_limits<double>::quiet_NaN());
    }
    warm_ = e.response.response;
    have_warm_ = true;
    return rows_(x, e);
  }

  TrimMatrix Jacobian(const TrimVector& x) const override {
    TrimMatrix j = TrimMatrix::Zero();
    for (int c = 0; c < kTrimSize; ++c) {
      if (pinned_[c]) {
        j(c, c) = 1.0;
        continue;
      }
      TrimVector xp = x, xm = x;
      xp(c) += kCoupledStep;
      xm(c) -= kCoupledStep;
      j.col(c) = (Residual(xp) - Residual(xm)) / (2.0 * kCoupledStep);
    }
    return j;
  }

 private:
  CoupledSolve solve_;
  Rows rows_;
  std::array<bool, kTrimSize> pinned_;
  mutable PeriodicInterpolant warm_;
  mutable std::string failure_;

 public:
  // The last evaluation that failed ("" if none).
  const std::string& failure() const { return failure_; }

 private:
  mutable bool have_warm_ = false;
};

// The trims of the analysed model itself (trim.type coupled, wind-tunnel, fixed) from
// the unknowns `initial` (for fixed: the given controls).
TrimResult ResponseTrim(const Case& c, double mu, const TrimVector& initial,
                        const CoupledSolve& solve, bool air) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double ct_target = c.rotor.thrust_coefficient;
  const std::optional<double> lambda_given =
      air ? c.controls.lambda : std::optional<double>(c.controls.lambda.value_or(0.0));
  // Row 5: the given inflow, or Glauert's (A17) with the blade's own thrust.
  auto inflow_row = [&](const TrimVector& x, const CoupledEvaluation& e) {
    if (lambda_given) return x(kTrimLambda) - *lambda_given;
    if (!e.loads.available) return nan;
    return GlauertResidual(x(kTrimLambda), e.loads.mean.CT, mu, x(kTrimAlphaR));
  };
  ResponseTrimEquations::Rows rows;
  std::array<bool, kTrimSize> pinned{};
  std::string name;
  const TrimType type = c.trim.type;
  if (type == TrimType::kCoupled) {
    name = "coupled trim";
    const PropulsiveTrimTarget target{mu, ct_target, c.rotor.flat_plate_area};
    rows = [target](const TrimVector& x, const CoupledEvaluation& e) {
      if (!e.loads.available) return TrimVector::Constant(std::numeric_limits<double>::quiet_NaN()).eval();
      return PropulsiveTrimResidual(target, x, MeanLoads(e.loads));
    };
  } else if (type == TrimType::kWindTunnel) {
    name = "wind-tunnel trim";
    const double shaft = initial(kTrimAlphaR);
    pinned[kTrimAlphaR] = true;
    pinned[kTrimLambda] = lambda_given.has_value();
    rows = [=](const TrimVector& x, const CoupledEvaluation& e) {
      TrimVector r;
      // The flap rows in thrust units (times C_T*), so that one tolerance serves.
      r << (e.loads.available ? e.loads.mean.CT - ct_target : nan), ct_target * e.flap1c,
          ct_target * e.flap1s, x(kTrimAlphaR) - shaft, inflow_row(x, e);
      return r;
    };
  } else {
    name = "fixed controls";
    for (int i = 0; i < kTrimSize; ++i) pinned[i] = i != kTrimLambda || lambda_given;
    rows = [=](const TrimVector& x, const CoupledEvaluation& e) {
      TrimVector r = x - initial;
      r(kTrimLambda) = inflow_row(x, e);
      return r;
    };
  }
  TrimResult t;
  if (std::all_of(pinned.begin(), pinned.end(), [](bool p) { return p; })) {
    // Nothing to solve: the controls and the inflow are given.
    t.set_x(initial);
    t.residual_history = {0.0};
    t.SetConverged(air ? "fixed controls and inflow" : "fixed controls, no air");
    return t;
  }
  const ResponseTrimEquations equations(solve, rows, pinned);
  TrimOptions options = c.trim;
  options.tolerance = std::max(options.tolerance, kResponseTrimTolerance);
  t = SolveTrim(equations, initial, options);
  t.message = name + ": " + t.message;
  if (!t.converged() && !equations.failure().empty())
    t.message += " (last failed evaluation: " + equations.failure() + ")";
  return t;
}

// The unknowns a response trim starts from: the rigid trim where it converged (coupled,
// wind-tunnel), the case's [controls] over them; for wind-tunnel and fixed the given
// shaft angle, and the inflow given or Glauert's (A17) at the target thrust.
TrimVector ResponseTrimStart(const Case& c, double mu, const TrimResult* rigid,
                             const TrimVector& fallback) {
  TrimVector x = rigid && rigid->converged() ? rigid->x() : fallback;
  x = ControlGuess(c, x);
  if (c.trim.type != TrimType::kCoupled) {
    x(kTrimAlphaR) = c.controls.shaft_deg.value_or(0.0) * kDegToRad;
    x(kTrimLambda) = c.controls.lambda.value_or(
        GlauertInflow(c.rotor.thrust_coefficient, mu, x(kTrimAlphaR)));
  }
  return x;
}

OperatingPoint PointOf(const TrimVector& x, double mu) {
  return {.theta0 = x(kTrimTheta0), .theta1c = x(kTrimTheta1c), .theta1s = x(kTrimTheta1s),
          .mu = mu, .lambda = x(kTrimLambda)};
}

// Fills the trim's loads with the analysed model's own (types other than propulsive).
void TrimLoadsFromResponse(AnalysisResult* r) {
  if (!r->hub_loads.available) return;
  r->trim.hub = MeanLoads(r->hub_loads);
  r->trim.weight_coefficient = r->trim.hub.thrust * std::cos(r->trim.alpha_R) -
                               r->trim.hub.h_force * std::sin(r->trim.alpha_R);
}

void AnalyzeElastic(const Case& c, const Structure& s, double mu,
                    const AnalysisOptions& options, AnalysisResult* out) {
  AnalysisResult& r = *out;
  r.mu = mu;
  r.trim_type = c.trim.type;
  const bool air = c.rotor.lock_number > 0.0;
  TrimVector start;
  if (c.trim.type != TrimType::kFixed) {
    TrimResult rigid = InPhase(Phase::kTrim, [&] { return TrimCase(c, s, mu); });
    if (c.trim.type == TrimType::kPropulsive) {
      if (!TakeTrim(std::move(rigid), mu, &r)) return;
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
    return MakeBladeSystem(c, s, PointOf(start, mu), SystemOptionsFrom(c.solution),
                           &r.basis_modes);
  });
  const Mesh& mesh = s.mesh;
  const double tip = mesh.length();
  const int n = system->num_coordinates();
  const Eigen::RowVectorXd rw = mesh.FieldRow(kW, tip) * system->basis();
  if (c.trim.type != TrimType::kPropulsive) {
    const QuasilinearizationOptions qo = CoupledResponseOptions(c.solution);
    const CoupledSolve solve = [&](const TrimVector& x, const PeriodicInterpolant* warm) {
      system->set_operating_point(PointOf(x, mu));
      CoupledEvaluation e;
      e.response = SolvePeriodicResponse(*system, qo, warm);
      if (ResponseConverged(e.response)) {
        e.loads = ElasticBladeHubLoads(*system, e.response, c.rotor.blades);
        std::tie(e.flap1c, e.flap1s) =
            FirstHarmonics([&](double psi) { return rw.dot(e.response.q(psi).head(n)); });
      }
      return e;
    };
    TrimResult t = InPhase(Phase::kTrim, [&] { return ResponseTrim(c, mu, start, solve, air); });
    if (!TakeTrim(std::move(t), mu, &r)) return;
  }
  // The reported response and exponents: the case's own solution options, as any analysis.
  system->set_operating_point(r.point);
  r.response = InPhase(Phase::kSolver, [&] {
    return SolvePeriodicResponse(*system, QuasilinearizationOptionsFrom(c.solution));
  });
  if (!r.response.converged()) r.failure = "quasilinearization: " + r.response.message;

  r.reference = system->Modes();
  if (!r.response.exponents().empty()) {
    r.modes = InPhase(Phase::kSolver, [&] { return LabelModes(r.response, r.reference); });
    r.trace = CheckTrace(r.response);
  }
  if (r.response.converged()) {
    r.hub_loads = ElasticBladeHubLoads(*system, r.response, c.rotor.blades);
  } else {
    r.hub_loads.note = "the periodic response did not converge";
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
    return RigidFlapControls{.theta0 = x(kTrimTheta0), .theta1c = x(kTrimTheta1c),
                             .theta1s = x(kTrimTheta1s), .twist = 0.0,
                             .inflow = x(kTrimLambda)};
  };
  if (c.trim.type == TrimType::kPropulsive) {
    TrimResult trim = InPhase(Phase::kTrim, [&] {
      return RigidTrim(c, RigidBladeRotorFromCase(rotor, c.model.flap_frequency), mu);
    });
    if (!TakeTrim(std::move(trim), mu, &r)) return;
  } else {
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
      RigidFlap sys(at, controls(x));
      CoupledEvaluation e;
      e.response = SolvePeriodicResponse(sys, qo, warm);
      if (ResponseConverged(e.response)) {
        e.loads = RigidFlapHubLoads(sys, c.rotor, e.response);
        std::tie(e.flap1c, e.flap1s) =
            FirstHarmonics([&](double psi) { return e.response.q(psi)(0); });
      }
      return e;
    };
    TrimResult t = InPhase(Phase::kTrim, [&] { return ResponseTrim(c, mu, start, solve, air); });
    if (!TakeTrim(std::move(t), mu, &r)) return;
  }
  RigidFlap system(at, controls(r.trim.x()));
  r.response = InPhase(Phase::kSolver, [&] {
    return SolvePeriodicResponse(system, QuasilinearizationOptionsFrom(c.solution));
  });
  if (!r.response.converged()) r.failure = "quasilinearization: " + r.response.message;
  r.reference = system.Modes();
  if (!r.response.exponents().empty()) {
    r.modes = LabelModes(r.response, r.reference);
    r.trace = CheckTrace(r.response);
  }
  if (r.response.converged()) {
    r.hub_loads = RigidFlapHubLoads(system, c.rotor, r.response);
  } else {
    r.hub_loads.note = "the periodic response did not converge";
  }
  if (c.trim.type != TrimType::kPropulsive) TrimLoadsFromResponse(&r);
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
  if (c.model.lock_number <= 0.0 && c.trim.type != TrimType::kFixed)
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
