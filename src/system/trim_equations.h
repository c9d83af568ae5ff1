// The model-solver contract of the trim (solve/trim.h): the five trim unknowns, the
// rotor hub loads the trim equations balance, and the equations R(x) = 0 as the Newton
// solver sees them. The equations themselves are physics (model/propulsive_trim.h,
// model/rigid_rotor.h, analysis/trim.h).
//
// Unknowns, in this order: x = [theta0, theta1c, theta1s, alpha_R, lambda] (collective,
// lateral and longitudinal cyclic, hub-plane angle of attack positive nose up, inflow
// ratio positive down; docs/theory.md, "Propulsive trim").
#pragma once

#include <Eigen/Core>

namespace rotoraero {

enum TrimIndex { kTrimTheta0 = 0, kTrimTheta1c, kTrimTheta1s, kTrimAlphaR, kTrimLambda };
inline constexpr int kTrimSize = 5;
template <class T>
using TrimVectorT = Eigen::Matrix<T, kTrimSize, 1>;
using TrimVector = TrimVectorT<double>;
using TrimMatrix = Eigen::Matrix<double, kTrimSize, kTrimSize>;

// Rotor hub loads as coefficients in hub (shaft) axes, by rho pi R^2 (Omega R)^2
// (forces) and rho pi R^3 (Omega R)^2 (moments); frame in model/propulsive_trim.h.
template <class T>
struct HubLoadsT {
  T thrust{0.0};        // C_T, along the shaft, up
  T h_force{0.0};       // C_H, in the hub plane, aft
  T pitch_moment{0.0};  // C_My, nose up
  T roll_moment{0.0};   // C_Mx, advancing side down
};
using HubLoads = HubLoadsT<double>;

// The trim equations as the Newton solver sees them.
class TrimEquations {
 public:
  // fd_step: the step (radians, or inflow ratio) of the default central differences.
  explicit TrimEquations(double fd_step = 1e-6) : fd_step_(fd_step) {}
  virtual ~TrimEquations() = default;
  virtual TrimVector Residual(const TrimVector& x) const = 0;
  // dR/dx; default: central differences, (R(x + h e_j) - R(x - h e_j)) / (2 h).
  virtual TrimMatrix Jacobian(const TrimVector& x) const;
  // dR/dx where R(x) = r is known (the solver's call): default Jacobian(x); equations
  // may use r, e.g. for forward differences.
  virtual TrimMatrix JacobianAt(const TrimVector& x, const TrimVector& r) const;

 private:
  double fd_step_;
};

}  // namespace rotoraero
