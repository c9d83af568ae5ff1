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
// The hub loads come from a model: TrimRigidBlade implements the rigid, centrally hinged,
// spring-restrained blade (flap frequency p) in closed form [Johnson 1980, Helicopter
// Theory, Ch. 5]; TrimPropulsive takes any HubLoadsFunction (for instance the
// hub loads of the elastic blade's periodic response). Non-convergence is reported in
// the TrimResult, not thrown.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aero/inflow.h"
#include "blade/case.h"
#include "core/solver_summary.h"

namespace rotoraero {

enum TrimIndex { kTrimTheta0 = 0, kTrimTheta1c, kTrimTheta1s, kTrimAlphaR, kTrimLambda };
inline constexpr int kTrimSize = 5;
template <class T>
using TrimVectorT = Eigen::Matrix<T, kTrimSize, 1>;
using TrimVector = TrimVectorT<double>;
using TrimMatrix = Eigen::Matrix<double, kTrimSize, kTrimSize>;

// Rotor hub loads as coefficients in hub (shaft) axes; conventions in the file comment.
template <class T>
struct HubLoadsT {
  T thrust{0.0};        // C_T, along the shaft, up
  T h_force{0.0};       // C_H, in the hub plane, aft
  T pitch_moment{0.0};  // C_My, nose up
  T roll_moment{0.0};   // C_Mx, advancing side down
};
using HubLoads = HubLoadsT<double>;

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

// The trim equations as the Newton solver sees them.
class TrimEquations {
 public:
  // fd_step: the step (radians, or inflow ratio) of the default central differences.
  explicit TrimEquations(double fd_step = 1e-6) : fd_step_(fd_step) {}
  virtual ~TrimEquations() = default;
  virtual TrimVector Residual(const TrimVector& x) const = 0;
  // dR/dx; default: central differences, (R(x + h e_j) - R(x - h e_j)) / (2 h).
  virtual TrimMatrix Jacobian(const TrimVector& x) const;

 private:
  double fd_step_;
};

// How the trim ended (core/solver_summary.h): kConverged; kNotConverged with
// kIterationLimit or kStalled; kFailed with kNonFinite (residual or Jacobian) or
// kSingularMatrix (Jacobian).
struct TrimResult : SolverSummary {
  double theta0 = 0.0;   // collective, rad
  double theta1c = 0.0;  // lateral cyclic (cos psi), rad
  double theta1s = 0.0;  // longitudinal cyclic (sin psi), rad
  double alpha_R = 0.0;  // hub-plane angle of attack, rad, positive nose up
  double lambda = 0.0;   // inflow ratio, positive down
  int iterations = 0;    // Newton steps taken
  TrimVector residuals = TrimVector::Zero();  // R at the returned point
  std::vector<double> residual_history;       // max |R_i| at each iterate
  // Filled by TrimRigidBlade / TrimPropulsive at the returned point:
  HubLoads hub;
  double weight_coefficient = 0.0;  // C_W = C_T cos(alpha_R) - C_H sin(alpha_R)
  // Rigid blade only (zero otherwise): flapping beta0 + beta1c cos psi + beta1s sin psi.
  double beta0 = 0.0;
  double beta1c = 0.0;
  double beta1s = 0.0;

  // BriefReport() after one line per iterate: the step and max |R_i|.
  std::string FullReport() const;
  TrimVector x() const;
  void set_x(const TrimVector& v);  // the unknowns theta0, theta1c, theta1s, alpha_R, lambda
};

// Damped Newton: x <- x - J^{-1} R, the step halved (up to 30 times) until |R|_2
// decreases; converged when max_i |R_i| <= options.tolerance, within
// options.max_iterations steps. Never throws for non-convergence: see termination, reason.
TrimResult SolveTrim(const TrimEquations& equations, const TrimVector& initial,
                     const TrimOptions& options);

// --- Any hub-load model (e.g. the elastic blade) -------------------------------------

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

// Trims with the hub loads of `hub_loads` (Jacobian by central differences), starting
// from `initial` (e.g. the rigid-blade trim). Throws InputError for an invalid target.
// fd_step: the central-difference step of the Jacobian (larger than the default for hub
// loads that carry the error of an iterative solution).
TrimResult TrimPropulsive(const PropulsiveTrimTarget& target, const HubLoadsFunction& hub_loads,
                          const TrimVector& initial, const TrimOptions& options,
                          double fd_step = 1e-6);

// --- Rigid blade ----------------------------------------------------------------------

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
  double thrust_coefficient = 0.005;  // C_T*, > 0
  double solidity = 0.07;             // sigma = b c / (pi R), > 0
  double lift_slope = 6.283185307179586;  // a, per rad, > 0
  double drag_coefficient = 0.01;     // C_d0, >= 0
  double flat_plate_area = 0.01;      // f / (pi R^2), >= 0
  double lock_number = 5.5;           // gamma = rho a c R^4 / I_b, > 0
  double flap_frequency = 1.125;      // p, rotating, per rev, >= 1
  int blades = 4;                     // b, >= 1 (enters only through sigma here)
  double twist = 0.0;                 // linear twist theta_tw (tip minus root), rad
  double precone = 0.0;               // beta_p, rad (the flap spring's zero)
  HForceModel h_force = HForceModel::kProfileDrag;
  void Validate() const;              // throws InputError naming the field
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

// The rigid-blade propulsive trim at advance ratio mu in [0, 1]. Throws InputError for
// invalid input; non-convergence is reported in the result.
// `initial`, if given, replaces RigidBladeInitialGuess (e.g. the case's [controls]).
TrimResult TrimRigidBlade(const RigidBladeRotor& rotor, double mu,
                          const TrimOptions& options = {}, const TrimVector* initial = nullptr);

}  // namespace rotoraero
