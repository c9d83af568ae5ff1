// The interface between the blade model and a section aerodynamic model.
//
// This is the "implicit" formulation of Celi & Friedmann (1988): the blade model
// computes the section's kinematics numerically from the deformed blade and hands
// them over; the section model returns loads. Nothing outside a SectionModel depends
// on its algebraic form, so another model (an airfoil table, stall, Mach effects)
// drops in by implementing this interface and is chosen in aero/factory.h.
//
// A section model may carry aerodynamic states x_a (dynamic inflow, dynamic stall: issue
// 14): num_states() of them per section, their derivative x_a' = g(x_a, kinematics) from
// StateDerivatives, and their values handed to Loads in SectionKinematics::states. The
// quasi-steady model has none.
//
// Frame: the deformed section frame (xi along the deformed elastic axis, outward;
// eta along the chord, positive towards the leading edge; zeta normal to the chord,
// positive "up" for zero pitch). All quantities nondimensional (R, 1/Omega, m0).
#pragma once

#include "core/autodiff.h"

namespace rotoraero {

// Velocity of the AIR relative to the section, resolved in the deformed section frame,
// at the elastic axis, plus what unsteady/noncirculatory terms need. Scalar T is double
// or Ad (for exact Jacobians).
template <class T>
struct SectionKinematics {
  T u_R;          // radial (spanwise) component
  T u_T;          // chordwise component, positive from leading edge towards trailing edge
                  // (i.e. the usual U_T, air coming at the leading edge)
  T u_P;          // component normal to the chord, positive downward through the section
                  // (the usual U_P: air coming from above gives positive u_P)
  T pitch_rate;   // the section's angular velocity about the elastic axis e_xi in
                  // inertial space: d(theta + phi)/dpsi plus the hub rotation carried
                  // by a coned or flapped section, ~ sin(beta_p + w') (docs/theory.md
                  // Eq. (K1))
  T u_P_dot;      // d(u_P)/dpsi, the total derivative of the section-frame component
                  // (it includes the frame's rotation, e.g. -u_T d(theta)/dpsi), for the
                  // noncirculatory terms
  T pitch_accel;  // d(pitch_rate)/dpsi
  double r;       // spanwise station from the rotation axis (nondimensional)
  // The section's aerodynamic states (SectionModel::num_states() of them); null for a
  // model without states.
  const T* states = nullptr;
};

// Section constants at a station.
struct SectionGeometry {
  double chord;  // c / R
  double x_A;    // aerodynamic centre ahead of the elastic axis, in chords
};

// Loads per unit span acting ON the section, nondimensionalized by m0 Omega^2 R
// (forces) and m0 Omega^2 R^2 (moment), resolved in the deformed section frame.
template <class T>
struct SectionLoads {
  T f_eta;   // along the chord, positive towards the leading edge
  T f_zeta;  // normal to the chord, positive "up"
  T m_xi;    // moment about the elastic axis, positive nose up
  T f_xi;    // along the elastic axis, positive outward (usually 0)
};

class SectionModel {
 public:
  virtual ~SectionModel() = default;
  // air_density = rho R^2 / m0 (rho dimensional), = gamma (I_b / (m0 R^3)) / (a c / R)
  // from the Lock number (AirDensityFromLockNumber, aero/quasi_steady.h); zero gives
  // exactly zero loads. See docs/theory.md, "Section aerodynamics".
  virtual SectionLoads<double> Loads(const SectionKinematics<double>& k, const SectionGeometry& g,
                                     double air_density) const = 0;
  virtual SectionLoads<Ad> Loads(const SectionKinematics<Ad>& k, const SectionGeometry& g,
                                 double air_density) const = 0;

  // Number of aerodynamic states per section. Default: none (quasi-steady).
  virtual int num_states() const { return 0; }
  // Their derivatives d(x_a)/dpsi (num_states() of them) at kinematics `k`, whose
  // `states` points at the current x_a. Default: nothing (no states).
  virtual void StateDerivatives(const SectionKinematics<double>& k, const SectionGeometry& g,
                                double air_density, double* derivatives) const {}
};

// Implements both virtual overloads from one template member `template <class T>
// SectionLoads<T> Compute(const SectionKinematics<T>&, const SectionGeometry&, double)
// const` of the derived class.
template <class Derived>
class SectionModelFrom : public SectionModel {
 public:
  SectionLoads<double> Loads(const SectionKinematics<double>& k, const SectionGeometry& g,
                             double air_density) const override {
    return static_cast<const Derived*>(this)->Compute(k, g, air_density);
  }
  SectionLoads<Ad> Loads(const SectionKinematics<Ad>& k, const SectionGeometry& g,
                         double air_density) const override {
    return static_cast<const Derived*>(this)->Compute(k, g, air_density);
  }
};

}  // namespace rotoraero
