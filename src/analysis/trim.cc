#include "analysis/trim.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "fem/modes.h"

namespace rotoraero {

namespace {

void FillLoads(const HubLoads& hub, TrimResult* r) {
  r->hub = hub;
  r->weight_coefficient = hub.thrust * std::cos(r->alpha_R) - hub.h_force * std::sin(r->alpha_R);
}

// The first uncoupled rotating flap frequency of the case's blade at zero pitch.
double FlapFrequency(const Structure& s) {
  ModeSet un = ComputeModes(s.mesh, {.uncoupled = true, .theta = 0.0});
  return ModesOfType(un, "flap", 1).at(0).frequency;
}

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

// The trim equations of the analysed model's periodic response (docs/theory.md, "Trim
// types", Eqs. (A25)-(A27)): residual rows from one evaluation at x, warm-started from
// the last good one; the Jacobian by central differences (forward ones from the known
// residual with trim.differences = "forward" and Broyden's updates) in the unknowns not
// `pinned` (a pinned unknown has the row x_j - given_j: its column is e_j, its step zero),
// updated by Broyden's formula between evaluations with trim.jacobian = "broyden". An
// evaluation whose response does not converge gives a non-finite residual (the step is
// halved, or the trim fails with its residual history).
class ResponseTrimEquations : public TrimEquations {
 public:
  using Rows = std::function<TrimVector(const TrimVector& x, const CoupledEvaluation& e)>;
  ResponseTrimEquations(CoupledSolve solve, Rows rows, std::array<bool, kTrimSize> pinned,
                        bool forward)
      : solve_(std::move(solve)), rows_(std::move(rows)), pinned_(pinned), forward_(forward) {}

  TrimVector Residual(const TrimVector& x) const override {
    CoupledEvaluation e = solve_(x, have_warm_ ? &warm_ : nullptr);
    if (!e.response.converged()) {
      failure_ = "the periodic response at theta0 " + Num(x(kTrimTheta0) * kRadToDeg) +
                 " theta1c " + Num(x(kTrimTheta1c) * kRadToDeg) + " theta1s " +
                 Num(x(kTrimTheta1s) * kRadToDeg) + " deg, lambda " + Num(x(kTrimLambda)) + ": " +
                 e.response.message;
      return TrimVector::Constant(std::numeric_limits<double>::quiet_NaN());
    }
    warm_ = e.response.response;
    warm_x_ = x;
    have_warm_ = true;
    return rows_(x, e);
  }

  TrimMatrix Jacobian(const TrimVector& x) const override { return Differences(x, nullptr); }
  TrimMatrix JacobianAt(const TrimVector& x, const TrimVector& r) const override {
    return Differences(x, forward_ ? &r : nullptr);
  }

  // The last evaluation that failed ("" if none).
  const std::string& failure() const { return failure_; }
  // The response of the last good evaluation if it was at x, else empty.
  PeriodicInterpolant ResponseAt(const TrimVector& x) const {
    return have_warm_ && warm_x_ == x ? warm_ : PeriodicInterpolant();
  }

 private:
  // Central differences, or forward ones from r = R(x) if given.
  TrimMatrix Differences(const TrimVector& x, const TrimVector* r) const {
    TrimMatrix j = TrimMatrix::Zero();
    for (int c = 0; c < kTrimSize; ++c) {
      if (pinned_[c]) {
        j(c, c) = 1.0;
        continue;
      }
      TrimVector xp = x, xm = x;
      xp(c) += kCoupledStep;
      if (r) {
        j.col(c) = (Residual(xp) - *r) / kCoupledStep;
      } else {
        xm(c) -= kCoupledStep;
        j.col(c) = (Residual(xp) - Residual(xm)) / (2.0 * kCoupledStep);
      }
    }
    return j;
  }

