// Propulsive trim of an isolated rotor in steady level forward flight, as in Friedmann &
// Kottapalli (1982) (Ref. 22 of Celi & Friedmann 1988) and Friedmann & Shamie (1977):
// the thrust coefficient is held, the rotor is in horizontal force equilibrium with a
// fuselage of equivalent flat-plate area f, the hub transmits no pitching or rolling
// moment, and the inflow is uniform from Glauert's momentum theory. Unknowns, in this
// order: x = [theta0, theta1c, theta1s, alpha_R, lambda]. Residuals R(x), in this order:
//
//   R1 = C_T(x) - C_T*                                             (thrust held)
//   R2 = C_T sin(alpha_R) + C_H cos(alpha_R) + (f/(pi R^2)) mu^2 / (2 cos^2(alpha_R))
//                                                                   (horizontal forces)
//   R3 = C_My(x),  R4 = C_Mx(x)                                     (hub moments)
//   R5 = lambda + mu tan(alpha_R) - C_T(x) / (2 sqrt(mu^2 + lambda^2))   (Glauert)
//
// The vertical equilibrium then gives the weight, C_W = C_T cos(alpha_R) - C_H sin(alpha_R).
// Conventions (docs/theory.md, "Propulsive trim"): blade pitch theta = theta0 + theta_tw r
// + theta1c cos(psi) + theta1s sin(psi), psi = 0 downstream, rotation counterclockwise
// seen from above; alpha_R is the angle of attack of the hub plane, positive nose up (a
// propulsive rotor has alpha_R < 0); lambda is positive down through the disk; C_H is
// positive aft; C_My is positive nose up, C_Mx positive advancing side (psi = 90 deg)
// down. Coefficients are by rho pi R^2 (Omega R)^2 (forces) and rho pi R^3 (Omega R)^2
// (moments).
//
// The hub loads come from a model: the rigid, centrally hinged, spring-restrained blade
// (model/rigid_rotor.h) or any HubLoadsFunction (for instance the hub loads of the
// elastic blade's periodic response); the Newton solver is solve/trim.h, the drivers
// analysis/trim.h.
#pragma once

#include <functional>

#include "aero/inflow.h"
#include "system/trim_equations.h"

namespace rotoraero {

struct PropulsiveTrimTarget {
  double mu = 0.0;                    // advance ratio, >= 0
  double thrust_coefficient = 0.005;  // C_T*, > 0
  double flat_plate_area = 0.01;      // f / (pi R^2), >= 0
  void Validate() const;              // throws InputError naming the field
};

// R(x) for the hub loads `hub` evaluated at x (file comment); T is double or Ad.
template <class T>
TrimVectorT<T> PropulsiveTrimResidual(const PropulsiveTrimTarget& target, const TrimVectorT<T>& x,
                                      const HubLoadsT<T>& hub) {
  using std::cos;
  using std::sin;
  const T& alpha = x(kTrimAlphaR);
  const T ca = cos(alpha);
  const double mu = target.mu;
  TrimVectorT<T> r;
  r(0) = hub.thrust - target.thrust_coefficient;
  r(1) = hub.thrust * sin(alpha) + hub.h_force * ca +
         (0.5 * target.flat_plate_area * mu * mu) / (ca * ca);
  r(2) = hub.pitch_moment;
  r(3) = hub.roll_moment;
  r(4) = GlauertResidual(x(kTrimLambda), hub.thrust, mu, alpha);
  return r;
}

// Hub loads for the trim unknowns x at the target's mu.
using HubLoadsFunction = std::function<HubLoads(const TrimVector& x)>;

class PropulsiveTrimEquations : public TrimEquations {
 public:
  PropulsiveTrimEquations(const PropulsiveTrimTarget& target, HubLoadsFunction hub_loads,
                          double fd_step = 1e-6);
  TrimVector Residual(const TrimVector& x) const override;

 private:
  PropulsiveTrimTarget target_;
  HubLoadsFunction hub_loads_;
};

}  // namespace rotoraero
