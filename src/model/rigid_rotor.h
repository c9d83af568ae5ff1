// The rigid, centrally hinged, spring-restrained blade (flap frequency p) of the
// propulsive trim, in closed form [Johnson 1980, Helicopter Theory, Ch. 5]: its hub loads,
// its first-harmonic flapping and its trim equations (model/propulsive_trim.h) with exact
// (AD) Jacobian. Solved by analysis/trim.h (TrimRigidBlade).
#pragma once

#include "blade/blade.h"
#include "model/propulsive_trim.h"
#include "system/trim_equations.h"

namespace rotoraero {

// Which H-force the rigid-blade trim uses.
enum class HForceModel {
  // sigma C_d0 mu / 4: the profile H-force alone (the blade-element H-force with the
  // lift's contribution dropped), the usual propulsive-trim simplification. With the
  // moment trim the tip-path plane is the hub plane, so this is H in the tip-path plane.
  kProfileDrag,
  // The full first-harmonic blade-element H-force (lift tilted by the inflow angle,
  // coning, flapping, profile drag), consistent with the strip theory. For the
  // Celi & Friedmann baseline it has no propulsive trim beyond mu ~ 0.42 (the induced
  // H-force grows like lambda^2 and lambda with the forward tilt): see docs/theory.md.
  kBladeElement,
};

// A rigid blade hinged at the rotor centre with a flap spring, so that its rotating flap
// frequency is p = sqrt(1 + K_beta / (I_b Omega^2)) per rev: the usual equivalent of a
// hingeless blade's first flap mode. Quasi-steady strip theory (lift slope a, profile
// drag C_d0), uniform inflow, first-harmonic flapping, no reverse flow, no root cut-out.
struct RigidBladeRotor {
  double thrust_coefficient = 0.005;      // C_T*, > 0
  double solidity = 0.07;                 // sigma = b c / (pi R), > 0
  double lift_slope = 6.283185307179586;  // a, per rad, > 0
  double drag_coefficient = 0.01;         // C_d0, >= 0
  double flat_plate_area = 0.01;          // f / (pi R^2), >= 0
  double lock_number = 5.5;               // gamma = rho a c R^4 / I_b, > 0
  double flap_frequency = 1.125;          // p, rotating, per rev, >= 1
  int blades = 4;                         // b, >= 1 (enters only through sigma here)
  double twist = 0.0;                     // linear twist theta_tw (tip minus root), rad
  double precone = 0.0;                   // beta_p, rad (the flap spring's zero)
  HForceModel h_force = HForceModel::kProfileDrag;
  void Validate() const;  // throws InputError naming the field
};

// C_T, sigma, a, C_d0, f/(pi R^2), gamma and b of a case; p is the blade's first
// rotating flap frequency. Twist and precone are left zero.
RigidBladeRotor RigidBladeRotorFromCase(const RotorProperties& rotor, double flap_frequency);

struct RigidBladeFlapping {
  double beta0 = 0.0;
  double beta1c = 0.0;
  double beta1s = 0.0;
};

// Hub loads and flapping of the rigid blade for the unknowns x at advance ratio mu:
// the flap equation beta'' + p^2 beta = gamma M_F + (p^2 - 1) beta_p solved by harmonic
// balance to first harmonics; C_My = -sigma a (p^2 - 1) beta1c / (2 gamma),
// C_Mx = -sigma a (p^2 - 1) beta1s / (2 gamma).
HubLoads RigidBladeHubLoads(const RigidBladeRotor& rotor, double mu, const TrimVector& x,
                            RigidBladeFlapping* flapping = nullptr);

// The propulsive trim equations of the rigid blade, with exact (AD) Jacobian. Rows 3-4
// are the hub moments divided by (p^2 - 1), i.e. -sigma a beta1c / (2 gamma) and
// -sigma a beta1s / (2 gamma): zero hub moments for p > 1, and zero tilt of the
// tip-path plane to the hub plane at p = 1, where the hub carries no moment anyway.
class RigidBladeTrimEquations : public TrimEquations {
 public:
  RigidBladeTrimEquations(const RigidBladeRotor& rotor, double mu);
  TrimVector Residual(const TrimVector& x) const override;
  TrimMatrix Jacobian(const TrimVector& x) const override;

 private:
  RigidBladeRotor rotor_;
  double mu_;
};

// Starting point: hover-like inflow and collective, alpha_R from the drag, cyclic from
// the first-harmonic flapping conditions.
TrimVector RigidBladeInitialGuess(const RigidBladeRotor& rotor, double mu);

}  // namespace rotoraero
