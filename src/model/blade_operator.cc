#include "model/blade_operator.h"

#include <algorithm>
#include <cmath>

#include "core/phase_timer.h"

namespace rotoraero {

namespace {

template <class T>
using Vec3 = std::array<Jet<T>, 3>;

// Inertial acceleration, in blade axes, of a point whose blade-axes position jets are
// `p` (plus the hub offset `e` along X for points, 0 for frame vectors): the hub frame
// rotates at Omega = 1 about Z, the blade axes are preconed by beta about -Y.
//   a_H = r'' + 2 Z x r' + Z x (Z x r)   (Celi & Friedmann: inertia by D'Alembert)
template <class T>
std::array<T, 3> Acceleration(const Vec3<T>& p, double e, double cb, double sb) {
  // Hub-frame jets.
  Jet<T> rx = cb * p[0] - sb * p[2];
  rx.v = rx.v + e;
  const Jet<T>& ry = p[1];
  Jet<T> rz = sb * p[0] + cb * p[2];
  T ax = rx.dd - 2.0 * ry.d - rx.v;
  T ay = ry.dd + 2.0 * rx.d - ry.v;
  T az = rz.dd;
  return {cb * ax + sb * az, ay, -sb * ax + cb * az};
}

template <class T>
T Dot3(const std::array<T, 3>& a, const std::array<T, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <class T>
std::array<T, 3> Values(const Vec3<T>& a) {
  return {a[0].v, a[1].v, a[2].v};
}

// Section frame R = Rz(a) Ry(-b) Rx(t) and its partial derivatives, as jets.
template <class T>
struct Frame {
  Vec3<T> e_xi, e_eta, e_zeta;
  std::array<T, 3> deta_da, deta_db, dzeta_da, dzeta_db;  // values only
};

template <class T>
Frame<T> SectionFrame(const Jet<T>& a, const Jet<T>& b, const Jet<T>& t) {
  Jet<T> sa, ca, sb, cb, st, ct;
  SinCos(a, &sa, &ca);
  SinCos(b, &sb, &cb);
  SinCos(t, &st, &ct);
  Frame<T> f;
  const Jet<T> casb = ca * sb, sasb = sa * sb;
  f.e_xi = {ca * cb, sa * cb, sb};
  f.e_eta = {-(casb * st) - sa * ct, -(sasb * st) + ca * ct, cb * st};
  f.e_zeta = {-(casb * ct) + sa * st, -(sasb * ct) - ca * st, cb * ct};
  const T& Sa = sa.v;
  const T& Ca = ca.v;
  const T& Sb = sb.v;
  const T& Cb = cb.v;
  const T& St = st.v;
  const T& Ct = ct.v;
  f.deta_da = {Sa * Sb * St - Ca * Ct, -(Ca * Sb * St) - Sa * Ct, T(0.0)};
  f.deta_db = {-(Ca * Cb * St), -(Sa * Cb * St), -(Sb * St)};
  f.dzeta_da = {Sa * Sb * Ct + Ca * St, -(Ca * Sb * Ct) + Sa * St, T(0.0)};
  f.dzeta_db = {-(Ca * Cb * Ct), -(Sa * Cb * Ct), -(Sb * Ct)};
  return f;
}

// The section's angular velocity about its own axis e_xi, with its rate (value and
// first derivative): the frame rates of R = Rz(a) Ry(-b) Rx(t) about e_xi, t' + a' sin b
// (the Ry rate axis is normal to e_xi), plus the hub rotation Z = sin(beta_p) e_x +
// cos(beta_p) e_z carried by the frame, Z . e_xi ~ sin(beta_p + w'). docs/theory.md Eq. (K1).
template <class T>
Jet<T> SectionSpin(const Jet<T>& t, const Jet<T>& a, const Frame<T>& fr, double cbt, double sbt) {
  const Jet<T>& x0 = fr.e_xi[0];
  const Jet<T>& sb = fr.e_xi[2];
  Jet<T> w;
  w.v = t.d + a.d * sb.v + sbt * x0.v + cbt * sb.v;
  w.d = t.dd + a.dd * sb.v + a.d * sb.d + sbt * x0.d + cbt * sb.d;
  return w;
}

template <class T>
Jet<T> Pitch(double psi, const OperatingPoint& op, double twist, const Jet<T>& phi) {
  double c = std::cos(psi), s = std::sin(psi);
  Jet<T> th;
  th.v = T(op.theta0 + twist + op.theta1c * c + op.theta1s * s) + phi.v;
  th.d = T(-op.theta1c * s + op.theta1s * c) + phi.d;
  th.dd = T(-op.theta1c * c - op.theta1s * s) + phi.dd;
  return th;
}

// Foreshortening u = -int_0^x [(v'^2 + w'^2)/2 + kA^2 (theta_tw' phi' + phi'^2/2)] at
// every station, as jets: the inextensibility of the mean axial fibre, which the twist
// of the off-axis fibres shortens (docs/theory.md Eq. (S4), Hodges & Dowell 1974).
template <class T>
std::vector<Jet<T>> Foreshortening(const Mesh& mesh,
                                   const std::vector<std::array<Jet<T>, kNumFields>>& fields) {
  const int ns = mesh.num_stations();
  std::vector<Jet<T>> u(ns);
  std::vector<Jet<T>> integrand(ns);
  for (int g = 0; g < ns; ++g) {
    const auto& f = fields[g];
    const auto& st = mesh.stations()[g];
    integrand[g] = -0.5 * (f[kV1] * f[kV1] + f[kW1] * f[kW1]);
    if (st.kA_sq != 0.0) {
      Jet<T> trapeze = st.twist_rate * f[kPhi1] + 0.5 * (f[kPhi1] * f[kPhi1]);
      integrand[g] = integrand[g] - st.kA_sq * trapeze;
    }
  }
  const Eigen::MatrixXd& in = mesh.inboard_integral();
  for (int g = 0; g < ns; ++g)
    for (int h = 0; h < ns; ++h) {
      double wgh = in(g, h);
      if (wgh == 0.0) continue;
      u[g].v = u[g].v + wgh * integrand[h].v;
      u[g].d = u[g].d + wgh * integrand[h].d;
      u[g].dd = u[g].dd + wgh * integrand[h].dd;
    }
  return u;
}

// The air velocity relative to the section at station g, hub axes, with its psi-derivative:
// (vx, vx', vy, vy', vz, vz'), from the jets of the foreshortening u and of v and w; `inflow`
// as in BladeOperator::Coefficients. Affine in u, v, w and the inflow states
// (BladeOperator::CoefficientJacobian).
template <class T>
using AirVelocity = std::array<T, 6>;

template <class T>
AirVelocity<T> AirVelocityOf(const Mesh& mesh, double psi, const OperatingPoint& op, int g,
                             const Jet<T>& u, const Jet<T>& v, const Jet<T>& w,
                             const std::array<T, 3>* inflow) {
  const auto& st = mesh.stations()[g];
  const double cbt = std::cos(mesh.precone()), sbt = std::sin(mesh.precone());
  const double e = mesh.root_offset();
  // Elastic-axis position in hub axes and its rate.
  Jet<T> px = u;
  px.v = px.v + st.x;
  Jet<T> rx = cbt * px - sbt * w;
  rx.v = rx.v + e;
  const Jet<T>& ry = v;
  Jet<T> rz = sbt * px + cbt * w;
  // Wind W = (mu cos psi, -mu sin psi, -lambda(r, psi)), section velocity r' + Z x r,
  // with lambda(r, psi) of docs/theory.md Eq. (I1) at the undeformed radius.
  const double cp = std::cos(psi), sp = std::sin(psi);
  const double r_disc = e + cbt * st.x;
  AirVelocity<T> a;
  a[0] = op.mu * cp - (rx.d - ry.v);
  a[1] = -op.mu * sp - (rx.dd - ry.d);
  a[2] = -op.mu * sp - (ry.d + rx.v);
  a[3] = -op.mu * cp - (ry.dd + rx.d);
  a[4] = T(-op.lambda) - rz.d;
  a[5] = -rz.dd;
  if (op.lambda_c != 0.0 || op.lambda_s != 0.0) {
    // The explicit psi dependence of the inflow enters u_P' (Eq. (I1)).
    a[4] = a[4] - r_disc * (op.lambda_c * cp + op.lambda_s * sp);
    a[5] = a[5] - r_disc * (op.lambda_s * cp - op.lambda_c * sp);
  }
  if (inflow) {
    // Inflow states (Eq. (I6)); their own rate is left out of u_P' (docs/theory.md).
    const std::array<T, 3>& d = *inflow;
    a[4] = a[4] - (d[0] + r_disc * (d[1] * cp + d[2] * sp));
    a[5] = a[5] - r_disc * (d[2] * cp - d[1] * sp);
  }
  return a;
}

// Section aerodynamic kinematics at station g from the air velocity `air` (AirVelocityOf),
// its pitch `theta`, the jet of v' and its frame `fr` (computed once per station by
// BladeOperator::Coefficients).
template <class T>
SectionKinematics<T> AeroKinematicsOf(const Mesh& mesh, int g, const AirVelocity<T>& air,
                                      const Jet<T>& theta, const Jet<T>& v1, const Frame<T>& fr) {
  const auto& st = mesh.stations()[g];
  const double cbt = std::cos(mesh.precone()), sbt = std::sin(mesh.precone());
  const double r_disc = mesh.root_offset() + cbt * st.x;
  const Jet<T> vx{air[0], air[1]}, vy{air[2], air[3]}, vz{air[4], air[5]};
  // To blade axes.
  Jet<T> bx = cbt * vx + sbt * vz, by = vy, bz = -sbt * vx + cbt * vz;
  // Only the value and first derivative of these products are used (the operations of
  // the jet products, without the second derivative).
  auto dot = [&](const Vec3<T>& e3) {
    Jet<T> r;
    r.v = bx.v * e3[0].v + by.v * e3[1].v + bz.v * e3[2].v;
    r.d = (bx.d * e3[0].v + bx.v * e3[0].d) + (by.d * e3[1].v + by.v * e3[1].d) +
          (bz.d * e3[2].v + bz.v * e3[2].d);
    return r;
  };
  Jet<T> ur = dot(fr.e_xi), ut = -dot(fr.e_eta), up = -dot(fr.e_zeta);
  SectionKinematics<T> k;
  k.u_R = ur.v;
  k.u_T = ut.v;
  k.u_P = up.v;
  k.u_P_dot = up.d;
  Jet<T> spin = SectionSpin(theta, v1, fr, cbt, sbt);
  k.pitch_rate = spin.v;
  k.pitch_accel = spin.d;
  k.r = r_disc;
  return k;
}

// The inertial acceleration of station g's elastic-axis point (Acceleration) from the jets
// of its foreshortening u and of v and w: affine in them.
template <class T>
std::array<T, 3> PointAcceleration(const Mesh& mesh, int g, const Jet<T>& u, const Jet<T>& v,
                                   const Jet<T>& w) {
  Vec3<T> rho0 = {u, v, w};
  rho0[0].v = rho0[0].v + mesh.stations()[g].x;
  return Acceleration(rho0, mesh.root_offset(), std::cos(mesh.precone()), std::sin(mesh.precone()));
}

bool Aerodynamic(const OperatorTerms& terms, const SectionModel* aero, double air_density) {
  return terms.aerodynamic && aero && air_density > 0.0;
}

// The elastic terms of a station, from its pitch theta + phi, w', v'', w'' and phi' (values).
template <class T>
void AddElastic(const StationProperties& st, const T& theta, const T& w1, const T& v2, const T& w2,
                const T& phi1, std::array<T, kNumFields>* coeffs) {
  using std::cos;
  using std::sin;
  auto& c = *coeffs;
  const T s = sin(theta), co = cos(theta);
  const T sw1 = sin(w1);
  T k1 = w2 * co - v2 * s;                // flapwise curvature (EI_flap)
  T k2 = v2 * co + w2 * s;                // chordwise curvature (EI_lag)
  T kx = ElasticTwistRate(phi1, v2, w1);  // Eq. (S3)
  T m1 = st.EI_flap * k1, m2 = st.EI_lag * k2, mx = st.GJ * kx;
  // d kappa_x = dphi' + sin w' dv'' + v'' cos w' dw'.
  c[kV2] = c[kV2] - (-(m1 * s) + m2 * co) - mx * sw1;
  c[kW2] = c[kW2] - (m1 * co + m2 * s);
  c[kW1] = c[kW1] - mx * v2 * cos(w1);
  c[kPhi1] = c[kPhi1] - mx;
  c[kPhi] = c[kPhi] + (st.EI_flap - st.EI_lag) * k1 * k2;
}

// The terms of station g (BladeOperator::Coefficients without the tension): its
// virtual-work coefficients `c`, its axial line load P0_x `p0x` (inertial minus applied)
// and, if `disc` is non-null, its contributions w_g F_z, w_g r F_z cos psi, w_g r F_z sin psi
// to the disc loads. Everything here depends on the station's own fields (v, w, u and the
// inflow states through the acceleration `a0`, PointAcceleration, used with the inertia,
// and the air velocity `air`, AirVelocityOf, used with the air) only
// (BladeOperator::CoefficientJacobian).
template <class T>
void StationTerms(const Mesh& mesh, const SectionModel* aero, double air_density, double psi,
                  const OperatingPoint& op, int g, const std::array<Jet<T>, kNumFields>& f,
                  const std::array<T, 3>& a0, const AirVelocity<T>& air, const OperatorTerms& terms,
                  std::array<T, kNumFields>* coeffs, T* p0x, std::array<T, 3>* disc) {
  const double cbt = std::cos(mesh.precone()), sbt = std::sin(mesh.precone());
  const auto& st = mesh.stations()[g];
  auto& c = *coeffs;
  c.fill(T(0.0));
  if (disc) disc->fill(T(0.0));
  Jet<T> theta = Pitch(psi, op, st.twist, f[kPhi]);
  Frame<T> fr = SectionFrame(f[kV1], f[kW1], theta);
  std::array<T, 3> P0 = {T(0.0), T(0.0), T(0.0)}, Pe = P0, Pz = P0;
  if (terms.inertia) {
    auto ae = Acceleration(fr.e_eta, 0.0, cbt, sbt);
    auto az = Acceleration(fr.e_zeta, 0.0, cbt, sbt);
    const double m = st.mass;
    for (int i = 0; i < 3; ++i) {
      P0[i] = m * a0[i] + (m * st.e_g) * ae[i];
      Pe[i] = (m * st.e_g) * a0[i] + (m * st.km2_sq) * ae[i];
      Pz[i] = (m * st.km1_sq) * az[i];
    }
  }
  if (Aerodynamic(terms, aero, air_density)) {
    PhaseScope aero_phase(Phase::kAerodynamic);
    SectionKinematics<T> k = AeroKinematicsOf(mesh, g, air, theta, f[kV1], fr);
    SectionLoads<T> l = aero->Loads(k, {mesh.chord(), st.x_A}, air_density);
    for (int i = 0; i < 3; ++i)
      P0[i] = P0[i] - (l.f_xi * fr.e_xi[i].v + l.f_eta * fr.e_eta[i].v + l.f_zeta * fr.e_zeta[i].v);
    if (disc) {
      // The section force along the shaft (blade axes preconed about -Y): Eq. (I7).
      auto fb = [&](int i) {
        return l.f_xi * fr.e_xi[i].v + l.f_eta * fr.e_eta[i].v + l.f_zeta * fr.e_zeta[i].v;
      };
      const T fz = st.weight * (sbt * fb(0) + cbt * fb(2));
      *disc = {fz, (k.r * std::cos(psi)) * fz, (k.r * std::sin(psi)) * fz};
    }
    // Virtual rotation about the deformed elastic axis: d(theta + phi) + sin(w') dv'.
    c[kPhi] = c[kPhi] + l.m_xi;
    c[kV1] = c[kV1] + l.m_xi * fr.e_xi[2].v;
  }
  *p0x = P0[0];
  c[kV] = c[kV] - P0[1];
  c[kW] = c[kW] - P0[2];
  auto ee = Values(fr.e_eta), ez = Values(fr.e_zeta);
  c[kV1] = c[kV1] - (Dot3(Pe, fr.deta_da) + Dot3(Pz, fr.dzeta_da));
  c[kW1] = c[kW1] - (Dot3(Pe, fr.deta_db) + Dot3(Pz, fr.dzeta_db));
  c[kPhi] = c[kPhi] - (Dot3(Pe, ez) - Dot3(Pz, ee));
  if (terms.elastic) AddElastic(st, theta.v, f[kW1].v, f[kV2].v, f[kW2].v, f[kPhi1].v, &c);
}

// Tension N(x_g) = -int_{x_g}^L P0_x at every station from the stations' axial line loads.
template <class T>
std::vector<T> Tension(const Mesh& mesh, const std::vector<T>& p0x) {
  const int ns = mesh.num_stations();
  const Eigen::MatrixXd& out = mesh.outboard_integral();
  std::vector<T> n(ns, T(0.0));
  for (int g = 0; g < ns; ++g)
    for (int h = 0; h < ns; ++h)
      if (out(g, h) != 0.0) n[g] = n[g] - out(g, h) * p0x[h];
  return n;
}

// The tension's virtual work through du, with du the variation of the foreshortening:
// N v' dv' + N w' dw' and the tension-torsion (trapeze) N kA^2 (theta_tw' + phi') dphi',
// Eq. (S4).
template <class T>
void AddTension(const StationProperties& st, const std::array<Jet<T>, kNumFields>& f, const T& n,
                std::array<T, kNumFields>* coeffs) {
  auto& c = *coeffs;
  c[kV1] = c[kV1] - n * f[kV1].v;
  c[kW1] = c[kW1] - n * f[kW1].v;
  if (st.kA_sq != 0.0) c[kPhi1] = c[kPhi1] - (n * st.kA_sq) * (st.twist_rate + f[kPhi1].v);
}

// The local inputs of StationTerms, in the order of BladeOperator::CoefficientJacobian:
// field (kNumFields: the foreshortening u, kNumFields + 1: the inflow states) and jet part
// (0 value, 1 rate, 2 second rate; for the inflow states, the state's index).
struct LocalInput {
  int field, part;
};
constexpr int kLocalU = kNumFields, kLocalInflow = kNumFields + 1;
constexpr std::array<LocalInput, kNumLocalInputs> kLocalInputs = {
    {{kV, 0},      {kV, 1},           {kV, 2},           {kW, 0},          {kW, 1},
     {kW, 2},      {kV1, 0},          {kV1, 1},          {kV1, 2},         {kW1, 0},
     {kW1, 1},     {kW1, 2},          {kPhi, 0},         {kPhi, 1},        {kPhi, 2},
     {kV2, 0},     {kW2, 0},          {kPhi1, 0},        {kLocalU, 0},     {kLocalU, 1},
     {kLocalU, 2}, {kLocalInflow, 0}, {kLocalInflow, 1}, {kLocalInflow, 2}}};
constexpr int kLocalIndexV = 0, kLocalIndexW = 3, kLocalIndexV1 = 6, kLocalIndexW1 = 9,
              kLocalIndexPhi = 12, kLocalIndexV2 = 15, kLocalIndexPhi1 = 17, kLocalIndexU = 18,
              kLocalIndexInflow = 21;
static_assert(kLocalInputs[kLocalIndexV].field == kV && kLocalInputs[kLocalIndexW].field == kW &&
              kLocalInputs[kLocalIndexV1].field == kV1 &&
              kLocalInputs[kLocalIndexW1].field == kW1 &&
              kLocalInputs[kLocalIndexPhi].field == kPhi &&
              kLocalInputs[kLocalIndexV2].field == kV2 && kLocalInputs[16].field == kW2 &&
              kLocalInputs[kLocalIndexPhi1].field == kPhi1 &&
              kLocalInputs[kLocalIndexU].field == kLocalU &&
              kLocalInputs[kLocalIndexInflow].field == kLocalInflow);
// The station-local AD's inputs: the jets of v', w' and phi (kLocalInputs from
// kLocalIndexV1), then the air velocity (AirVelocity).
constexpr int kNumFrameSeeds = 9, kNumSeeds = kNumFrameSeeds + 6;
// Forward AD of the affine maps from the jets of u, v, w and the inflow states.
constexpr int kNumAffine = 12;
using AffineAd = Eigen::AutoDiffScalar<Eigen::Matrix<double, kNumAffine, 1>>;

template <class T>
T& JetPart(Jet<T>& j, int part) {
  return part == 0 ? j.v : part == 1 ? j.d : j.dd;
}
template <class T>
const T& JetPart(const Jet<T>& j, int part) {
  return part == 0 ? j.v : part == 1 ? j.d : j.dd;
}

}  // namespace

BladeOperator::BladeOperator(const Mesh& mesh, std::shared_ptr<const SectionModel> aero,
                             double air_density)
    : mesh_(mesh), aero_(std::move(aero)), air_density_(air_density) {}

template <class T>
SectionKinematics<T> BladeOperator::AeroKinematics(double psi, const OperatingPoint& op, int g,
                                                   const std::array<Jet<T>, kNumFields>& f,
                                                   const Jet<T>& u,
                                                   const std::array<T, 3>* inflow) const {
  const Jet<T> theta = Pitch(psi, op, mesh_.stations()[g].twist, f[kPhi]);
  return AeroKinematicsOf(mesh_, g, AirVelocityOf(mesh_, psi, op, g, u, f[kV], f[kW], inflow),
                          theta, f[kV1], SectionFrame(f[kV1], f[kW1], theta));
}

template <class T>
void BladeOperator::Coefficients(double psi, const OperatingPoint& op,
                                 const std::vector<std::array<Jet<T>, kNumFields>>& fields,
                                 std::vector<std::array<T, kNumFields>>* coeffs,
                                 const OperatorTerms& terms, const std::array<T, 3>* inflow,
                                 std::array<T, 3>* disc_loads) const {
  PhaseScope phase(Phase::kStructural);
  if (disc_loads) disc_loads->fill(T(0.0));
  const int ns = mesh_.num_stations();
  coeffs->resize(ns);

  // Foreshortening (docs/theory.md Eq. (S4)).
  std::vector<Jet<T>> u(ns);
  if (terms.inertia || terms.aerodynamic) u = Foreshortening(mesh_, fields);

  std::vector<T> p0x(ns);
  std::array<T, 3> disc, a0;
  AirVelocity<T> air;
  a0.fill(T(0.0));
  air.fill(T(0.0));
  const bool aerodynamic = Aerodynamic(terms, aero_.get(), air_density_);
  for (int g = 0; g < ns; ++g) {
    const auto& f = fields[g];
    if (terms.inertia) a0 = PointAcceleration(mesh_, g, u[g], f[kV], f[kW]);
    if (aerodynamic) air = AirVelocityOf(mesh_, psi, op, g, u[g], f[kV], f[kW], inflow);
    StationTerms(mesh_, aero_.get(), air_density_, psi, op, g, f, a0, air, terms, &(*coeffs)[g],
                 &p0x[g], disc_loads ? &disc : nullptr);
    if (disc_loads)
      for (int i = 0; i < 3; ++i) (*disc_loads)[i] = (*disc_loads)[i] + disc[i];
  }
  const std::vector<T> n = Tension(mesh_, p0x);
  for (int g = 0; g < ns; ++g) AddTension(mesh_.stations()[g], fields[g], n[g], &(*coeffs)[g]);
}

void BladeOperator::CoefficientJacobian(
    double psi, const OperatingPoint& op,
    const std::vector<std::array<Jet<double>, kNumFields>>& fields, const Eigen::MatrixXd& s,
    const OperatorTerms& terms, const std::array<double, 3>* inflow,
    std::vector<std::array<double, kNumFields>>* coeffs, Eigen::MatrixXd* dforces,
    std::array<double, 3>* disc_loads, Eigen::MatrixXd* ddisc) const {
  PhaseScope phase(Phase::kStructural);
  const int ns = mesh_.num_stations();
  const int n = static_cast<int>(s.cols());
  const int nz = 3 * n + (inflow ? 3 : 0);
  constexpr int kRowP0x = kNumFields, kRowDisc = kNumFields + 1, kRows = kNumFields + 4;
  const bool foreshortening = terms.inertia || terms.aerodynamic;
  std::vector<Jet<double>> u(ns);
  if (foreshortening) u = Foreshortening(mesh_, fields);

  // Local derivatives: rows c_0 .. c_7, P0_x, the disc loads; columns kLocalInputs. The
  // jets of v', w' and phi enter nonlinearly (the section frame, the pitch): forward AD in
  // them and in the air velocity, kNumSeeds inputs, two passes. The other inputs in closed
  // form: u, v, w and the inflow states enter only through the air velocity and the
  // acceleration a0, both affine in them (their derivatives by AD of AirVelocityOf and
  // PointAcceleration), and a0 only linearly in P0 and Pe. The elastic terms (AddElastic,
  // the only ones in v'', w'' and phi') by AD of their own five inputs.
  using Local = Eigen::Matrix<double, kRows, kNumLocalInputs>;
  std::vector<Local> local(ns, Local::Zero());
  coeffs->resize(ns);
  std::vector<double> p0x(ns);
  if (disc_loads) disc_loads->fill(0.0);
  const bool aerodynamic = Aerodynamic(terms, aero_.get(), air_density_);
  OperatorTerms station_terms = terms;
  station_terms.elastic = false;
  // d a0 / d(u, v, w), columns the jet parts (AffineAd's inputs 0-8); the same at every
  // station.
  Eigen::Matrix<double, 3, 9> da0 = Eigen::Matrix<double, 3, 9>::Zero();
  if (terms.inertia) {
    std::array<Jet<AffineAd>, 3> x;
    for (int f = 0; f < 3; ++f)
      for (int p = 0; p < 3; ++p) JetPart(x[f], p) = AffineAd(0.0, kNumAffine, 3 * f + p);
    const std::array<AffineAd, 3> a = PointAcceleration(mesh_, 0, x[0], x[1], x[2]);
    for (int i = 0; i < 3; ++i) da0.row(i) = a[i].derivatives().head<9>().transpose();
  }
  std::array<Jet<Ad>, kNumFields> fa;
  std::array<Ad, 3> a0a, disc;
  AirVelocity<Ad> aira;
  std::array<Ad, kNumFields> ca, ce;
  Ad pa;
  Eigen::Matrix<double, kRows, kNumSeeds> lseed;
  Eigen::Matrix<double, kRows, kNumAffine> lz;
  Eigen::Matrix<double, kRows, 3> la = Eigen::Matrix<double, kRows, 3>::Zero();
  Eigen::Matrix<double, 6, kNumAffine> dair;
  const AdVector zero = AdVector::Zero();
  for (int g = 0; g < ns; ++g) {
    const auto& f = fields[g];
    const auto& st = mesh_.stations()[g];
    std::array<double, 3> a0 = {0.0, 0.0, 0.0};
    if (terms.inertia) a0 = PointAcceleration(mesh_, g, u[g], f[kV], f[kW]);
    AirVelocity<double> air;
    air.fill(0.0);
    if (aerodynamic) {
      std::array<Jet<AffineAd>, 3> x;
      const Jet<double>* jets[3] = {&u[g], &f[kV], &f[kW]};
      for (int j = 0; j < 3; ++j)
        for (int p = 0; p < 3; ++p)
          JetPart(x[j], p) = AffineAd(JetPart(*jets[j], p), kNumAffine, 3 * j + p);
      std::array<AffineAd, 3> d;
      if (inflow)
        for (int i = 0; i < 3; ++i) d[i] = AffineAd((*inflow)[i], kNumAffine, 9 + i);
      const AirVelocity<AffineAd> a =
          AirVelocityOf(mesh_, psi, op, g, x[0], x[1], x[2], inflow ? &d : nullptr);
      for (int i = 0; i < 6; ++i) {
        air[i] = a[i].value();
        dair.row(i) = a[i].derivatives().transpose();
      }
    }
    lseed.setZero();
    for (int k0 = 0; k0 < kNumSeeds; k0 += kAdChunk) {
      const int nk = std::min(kAdChunk, kNumSeeds - k0);
      for (int h = 0; h < kNumFields; ++h)
        for (int p = 0; p < 3; ++p) JetPart(fa[h], p) = Ad(JetPart(f[h], p), zero);
      for (int i = 0; i < 3; ++i) a0a[i] = Ad(a0[i], zero);
      for (int i = 0; i < 6; ++i) aira[i] = Ad(air[i], zero);
      for (int i = 0; i < nk; ++i) {
        const int k = k0 + i;
        const LocalInput in = kLocalInputs[kLocalIndexV1 + std::min(k, kNumFrameSeeds - 1)];
        Ad& x = k < kNumFrameSeeds ? JetPart(fa[in.field], in.part) : aira[k - kNumFrameSeeds];
        x.derivatives()(i) = 1.0;
      }
      StationTerms(mesh_, aero_.get(), air_density_, psi, op, g, fa, a0a, aira, station_terms, &ca,
                   &pa, disc_loads ? &disc : nullptr);
      for (int r = 0; r < kNumFields; ++r)
        lseed.block(r, k0, 1, nk) = ca[r].derivatives().head(nk).transpose();
      lseed.block(kRowP0x, k0, 1, nk) = pa.derivatives().head(nk).transpose();
      if (disc_loads)
        for (int i = 0; i < 3; ++i)
          lseed.block(kRowDisc + i, k0, 1, nk) = disc[i].derivatives().head(nk).transpose();
    }
    // The values, the same in every pass.
    for (int r = 0; r < kNumFields; ++r) (*coeffs)[g][r] = ca[r].value();
    p0x[g] = pa.value();
    if (disc_loads)
      for (int i = 0; i < 3; ++i) (*disc_loads)[i] = (*disc_loads)[i] + disc[i].value();

    Local& l = local[g];
    l.middleCols<kNumFrameSeeds>(kLocalIndexV1) = lseed.leftCols<kNumFrameSeeds>();
    // u, v, w and the inflow states (lz's columns: AffineAd's inputs).
    lz.setZero();
    // (Small products: lazyProduct keeps them off Eigen's blocked GEMM.)
    if (aerodynamic) lz.noalias() = lseed.rightCols<6>().lazyProduct(dair);
    const Jet<double> theta = Pitch(psi, op, st.twist, f[kPhi]);
    if (terms.inertia) {
      // P0 = m a0 + ..., Pe = m e_g a0 + ... in StationTerms.
      const Frame<double> fr = SectionFrame(f[kV1], f[kW1], theta);
      const double m = st.mass, me = m * st.e_g;
      la(kRowP0x, 0) = m;
      la(kV, 1) = -m;
      la(kW, 2) = -m;
      for (int i = 0; i < 3; ++i) {
        la(kV1, i) = -me * fr.deta_da[i];
        la(kW1, i) = -me * fr.deta_db[i];
        la(kPhi, i) = -me * fr.e_zeta[i].v;
      }
      lz.leftCols<9>().noalias() += la.lazyProduct(da0);
    }
    l.middleCols<3>(kLocalIndexU) = lz.leftCols<3>();
    l.middleCols<3>(kLocalIndexV) = lz.middleCols<3>(3);
    l.middleCols<3>(kLocalIndexW) = lz.middleCols<3>(6);
    if (inflow) l.middleCols<3>(kLocalIndexInflow) = lz.rightCols<3>();
    if (terms.elastic) {
      // Inputs theta (= pitch + phi), w', v'', w'', phi'. The values are StationTerms': the
      // coefficients' other terms plus (0 - x) or (0 + x) are those minus or plus x.
      ce.fill(Ad(0.0, zero));
      AddElastic(st, Ad(theta.v, AdVector::Unit(0)), Ad(f[kW1].v, AdVector::Unit(1)),
                 Ad(f[kV2].v, AdVector::Unit(2)), Ad(f[kW2].v, AdVector::Unit(3)),
                 Ad(f[kPhi1].v, AdVector::Unit(4)), &ce);
      for (int r = 0; r < kNumFields; ++r) {
        (*coeffs)[g][r] = (*coeffs)[g][r] + ce[r].value();
        const AdVector& dr = ce[r].derivatives();
        l(r, kLocalIndexPhi) += dr(0);
        l(r, kLocalIndexW1) += dr(1);
        l.block<1, 3>(r, kLocalIndexV2) = dr.segment<3>(2).transpose();
      }
    }
  }
  const std::vector<double> tension = Tension(mesh_, p0x);
  for (int g = 0; g < ns; ++g) {
    const auto& st = mesh_.stations()[g];
    AddTension(st, fields[g], tension[g], &(*coeffs)[g]);
    // AddTension's derivatives in the station's own fields, at fixed N.
    local[g](kV1, kLocalIndexV1) -= tension[g];
    local[g](kW1, kLocalIndexW1) -= tension[g];
    if (st.kA_sq != 0.0) local[g](kPhi1, kLocalIndexPhi1) -= tension[g] * st.kA_sq;
  }

  // The chain rule to z = [y, y', y'', d] (docs/theory.md section 10): part p of field f at
  // station g is S_g (the rows g * kNumFields .. of s) times part p of z, and
  // Q = G c with G = S^T W (W the stations' weights),
  //   dc_g = sum_p L_g^p S_g dz_p + L_g^u du_g + t_g dN_g + L_g^d dd,
  // with the foreshortening's du[c] = (inboard integral) di[c], di[c] the derivative of its
  // integrand's part c, and the tension's dN = -(outboard integral) dP0_x (AddTension's
  // coefficient t_g of dN: -v', -w', -kA^2 (theta_tw' + phi')). The three parts are one
  // product of G with the stations' L_g^p S_g stacked (rows: stations, columns: parts),
  // and the non-local terms (n x ns) matrices times the integrals times the stacked rows.
  const int nf = ns * kNumFields;
  Eigen::MatrixXd gt(n, nf);  // G
  for (int g = 0; g < ns; ++g)
    gt.middleCols(g * kNumFields, kNumFields).noalias() =
        mesh_.stations()[g].weight * s.middleRows(g * kNumFields, kNumFields).transpose();
  dforces->setZero(n, nz);
  if (ddisc) ddisc->setZero(3, nz);
  const Eigen::MatrixXd& in = mesh_.inboard_integral();
  const Eigen::MatrixXd& out = mesh_.outboard_integral();
  // Columns of dq per unit of dN_g and du_g[c]: w_g S_g^T t_g and w_g S_g^T L_g^u[c]; the
  // local parts of dP0_x (ap) and of the disc loads.
  Eigen::MatrixXd ht(n, ns), ls(nf, 3 * n), ap(ns, 3 * n);
  for (int g = 0; g < ns; ++g) {
    const auto& st = mesh_.stations()[g];
    Eigen::Matrix<double, kNumFields, 1> t = Eigen::Matrix<double, kNumFields, 1>::Zero();
    t(kV1) = -fields[g][kV1].v;
    t(kW1) = -fields[g][kW1].v;
    if (st.kA_sq != 0.0) t(kPhi1) = -st.kA_sq * (st.twist_rate + fields[g][kPhi1].v);
    ht.col(g).noalias() = gt.middleCols(g * kNumFields, kNumFields) * t;
  }
  const Eigen::MatrixXd to = ht * out;  // n x ns
  Eigen::Matrix<double, kRows, kNumFields> lp;
  for (int g = 0; g < ns; ++g)
    for (int p = 0; p < 3; ++p) {
      lp.setZero();
      for (int j = 0; j < kLocalIndexU; ++j)
        if (kLocalInputs[j].part == p) lp.col(kLocalInputs[j].field) = local[g].col(j);
      const auto sg = s.middleRows(g * kNumFields, kNumFields);
      ls.block(g * kNumFields, p * n, kNumFields, n).noalias() =
          lp.topRows<kNumFields>().lazyProduct(sg);
      ap.block(g, p * n, 1, n).noalias() = lp.row(kRowP0x).lazyProduct(sg);
      if (ddisc) ddisc->middleCols(p * n, n).noalias() += lp.bottomRows<3>().lazyProduct(sg);
    }
  // dq = ... + ht dN, dN = -out (ap dz + sum_c diag(L^u_P0x[c]) du[c] + P0x_d dd).
  dforces->leftCols(3 * n).noalias() = gt * ls;
  dforces->leftCols(3 * n).noalias() -= to * ap;
  if (inflow) {
    Eigen::MatrixXd ld(nf, 3), p0x_d(ns, 3);
    for (int g = 0; g < ns; ++g) {
      ld.middleRows(g * kNumFields, kNumFields) =
          local[g].block<kNumFields, 3>(0, kLocalIndexInflow);
      p0x_d.row(g) = local[g].block<1, 3>(kRowP0x, kLocalIndexInflow);
      if (ddisc) ddisc->rightCols<3>() += local[g].block<3, 3>(kRowDisc, kLocalIndexInflow);
    }
    dforces->rightCols<3>().noalias() += gt * ld;
    dforces->rightCols<3>().noalias() -= to * p0x_d;
  }
  if (foreshortening) {
    // du[c] = in di[c]; the integrand -(v' v' + w' w')/2 - kA^2 (theta_tw' phi' + phi' phi'/2)
    // is a jet product, whose part c depends on part q <= c of each factor with the Leibniz
    // weight binom(c, q).
    constexpr double kBinomial[3][3] = {{1, 0, 0}, {1, 1, 0}, {1, 2, 1}};
    Eigen::MatrixXd hu(n, ns), k, di(ns, n);
    Eigen::Matrix<double, 3, Eigen::Dynamic> hdisc(3, ns), kd;
    Eigen::RowVectorXd l0(ns);
    for (int c = 0; c < 3; ++c) {
      for (int g = 0; g < ns; ++g) {
        const auto lu = local[g].col(kLocalIndexU + c);
        hu.col(g).noalias() = gt.middleCols(g * kNumFields, kNumFields) * lu.head<kNumFields>();
        l0(g) = lu(kRowP0x);
        hdisc.col(g) = lu.tail<3>();
      }
      k.noalias() = (hu - to * l0.asDiagonal()) * in;  // n x ns
      if (ddisc) kd.noalias() = hdisc * in;
      for (int q = 0; q <= c; ++q) {
        const double b = kBinomial[c][q];
        for (int h = 0; h < ns; ++h) {
          const auto& st = mesh_.stations()[h];
          const auto sh = s.middleRows(h * kNumFields, kNumFields);
          di.row(h).noalias() = -(b * JetPart(fields[h][kV1], c - q)) * sh.row(kV1) -
                                (b * JetPart(fields[h][kW1], c - q)) * sh.row(kW1);
          if (st.kA_sq != 0.0)
            di.row(h).noalias() -= (st.kA_sq * (b * JetPart(fields[h][kPhi1], c - q) +
                                                (q == c ? st.twist_rate : 0.0))) *
                                   sh.row(kPhi1);
        }
        dforces->middleCols(q * n, n).noalias() += k * di;
        if (ddisc) ddisc->middleCols(q * n, n).noalias() += kd * di;
      }
    }
  }
}

std::vector<SectionState> BladeOperator::SectionStates(
    double psi, const OperatingPoint& op,
    const std::vector<std::array<Jet<double>, kNumFields>>& fields) const {
  const int ns = mesh_.num_stations();
  const double cbt = std::cos(mesh_.precone()), sbt = std::sin(mesh_.precone());
  const std::vector<Jet<double>> u = Foreshortening(mesh_, fields);
  // Blade axes (preconed by beta_p about -Y) to hub axes, as in AeroKinematics.
  auto to_hub = [&](const Vec3<double>& b) -> Vec3<double> {
    return {cbt * b[0] - sbt * b[2], b[1], sbt * b[0] + cbt * b[2]};
  };
  std::vector<SectionState> out(ns);
  for (int g = 0; g < ns; ++g) {
    const auto& st = mesh_.stations()[g];
    const auto& f = fields[g];
    Jet<double> theta = Pitch(psi, op, st.twist, f[kPhi]);
    Frame<double> fr = SectionFrame(f[kV1], f[kW1], theta);
    SectionState& s = out[g];
    Vec3<double> p = {u[g], f[kV], f[kW]};
    p[0].v = p[0].v + st.x;
    s.position = to_hub(p);
    s.position[0].v = s.position[0].v + mesh_.root_offset();
    s.e_xi = to_hub(fr.e_xi);
    s.e_eta = to_hub(fr.e_eta);
    s.e_zeta = to_hub(fr.e_zeta);
    s.aero = {0.0, 0.0, 0.0, 0.0};
    if (aero_ && air_density_ > 0.0) {
      SectionKinematics<double> k = AeroKinematics(psi, op, g, f, u[g]);
      s.aero = aero_->Loads(k, {mesh_.chord(), st.x_A}, air_density_);
    }
  }
  return out;
}

std::vector<double> BladeOperator::TangentialVelocities(
    double psi, const OperatingPoint& op,
    const std::vector<std::array<Jet<double>, kNumFields>>& fields) const {
  const std::vector<Jet<double>> u = Foreshortening(mesh_, fields);
  std::vector<double> u_T(mesh_.num_stations());
  for (int g = 0; g < mesh_.num_stations(); ++g)
    u_T[g] = AeroKinematics(psi, op, g, fields[g], u[g]).u_T;
  return u_T;
}

template void BladeOperator::Coefficients<double>(
    double, const OperatingPoint&, const std::vector<std::array<Jet<double>, kNumFields>>&,
    std::vector<std::array<double, kNumFields>>*, const OperatorTerms&,
    const std::array<double, 3>*, std::array<double, 3>*) const;
template void BladeOperator::Coefficients<Ad>(double, const OperatingPoint&,
                                              const std::vector<std::array<Jet<Ad>, kNumFields>>&,
                                              std::vector<std::array<Ad, kNumFields>>*,
                                              const OperatorTerms&, const std::array<Ad, 3>*,
                                              std::array<Ad, 3>*) const;
template SectionKinematics<double> BladeOperator::AeroKinematics<double>(
    double, const OperatingPoint&, int, const std::array<Jet<double>, kNumFields>&,
    const Jet<double>&, const std::array<double, 3>*) const;

}  // namespace rotoraero
