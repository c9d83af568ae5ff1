#include "model/rigid_rotor.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/autodiff.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"

namespace rotoraero {

namespace {

void Require(bool ok, const std::string& field, const std::string& range, double value) {
  if (!ok) throw InputError("trim: " + field + " must be " + range + ", got " + Num(value));
}

template <class T>
struct RigidEvaluation {
  HubLoadsT<T> hub;  // hub moments as in RigidBladeHubLoads
  T beta0, beta1c, beta1s;
};

// Closed-form first-harmonic rigid flapping and rotor force coefficients [Johnson 1980,
// Helicopter Theory, Ch. 5], for u_T = r + mu sin psi, u_P = lambda + r beta' +
// mu beta cos psi, F_z/(rho a c (Omega R)^2) = (theta u_T^2 - u_P u_T)/2,
// F_x/(rho a c (Omega R)^2) = (theta u_P u_T - u_P^2 + (C_d0/a) u_T^2)/2, F_r = -beta F_z,
// integrated over r in [0, 1] and averaged over psi (derivation: docs/theory.md).
template <class T>
RigidEvaluation<T> EvaluateRigid(const RigidBladeRotor& rotor, double mu, const TrimVectorT<T>& x) {
  const T& th0 = x(kTrimTheta0);
  const T& th1c = x(kTrimTheta1c);
  const T& th1s = x(kTrimTheta1s);
  const T& lam = x(kTrimLambda);
  const double tw = rotor.twist;
  const double gamma = rotor.lock_number;
  const double p2 = rotor.flap_frequency * rotor.flap_frequency;
  const double sa = rotor.solidity * rotor.lift_slope;
  const double delta = rotor.drag_coefficient / rotor.lift_slope;
  const double mu2 = mu * mu;

  RigidEvaluation<T> e;
  // Coning: p^2 beta0 = gamma M_0 + (p^2 - 1) beta_p.
  const T m0 = -lam / 6.0 + (mu / 6.0) * th1s + ((1.0 + mu2) / 8.0) * th0 + (0.1 + mu2 / 12.0) * tw;
  e.beta0 = (gamma * m0 + (p2 - 1.0) * rotor.precone) / p2;
  // First harmonics: (p^2 - 1) beta1c = gamma M_1c, (p^2 - 1) beta1s = gamma M_1s with
  //   M_1c = (1/8 + mu^2/16)(theta1c - beta1s) - mu beta0 / 6,
  //   M_1s = (1/8 - mu^2/16) beta1c + (1/8 + 3 mu^2/16) theta1s
  //          + mu (theta0/3 + theta_tw/4 - lambda/4).
  const double a00 = p2 - 1.0;
  const double a01 = gamma * (0.125 + mu2 / 16.0);
  const double a10 = -gamma * (0.125 - mu2 / 16.0);
  const double a11 = p2 - 1.0;
  const T rhs0 = gamma * ((0.125 + mu2 / 16.0) * th1c - (mu / 6.0) * e.beta0);
  const T rhs1 =
      gamma * (mu * (th0 / 3.0 + tw / 4.0 - lam / 4.0) + (0.125 + 3.0 * mu2 / 16.0) * th1s);
  const double det = a00 * a11 - a01 * a10;
  e.beta1c = (a11 * rhs0 - a01 * rhs1) / det;
  e.beta1s = (a00 * rhs1 - a10 * rhs0) / det;

  const T& b0 = e.beta0;
  const T& b1c = e.beta1c;
  const T& b1s = e.beta1s;
  const T ct =
      -lam / 4.0 + (mu / 4.0) * th1s + (1.0 / 6.0 + mu2 / 4.0) * th0 + ((1.0 + mu2) / 8.0) * tw;
  const T ch_full = (mu / 8.0) * b0 * b0 + b0 * b1s / 12.0 - b0 * th1c / 12.0 +
                    (mu / 8.0) * b1c * b1c + (3.0 / 8.0) * b1c * lam + (delta * mu / 4.0) +
                    th0 * (-b1c / 6.0 + lam * (mu / 4.0)) + th1s * (-b1c * (mu / 8.0) + lam / 8.0) +
                    tw * (-b1c / 8.0 + lam * (mu / 8.0));
  e.hub.thrust = sa * ct;
  e.hub.h_force =
      (rotor.h_force == HForceModel::kBladeElement) ? T(sa * ch_full) : T(sa * delta * mu / 4.0);
  e.hub.pitch_moment = (-sa * (p2 - 1.0) / (2.0 * gamma)) * b1c;
  e.hub.roll_moment = (-sa * (p2 - 1.0) / (2.0 * gamma)) * b1s;
  return e;
}

// Rigid-blade residual with the moment rows divided by (p^2 - 1) (see the header).
template <class T>
TrimVectorT<T> RigidResidual(const RigidBladeRotor& rotor, double mu, const TrimVectorT<T>& x) {
  RigidEvaluation<T> e = EvaluateRigid(rotor, mu, x);
  const double k = -rotor.solidity * rotor.lift_slope / (2.0 * rotor.lock_number);
  e.hub.pitch_moment = k * e.beta1c;
  e.hub.roll_moment = k * e.beta1s;
  const PropulsiveTrimTarget target{mu, rotor.thrust_coefficient, rotor.flat_plate_area};
  return PropulsiveTrimResidual(target, x, e.hub);
}

}  // namespace

void RigidBladeRotor::Validate() const {
  Require(std::isfinite(thrust_coefficient) && thrust_coefficient > 0.0, "C_T", "finite and > 0",
          thrust_coefficient);
  Require(std::isfinite(solidity) && solidity > 0.0, "sigma", "finite and > 0", solidity);
  Require(std::isfinite(lift_slope) && lift_slope > 0.0, "lift slope a", "finite and > 0",
          lift_slope);
  Require(std::isfinite(drag_coefficient) && drag_coefficient >= 0.0, "C_d0", "finite and >= 0",
          drag_coefficient);
  Require(std::isfinite(flat_plate_area) && flat_plate_area >= 0.0, "f/(pi R^2)", "finite and >= 0",
          flat_plate_area);
  Require(std::isfinite(lock_number) && lock_number > 0.0, "Lock number gamma", "finite and > 0",
          lock_number);
  Require(std::isfinite(flap_frequency) && flap_frequency >= 1.0, "flap frequency p",
          ">= 1 per rev (a rigid blade with a flap spring)", flap_frequency);
  Require(blades >= 1, "blades", ">= 1", blades);
  Require(std::isfinite(twist), "twist", "finite", twist);
  Require(std::isfinite(precone) && std::abs(precone) < 0.5 * kPi, "precone",
          "in (-pi/2, pi/2) rad", precone);
}

RigidBladeRotor RigidBladeRotorFromCase(const RotorProperties& rotor, double flap_frequency) {
  RigidBladeRotor r;
  r.thrust_coefficient = rotor.thrust_coefficient;
  r.solidity = rotor.solidity;
  r.lift_slope = rotor.lift_slope;
  r.drag_coefficient = rotor.drag_coefficient;
  r.flat_plate_area = rotor.flat_plate_area;
  r.lock_number = rotor.lock_number;
  r.flap_frequency = flap_frequency;
  r.blades = rotor.blades;
  return r;
}

HubLoads RigidBladeHubLoads(const RigidBladeRotor& rotor, double mu, const TrimVector& x,
                            RigidBladeFlapping* flapping) {
  const RigidEvaluation<double> e = EvaluateRigid(rotor, mu, x);
  if (flapping != nullptr) *flapping = {e.beta0, e.beta1c, e.beta1s};
  return e.hub;
}

RigidBladeTrimEquations::RigidBladeTrimEquations(const RigidBladeRotor& rotor, double mu)
    : rotor_(rotor), mu_(mu) {
  rotor_.Validate();
  Require(std::isfinite(mu) && mu >= 0.0 && mu <= 1.0, "mu", "in [0, 1]", mu);
}

TrimVector RigidBladeTrimEquations::Residual(const TrimVector& x) const {
  return RigidResidual(rotor_, mu_, x);
}

TrimMatrix RigidBladeTrimEquations::Jacobian(const TrimVector& x) const {
  static_assert(kTrimSize <= kAdChunk, "the trim unknowns must fit one AD chunk");
  TrimVectorT<Ad> xa;
  for (int i = 0; i < kTrimSize; ++i) {
    xa(i) = Ad(x(i), kAdChunk, i);
  }
  const TrimVectorT<Ad> ra = RigidResidual(rotor_, mu_, xa);
  TrimMatrix j;
  for (int i = 0; i < kTrimSize; ++i) {
    j.row(i) = ra(i).derivatives().head<kTrimSize>().transpose();
  }
  return j;
}

TrimVector RigidBladeInitialGuess(const RigidBladeRotor& rotor, double mu) {
  const double ct = rotor.thrust_coefficient;
  const double sa = rotor.solidity * rotor.lift_slope;
  const double mu2 = mu * mu;
  // Propulsive force ~ drag + profile H-force, small angles.
  double alpha =
      -(0.5 * rotor.flat_plate_area * mu2 + rotor.solidity * rotor.drag_coefficient * mu / 4.0) /
      ct;
  alpha = std::clamp(alpha, -1.2, 1.2);
  const double lambda = GlauertInflow(ct, mu, alpha);
  TrimVector x;
  x << 0.0, 0.0, 0.0, alpha, lambda;
  // Two sweeps of: collective from C_T, cyclic from beta1c = beta1s = 0.
  for (int sweep = 0; sweep < 2; ++sweep) {
    x(kTrimTheta0) = (ct / sa + lambda / 4.0 - (mu / 4.0) * x(kTrimTheta1s) -
                      ((1.0 + mu2) / 8.0) * rotor.twist) /
                     (1.0 / 6.0 + mu2 / 4.0);
    RigidBladeFlapping f;
    RigidBladeHubLoads(rotor, mu, x, &f);
    x(kTrimTheta1c) = (mu / 6.0) * f.beta0 / (0.125 + mu2 / 16.0);
    x(kTrimTheta1s) = -mu * (x(kTrimTheta0) / 3.0 + rotor.twist / 4.0 - lambda / 4.0) /
                      (0.125 + 3.0 * mu2 / 16.0);
  }
  return x;
}

}  // namespace rotoraero
