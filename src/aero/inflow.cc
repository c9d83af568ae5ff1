#include "aero/inflow.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "core/roots.h"

namespace rotoraero {

namespace {

struct Momentum {
  double c_t;
  double mu;
  double m;  // mu tan(alpha_R)
  double G(double lambda) const {
    return lambda + m - c_t / (2.0 * std::sqrt(mu * mu + lambda * lambda));
  }
  double DG(double lambda) const {
    const double s = mu * mu + lambda * lambda;
    return 1.0 + c_t * lambda / (2.0 * s * std::sqrt(s));
  }
};

// Several roots need G' < 0 somewhere: the largest value of |lambda| / (mu^2 + lambda^2)^{3/2}
// is 2 / (3 sqrt(3) mu^2), at lambda = -mu / sqrt(2), so this needs mu^2 < C_T / (3 sqrt(3)).
// Then there are several roots if the local maximum of G is above zero and the local
// minimum below.
bool HasSeveralRoots(const Momentum& p) {
  if (p.c_t <= 0.0 || p.mu * p.mu >= p.c_t / (3.0 * std::sqrt(3.0))) return false;
  const double turn = -p.mu / std::sqrt(2.0);  // G' is smallest here
  if (p.DG(turn) >= 0.0) return false;
  auto dg = [&p](double l) { return p.DG(l); };
  const double far = -(std::sqrt(0.5 * p.c_t) + p.mu);  // G' > 0 beyond this
  // G' changes sign on both brackets; the extrema to a few ulps of the bracket.
  const RootOptions o{.x_relative = 4e-16, .max_iterations = 200};
  const RootResult local_max = FindRoot(dg, far, turn, o), local_min = FindRoot(dg, turn, 0.0, o);
  if (!local_max.converged() || !local_min.converged()) {
    throw InputError(
        "Glauert inflow: the extrema of momentum theory's relation were not found in " +
        std::to_string(o.max_iterations) + " steps at C_T = " + Num(p.c_t) + ", mu = " + Num(p.mu) +
        "; cannot tell whether it has several solutions");
  }
  return p.G(local_max.x) > 0.0 && p.G(local_min.x) < 0.0;
}

}  // namespace

InflowSolution SolveGlauertInflow(double thrust_coefficient, double mu, double alpha_R) {
  if (!std::isfinite(thrust_coefficient) || thrust_coefficient < 0.0) {
    throw InputError("Glauert inflow: thrust coefficient C_T must be finite and >= 0, got " +
                     Num(thrust_coefficient));
  }
  if (!std::isfinite(mu) || mu < 0.0) {
    throw InputError("Glauert inflow: advance ratio mu must be finite and >= 0, got " + Num(mu));
  }
  if (!std::isfinite(alpha_R) || std::abs(alpha_R) >= 0.5 * kPi) {
    throw InputError(
        "Glauert inflow: rotor angle of attack alpha_R must be in (-pi/2, pi/2) "
        "rad, got " +
        Num(alpha_R));
  }
  InflowSolution s;
  if (mu == 0.0) {
    // Hover (axial flight with no climb): lambda = lambda_i = sqrt(C_T / 2).
    s.lambda = std::sqrt(0.5 * thrust_coefficient);
    s.induced = s.lambda;
    return s;
  }
  const Momentum p{thrust_coefficient, mu, mu * std::tan(alpha_R)};
  if (HasSeveralRoots(p)) {
    throw InputError(
        "Glauert inflow: momentum theory has several solutions (vortex-ring "
        "state) at C_T = " +
        Num(thrust_coefficient) + ", mu = " + Num(mu) + ", alpha_R = " + Num(alpha_R) +
        " rad; it does not apply there");
  }
  // 0 < lambda_i <= C_T / (2 mu) brackets the root; so does lambda_i <= max(2 |m|,
  // sqrt(C_T)) (if lambda_i >= 2 |m| then |lambda| >= lambda_i / 2), which keeps the
  // bracket, and the tolerance scaled by it, finite as mu -> 0.
  const double lo = -p.m;
  const double hi = -p.m + std::min(thrust_coefficient / (2.0 * mu),
                                    std::max(2.0 * std::abs(p.m), std::sqrt(thrust_coefficient)));
  const double scale = std::max({thrust_coefficient, std::abs(lo), std::abs(hi), 1e-300});
  // Newton from hi, safeguarded by bisection (G is increasing where it crosses zero).
  const RootOptions o{
      .f_tolerance = 1e-15 * scale, .x_tolerance = 4e-16 * scale, .max_iterations = 200};
  const RootResult r = FindRootNewton([&p](double l) { return p.G(l); },
                                      [&p](double l) { return p.DG(l); }, lo, hi, hi, o);
  if (!r.converged())
    throw InputError("Glauert inflow: momentum theory did not converge in " +
                     std::to_string(r.iterations) + " steps at C_T = " + Num(thrust_coefficient) +
                     ", mu = " + Num(mu) + ", alpha_R = " + Num(alpha_R) + " rad");
  s.iterations = r.iterations;
  s.lambda = r.x;
  s.induced = r.x + p.m;
  return s;
}

double GlauertInflow(double thrust_coefficient, double mu, double alpha_R) {
  return SolveGlauertInflow(thrust_coefficient, mu, alpha_R).lambda;
}

double WakeSkewAngle(double mu, double lambda) { return std::atan2(mu, lambda); }

InflowGradients DreesGradients(double mu, double lambda) {
  if (mu == 0.0) return {};  // hover: no skew, k_x -> 0 as chi -> 0
  const double chi = WakeSkewAngle(mu, lambda);
  // Drees 1949; Johnson, Helicopter Theory Sec. 4.2.1. docs/theory.md Eq. (I3).
  return {.k_x = (4.0 / 3.0) * (1.0 - std::cos(chi) - 1.8 * mu * mu) / std::sin(chi),
          .k_y = -2.0 * mu};
}

}  // namespace rotoraero
