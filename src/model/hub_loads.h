// Rotor hub loads from a blade's converged periodic response: the mean loads C_T, C_H,
// C_Y, C_Mx, C_My and the amplitudes of their N_b/rev harmonics (docs/theory.md,
// "Hub loads", Eqs. (H1)-(H8)).
//
// Each blade transmits to the hub the applied (aerodynamic) loads on it minus the rate
// of change of its momentum: F = F_a - dp/dt, M = M_a - dH/dt about the rotor centre,
// all in the non-rotating frame (Eq. (H2)). The blades are identical and equally spaced,
// so the rotor load is N_b times the harmonics n = 0, N_b, 2 N_b, ... of one blade's
// load as a function of its azimuth (Eq. (H4)): the mean is N_b times the blade's mean,
// to which inertia contributes nothing (p, H periodic), and the N_b/rev load is N_b
// times its N_b-th harmonic. Harmonics by the discrete Fourier transform of equally
// spaced samples, d/dpsi -> i n (exact for the trigonometric interpolant).
//
// Frame (as the trim, model/propulsive_trim.h): X aft (psi = 0 downstream), Y towards the
// advancing side (psi = 90 deg), Z up along the shaft; C_T = F_Z, C_H = F_X, C_Y = F_Y,
// C_My = M_Y (nose up), C_Mx = -M_X (advancing side down). Forces by
// rho pi R^2 (Omega R)^2, moments by rho pi R^3 (Omega R)^2 (Eq. (H1)).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "blade/blade.h"
#include "model/blade_system.h"
#include "model/rigid_flap.h"

namespace rotoraero {

// A periodic response of the model, q(psi) and q'(psi) (e.g. the quasilinearization's,
// solve/quasilinearization.h); empty functions: there is none.
struct PeriodicResponse {
  std::function<Eigen::VectorXd(double psi)> q, qdot;
  // Optional: column j is q(psi[j]), the same numbers as q (fewer calls).
  std::function<void(const std::vector<double>& psi, Eigen::MatrixXd* q)> q_at;
  bool empty() const { return !q || !qdot; }
};

struct HubLoadCoefficients {
  double CT = 0.0, CH = 0.0, CY = 0.0, CMx = 0.0, CMy = 0.0;
};

struct RotorHubLoads {
  bool available = false;  // false: no air (coefficients undefined) or no response
  std::string note;        // why not available
  int blades = 0;
  HubLoadCoefficients mean;       // azimuthal means
  HubLoadCoefficients vibratory;  // amplitudes sqrt(c^2 + s^2) of the N_b/rev harmonics
};

// One blade at its azimuth psi, in the non-rotating frame, in the units of `scale`
// below: applied force and moment about the rotor centre (without inertia), momentum
// and angular momentum about the rotor centre (d/dpsi of them is the inertial load).
struct BladeLoadSample {
  std::array<double, 3> force{}, moment{}, momentum{}, angular_momentum{};
};

// Rotor hub loads from `samples` of one blade at psi_k = 2 pi k / M (M >= 2 N_b + 1),
// times `force_scale` (forces) and `moment_scale` (moments) to coefficients (Eqs.
// (H2)-(H5)).
RotorHubLoads RotorLoadsFromSamples(const std::vector<BladeLoadSample>& samples, int blades,
                                    double force_scale, double moment_scale);

// The elastic blade (Eqs. (H6)-(H7)): aerodynamic section loads from the blade operator's
// own section model at the deformed kinematics (BladeOperator::SectionStates); momentum
// of the section's mass distribution (centre of mass at e_g along the chord, second
// moments km1^2, km2^2, as the inertia of the virtual work). `samples` azimuths (at
// least 4 N_b are taken).
RotorHubLoads ElasticBladeHubLoads(const BladeSystem& system, const PeriodicResponse& response,
                                   int blades, int samples = 128);

// The rigid flapping blade of model/rigid_flap.h (Eq. (H8)): the strip-theory section
// loads of its flap equation (lift slope and solidity of `rotor`, profile drag C_d0),
// hub moment = flap-spring moment (p^2 - 1) I_b Omega^2 beta, inertia of a uniform blade
// (first mass moment 3 I_b / (2 R)). `samples` azimuths (at least 4 N_b are taken).
RotorHubLoads RigidFlapHubLoads(const RigidFlap& system, const RotorProperties& rotor,
                                const PeriodicResponse& response, int samples = 128);

}  // namespace rotoraero
