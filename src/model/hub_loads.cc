#include "model/hub_loads.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "core/constants.h"
#include "core/error.h"
#include "fem/gauss.h"

namespace rotoraero {

namespace {

using V3 = std::array<double, 3>;

V3 Cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 Add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 Scale(double s, const V3& a) { return {s * a[0], s * a[1], s * a[2]}; }
// Rotating hub axes to the non-rotating frame: rotation psi about Z (c, s: its cos, sin).
V3 ToFixed(double c, double s, const V3& a) {
  return {c * a[0] - s * a[1], s * a[0] + c * a[1], a[2]};
}
V3 ToFixed(double psi, const V3& a) { return ToFixed(std::cos(psi), std::sin(psi), a); }
V3 Value(const std::array<Jet<double>, 3>& j) { return {j[0].v, j[1].v, j[2].v}; }
// Rate of a rotating-axes vector seen from the non-rotating frame, in rotating axes:
// r' + Z x r (Omega = 1 about Z).
V3 InertialRate(const std::array<Jet<double>, 3>& j) {
  return {j[0].d - j[1].v, j[1].d + j[0].v, j[2].d};
}

// The coefficient vector (C_T, C_H, C_Y, C_Mx, C_My) of a force F and moment M in the
// non-rotating frame (file comment of the header).
HubLoadCoefficients Coefficients(const V3& f, const V3& m) {
  return {.CT = f[2], .CH = f[0], .CY = f[1], .CMx = -m[0], .CMy = m[1]};
}

// At least 4 N_b samples, so the N_b/rev harmonic is resolved (Eq. (H4) needs
// M >= 2 N_b + 1) whatever the number of blades.
int SampleCount(int requested, int blades) { return std::max(requested, 4 * blades); }

}  // namespace

RotorHubLoads RotorLoadsFromSamples(const std::vector<BladeLoadSample>& samples, int blades,
                                    double force_scale, double moment_scale) {
  const int m = static_cast<int>(samples.size());
  ROTORAERO_ASSERT(blades >= 1 && m >= 2 * blades + 1);
  RotorHubLoads out;
  out.available = true;
  out.blades = blades;
  // Harmonic n of one blade's hub load: (1/M) sum_k G(psi_k) e^{-i n psi_k}, with the
  // inertial part -d/dpsi (p, H) -> -i n (p_n, H_n) (Eqs. (H3)-(H4)).
  auto harmonic = [&](int n, V3* fr, V3* fi, V3* mr, V3* mi) {
    std::array<std::complex<double>, 3> f{}, mo{}, p{}, h{};
    for (int k = 0; k < m; ++k) {
      // n = 0: polar(1/m, -0) exactly, without its sincos.
      const std::complex<double> e = n == 0 ? std::complex<double>(1.0 / m, -0.0)
                                            : std::polar(1.0 / m, -2.0 * kPi * n * k / m);
      for (int i = 0; i < 3; ++i) {
        f[i] += samples[k].force[i] * e;
        mo[i] += samples[k].moment[i] * e;
        p[i] += samples[k].momentum[i] * e;
        h[i] += samples[k].angular_momentum[i] * e;
      }
    }
    const std::complex<double> d(0.0, static_cast<double>(n));
    for (int i = 0; i < 3; ++i) {
      const std::complex<double> fn = (f[i] - d * p[i]) * (force_scale * blades);
      const std::complex<double> mn = (mo[i] - d * h[i]) * (moment_scale * blades);
      (*fr)[i] = fn.real();
      (*fi)[i] = fn.imag();
      (*mr)[i] = mn.real();
      (*mi)[i] = mn.imag();
    }
  };
  V3 fr, fi, mr, mi;
  harmonic(0, &fr, &fi, &mr, &mi);
  out.mean = Coefficients(fr, mr);
  // A real load a cos(n psi) + b sin(n psi) has harmonic (a - i b)/2: amplitude 2 |G_n|.
  harmonic(blades, &fr, &fi, &mr, &mi);
  const HubLoadCoefficients re = Coefficients(fr, mr), im = Coefficients(fi, mi);
  auto amp = [](double a, double b) { return 2.0 * std::hypot(a, b); };
  out.vibratory = {.CT = amp(re.CT, im.CT),
                   .CH = amp(re.CH, im.CH),
                   .CY = amp(re.CY, im.CY),
                   .CMx = amp(re.CMx, im.CMx),
                   .CMy = amp(re.CMy, im.CMy)};
  return out;
}

RotorHubLoads ElasticBladeHubLoads(const BladeSystem& system, const PeriodicResponse& response,
                                   int blades, int samples) {
  RotorHubLoads none;
  none.blades = blades;
  const BladeOperator& op = system.blade_operator();
  if (!(op.air_density() > 0.0) || op.aero() == nullptr) {
    none.note = "no air (Lock number 0): the coefficients by rho are undefined";
    return none;
  }
  if (response.empty()) {
    none.note = "no periodic response";
    return none;
  }
  const int n = system.num_coordinates();
  const Mesh& mesh = op.mesh();
  samples = SampleCount(samples, blades);
  std::vector<BladeLoadSample> s(samples);
  std::vector<std::array<Jet<double>, kNumFields>> jets;
  for (int k = 0; k < samples; ++k) {
    const double psi = 2.0 * kPi * k / samples;
    const Eigen::VectorXd q = response.q(psi), qd = response.qdot(psi);
    const Eigen::VectorXd y = q.head(n), yd = q.tail(n), ydd = qd.tail(n);
    system.FieldJets<double>(y, yd, ydd, &jets);
    const std::vector<SectionState> st = op.SectionStates(psi, system.operating_point(), jets);
    V3 f{}, mo{}, p{}, h{};
    for (int g = 0; g < mesh.num_stations(); ++g) {
      const StationProperties& sp = mesh.stations()[g];
      const SectionState& ss = st[g];
      const V3 r = Value(ss.position), exi = Value(ss.e_xi), eeta = Value(ss.e_eta),
               ezeta = Value(ss.e_zeta);
      // Aerodynamic force at the elastic axis and moment about it (Eq. (H6)).
      const V3 fa = Add(Add(Scale(ss.aero.f_xi, exi), Scale(ss.aero.f_eta, eeta)),
                        Scale(ss.aero.f_zeta, ezeta));
      f = Add(f, Scale(sp.weight, fa));
      mo = Add(mo, Scale(sp.weight, Add(Cross(r, fa), Scale(ss.aero.m_xi, exi))));
      // Momentum and angular momentum of the section's mass (Eq. (H7)): points at
      // r + s e_eta + t e_zeta with int dm = m, int s dm = m e_g, int s^2 = m km2^2,
      // int t^2 = m km1^2 (the inertia of the virtual work, model/blade_operator.cc).
      const V3 v0 = InertialRate(ss.position), deta = InertialRate(ss.e_eta),
               dzeta = InertialRate(ss.e_zeta);
      const double wm = sp.weight * sp.mass;
      p = Add(p, Scale(wm, Add(v0, Scale(sp.e_g, deta))));
      V3 hs = Cross(r, v0);
      hs = Add(hs, Scale(sp.e_g, Add(Cross(r, deta), Cross(eeta, v0))));
      hs = Add(hs, Scale(sp.km2_sq, Cross(eeta, deta)));
      hs = Add(hs, Scale(sp.km1_sq, Cross(ezeta, dzeta)));
      h = Add(h, Scale(wm, hs));
    }
    s[k] = {ToFixed(psi, f), ToFixed(psi, mo), ToFixed(psi, p), ToFixed(psi, h)};
  }
  // Loads by m0 Omega^2 R^2 (forces) and m0 Omega^2 R^3 (moments); rho pi R^2 (Omega R)^2
  // = pi (rho R^2 / m0) m0 Omega^2 R^2 (Eq. (H1)).
  const double scale = 1.0 / (kPi * op.air_density());
  return RotorLoadsFromSamples(s, blades, scale, scale);
}

RotorHubLoads RigidFlapHubLoads(const RigidFlap& system, const RotorProperties& rotor,
                                const PeriodicResponse& response, int samples) {
  RotorHubLoads none;
  none.blades = rotor.blades;
  if (response.empty()) {
    none.note = "no periodic response";
    return none;
  }
  const RigidFlapParameters& pr = system.parameters();
  if (!(pr.lock_number > 0.0)) {
    none.note = "no air (Lock number 0): the coefficients by rho are undefined";
    return none;
  }
  const double gamma = pr.lock_number, mu = pr.mu, a = rotor.lift_slope;
  const double delta = rotor.drag_coefficient / a;
  const double p2 = pr.flap_frequency * pr.flap_frequency;
  const GaussRule rule = GaussLegendre(4);  // exact: the integrands are cubic in r
  samples = SampleCount(samples, rotor.blades);
  std::vector<BladeLoadSample> s(samples);
  Eigen::MatrixXd q_at;
  if (response.q_at) {
    std::vector<double> azimuths(samples);
    for (int k = 0; k < samples; ++k) azimuths[k] = 2.0 * kPi * k / samples;
    response.q_at(azimuths, &q_at);
  }
  for (int k = 0; k < samples; ++k) {
    const double psi = 2.0 * kPi * k / samples;
    Eigen::VectorXd q;
    if (!response.q_at) q = response.q(psi);
    const double beta = response.q_at ? q_at(0, k) : q(0);
    const double dbeta = response.q_at ? q_at(1, k) : q(1);
    const double sp = std::sin(psi), cp = std::cos(psi);
    const double theta0 = pr.theta0 + pr.theta1c * cp + pr.theta1s * sp;
    // Section loads by rho a c (Omega R)^2 per unit span r [Johnson 1980, Sec. 5.2]:
    // F_z = (theta u_T^2 - u_P u_T)/2 (normal to the blade), F_x = (theta u_P u_T -
    // u_P^2 + delta u_T^2)/2 (in-plane, against the rotation), F_r = -beta F_z (outward).
    double fz = 0.0, fx = 0.0;
    for (size_t i = 0; i < rule.points.size(); ++i) {
      const double r = rule.points[i], w = rule.weights[i];
      const double ut = r + mu * sp, upv = pr.inflow + r * dbeta + mu * beta * cp;
      const double th = theta0 + pr.twist * r;
      fz += w * 0.5 * (th * ut * ut - upv * ut);
      fx += w * 0.5 * (th * upv * ut - upv * upv + delta * ut * ut);
    }
    const double fr = -beta * fz;
    // Rotating axes (radial, direction of rotation, up) to the non-rotating frame.
    const V3 force = ToFixed(cp, sp, {fr, -fx, fz});
    // Flap-spring moment on the hub, K_beta beta about -e_psi, by rho a c (Omega R)^2 R^2:
    // K_beta = (p^2 - 1) I_b Omega^2 and I_b = rho a c R^4 / gamma.
    const V3 moment = ToFixed(cp, sp, {0.0, -(p2 - 1.0) * beta / gamma, 0.0});
    // Momentum of a uniform blade: first mass moment S_b = 3 I_b / (2 R), centre-of-mass
    // direction u = (cos beta, 0, sin beta) in rotating axes; p = S_b d/dpsi (R(psi) u).
    const double sb = 1.5 / gamma;
    const V3 momentum = ToFixed(
        cp, sp, {sb * (-std::sin(beta) * dbeta), sb * std::cos(beta), sb * std::cos(beta) * dbeta});
    s[k] = {force, moment, momentum, {0.0, 0.0, 0.0}};
  }
  // sigma a F per blade is N_b times this blade's share (Eq. (H8)).
  const double scale = rotor.solidity * a / rotor.blades;
  return RotorLoadsFromSamples(s, rotor.blades, scale, scale);
}

}  // namespace rotoraero
