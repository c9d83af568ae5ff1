// Uniform inflow from Glauert's momentum theory in forward flight [Glauert 1926, ARC R&M
// 1111; Johnson 1980, Helicopter Theory, Ch. 4]:
//
//   lambda = lambda_i - mu tan(alpha_R),   lambda_i = C_T / (2 sqrt(mu^2 + lambda^2)),
//
// with lambda = (v_i - V sin alpha_R) / (Omega R) the inflow ratio, positive DOWN
// through the disk, mu = V cos(alpha_R) / (Omega R) and alpha_R the angle of attack of
// the hub plane, positive NOSE UP (disk tilted aft; a propulsive rotor has
// alpha_R < 0). In hover lambda = sqrt(C_T / 2). The form lambda = mu tan(alpha_R) +
// lambda_i, as quoted from Friedmann's papers, is this relation with alpha_R measured
// positive nose down; see docs/theory.md ("Uniform inflow").
#pragma once

#include <cmath>

namespace rotoraero {

// Residual of the momentum relation, zero at the solution:
//   R = lambda + mu tan(alpha_R) - C_T / (2 sqrt(mu^2 + lambda^2)).
// T is double or Ad (trim Jacobians); mu is data.
template <class T>
T GlauertResidual(const T& lambda, const T& thrust_coefficient, double mu, const T& alpha_R) {
  using std::sqrt;
  using std::tan;
  return lambda + mu * tan(alpha_R) - thrust_coefficient / (2.0 * sqrt(mu * mu + lambda * lambda));
}

struct InflowSolution {
  double lambda = 0.0;   // total inflow ratio, positive down through the disk
  double induced = 0.0;  // lambda_i = lambda + mu tan(alpha_R)
  int iterations = 0;    // safeguarded Newton steps taken (0 in hover: closed form)
};

// Solves the momentum relation for lambda, given C_T >= 0, mu >= 0 and
// |alpha_R| < pi/2 (radians). Hover (mu = 0) is closed form. For mu > 0 the root is
// bracketed in [-mu tan(alpha_R), -mu tan(alpha_R) + C_T / (2 mu)] and found by Newton
// steps safeguarded by bisection, to |R| <= 1e-15 (relative to max(C_T, lambda)).
// Throws InputError for non-finite or out-of-range input, and where the relation has
// several roots (vortex-ring state, mu < 0.439 sqrt(C_T) with upflow through the
// disk), where momentum theory does not hold.
InflowSolution SolveGlauertInflow(double thrust_coefficient, double mu, double alpha_R);

// Convenience: SolveGlauertInflow(...).lambda.
double GlauertInflow(double thrust_coefficient, double mu, double alpha_R);

}  // namespace rotoraero