  CoupledSolve solve_;
  Rows rows_;
  std::array<bool, kTrimSize> pinned_;
  bool forward_;
  mutable PeriodicInterpolant warm_;  // the last good evaluation's response, at warm_x_
  mutable TrimVector warm_x_ = TrimVector::Zero();
  mutable bool have_warm_ = false;
  mutable std::string failure_;
};

}  // namespace

TrimResult TrimPropulsive(const PropulsiveTrimTarget& target, const HubLoadsFunction& hub_loads,
                          const TrimVector& initial, const TrimSolverOptions& options,
                          double fd_step) {
  const PropulsiveTrimEquations equations(target, hub_loads, fd_step);
  TrimResult result = SolveTrim(equations, initial, options);
  FillLoads(hub_loads(result.x()), &result);
  return result;
}

TrimResult TrimRigidBlade(const RigidBladeRotor& rotor, double mu, const TrimSolverOptions& options,
                          const TrimVector* initial) {
  const RigidBladeTrimEquations equations(rotor, mu);
  TrimResult result =
      SolveTrim(equations, initial ? *initial : RigidBladeInitialGuess(rotor, mu), options);
  RigidBladeFlapping f;
  const HubLoads hub = RigidBladeHubLoads(rotor, mu, result.x(), &f);
  FillLoads(hub, &result);
  result.beta0 = f.beta0;
  result.beta1c = f.beta1c;
  result.beta1s = f.beta1s;
  return result;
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

// The rigid-blade propulsive trim of `rotor`, from the case's [controls] where given.
TrimResult RigidTrim(const Case& c, const RigidBladeRotor& rotor, double mu) {
  const TrimVector initial = ControlGuess(c, RigidBladeInitialGuess(rotor, mu));
  return TrimRigidBlade(rotor, mu, TrimSolverOptionsFrom(c.trim), &initial);
}

TrimResult TrimCase(const Case& c, const Structure& s, double mu) {
  if (!(c.rotor.lock_number > 0.0))
    throw InputError(c.source, "rotor.lock_number",
                     "trim needs air: the Lock number must be > 0, got 0");
  RigidBladeRotor rotor = RigidBladeRotorFromCase(c.rotor, FlapFrequency(s));
  rotor.precone = c.blade.precone_deg * kDegToRad;
  return RigidTrim(c, rotor, mu);
}

// An evaluation of a response trim needs the response only: it stops once the response
// has converged, whatever the exponents (which may jump where a pair locks at j/2 per
// rev, e.g. flap1 in hover) do.
QuasilinearizationOptions CoupledResponseOptions(const SolutionOptions& s) {
  QuasilinearizationOptions o = QuasilinearizationOptionsFrom(s);
  o.tolerance = std::min(o.tolerance, kCoupledResponseTolerance);
  o.response_only = true;
  o.unresolved_jumps_fail = true;
  return o;
}

HubLoads MeanLoads(const RotorHubLoads& h) {
  return {.thrust = h.mean.CT,
          .h_force = h.mean.CH,
          .pitch_moment = h.mean.CMy,
          .roll_moment = h.mean.CMx};
}

// The trims of the analysed model itself (trim.type coupled, wind-tunnel, fixed) from
// the unknowns `initial` (for fixed: the given controls).
TrimResult ResponseTrim(const Case& c, double mu, const TrimVector& initial,
                        const CoupledSolve& solve, bool air, PeriodicInterpolant* response) {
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
      if (!e.loads.available)
        return TrimVector::Constant(std::numeric_limits<double>::quiet_NaN()).eval();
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
    name = "fixed-controls trim";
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
  const bool forward =
      c.trim.jacobian == TrimJacobian::kBroyden && c.trim.differences == TrimDifferences::kForward;
  const ResponseTrimEquations equations(solve, rows, pinned, forward);
  TrimSolverOptions options = TrimSolverOptionsFrom(c.trim);
  options.tolerance = std::max(options.tolerance, kResponseTrimTolerance);
  options.name = name;
  options.jacobian = c.trim.jacobian;
  t = SolveTrim(equations, initial, options);
  if (!t.converged() && !equations.failure().empty())
    t.message += " (last failed evaluation: " + equations.failure() + ")";
  if (response) *response = equations.ResponseAt(t.x());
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
    x(kTrimLambda) =
        c.controls.lambda.value_or(GlauertInflow(c.rotor.thrust_coefficient, mu, x(kTrimAlphaR)));
  }
  return x;
}

}  // namespace rotoraero
