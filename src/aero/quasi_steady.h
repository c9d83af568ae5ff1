// Quasi-steady strip theory: Greenberg's (1947) unsteady thin-airfoil theory with the
// lift-deficiency function C(k) = 1, circulatory and noncirculatory terms, a constant
// profile drag C_d0 and a constant moment C_m0 about the aerodynamic centre. No stall,
// no compressibility, no radial-flow effects (f_xi = 0). The equations, their sources
// and the sign conventions are in docs/theory.md, section "Section aerodynamics".
//
// All quantities are nondimensional (lengths by R, time by 1/Omega, mass per length by
// m0). With b = c/2 the semichord, d = c (1/2 - x_A) the distance of the 3/4-chord point
// behind the elastic axis (EA) and e = c (x_A - 1/4) that of the EA behind mid-chord,
// and rho = air_density = rho_dim R^2 / m0:
//
//   w     = u_P - d theta'                       (downwash at 3/4 chord)
//   L_c   = -(rho a c / 2) u_T w                 (circulatory lift)
//   L_nc  = -rho pi b^2 (u_P' + e theta'')        (apparent-mass lift, at mid-chord)
//   M_nc  = -rho pi b^2 [e (u_P' + e theta'') + (b/2) u_T theta' + (b^2/8) theta'']
//   D     = (rho c / 2) C_d0 u_T |u_T|
//
//   f_zeta = L_c + L_nc,  f_eta = (rho a c / 2) w^2 - D,
//   m_xi   = (rho c^2 / 2) C_m0 u_T^2 + x_A c L_c + M_nc,  f_xi = 0
//
// (small-angle forms, AngleForm::kSmallAngle). AngleForm::kExact resolves the lift
// a alpha U^2 rho c / 2, alpha = atan2(-w, u_T), and the drag exactly along and normal
// to the relative wind (u_T, w). Both are written for u_T >= 0; in reversed flow
// (u_T < 0) the loads are those of the mirror-image section, whose leading edge is the
// geometric trailing edge (aerodynamic centre at the 3/4 chord, downwash at the 1/4
// chord), so that the circulatory loads carry |u_T| (docs/theory.md Eq. (A15r)).
//
// References: [Greenberg 1947] NACA TN 1326; [Theodorsen 1935] NACA Report 496;
// [Bisplinghoff et al. 1955] Aeroelasticity, Ch. 5; see docs/references.md.
#pragma once

#include "aero/section_model.h"

namespace rotoraero {

enum class AngleForm {
  kSmallAngle,  // loads to second order in the angle of attack (default)
  kExact,       // loads resolved exactly along/normal to the relative wind (u_T > 0)
};

struct QuasiSteadyOptions {
  AngleForm angles = AngleForm::kSmallAngle;
  bool noncirculatory = true;  // include the apparent-mass terms L_nc, M_nc
};

class QuasiSteadyAero : public SectionModelFrom<QuasiSteadyAero> {
 public:
  // lift_slope a [1/rad], > 0; drag_coefficient C_d0 >= 0; moment_coefficient C_m0
  // about the aerodynamic centre, positive nose up. Throws InputError if out of range.
  QuasiSteadyAero(double lift_slope, double drag_coefficient, double moment_coefficient,
                  const QuasiSteadyOptions& options = {});

  // Loads on the section (see SectionLoads) for air_density = rho R^2 / m0 >= 0.
  template <class T>
  SectionLoads<T> Compute(const SectionKinematics<T>& k, const SectionGeometry& g,
                          double air_density) const;

  double lift_slope() const { return a_; }
  double drag_coefficient() const { return cd0_; }
  double moment_coefficient() const { return cm0_; }
  const QuasiSteadyOptions& options() const { return options_; }

 private:
  template <class T>
  SectionLoads<T> ComputeForward(const SectionKinematics<T>& k, const SectionGeometry& g,
                                 double air_density) const;

  double a_;
  double cd0_;
  double cm0_;
  QuasiSteadyOptions options_;
};

// The nondimensional air density rho R^2 / m0 of a blade with Lock number
// gamma = rho a c R^4 / I_b:  rho R^2 / m0 = gamma * flap_inertia / (a * chord), where
// flap_inertia = I_b / (m0 R^3) = int_0^1 (m/m0) r^2 dr (1/3 for a uniform blade) and
// chord = c / R. Throws InputError unless gamma >= 0, a > 0, chord > 0, flap_inertia > 0.
double AirDensityFromLockNumber(double lock_number, double lift_slope, double chord,
                                double flap_inertia);

}  // namespace rotoraero
