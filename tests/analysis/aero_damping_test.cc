// Aerodynamic damping of single elastic modes against closed forms derived from
// quasi-steady strip theory (docs/theory.md section 9, Eqs. (A9)-(A15r)); checks nobody
// tuned (issue 9, section 4).
// ctest-labels: verification
//
// A mode with nodal shape Phi (mass-normalized, Phi^T M Phi = 1) and fields w(x), phi(x)
// at the Gauss stations, in hover at zero pitch and inflow with no profile drag, is a
// one-degree-of-freedom oscillator (M + M_a) q'' + C q' + K q = 0 whose exponent has real
// part -C / (2 (M + M_a)) exactly. The coefficients follow from Eqs. (A9)-(A12) with the
// section velocities u_T = r, u_P = w' (rate) and the section spin of Eq. (K1):
//
// Flap mode (x_A = 0: the EA at the quarter chord, e = -c/4, d = c/2):
//   lift  -(rho a c / 2) r (q' w) - rho pi b^2 (q'' w + e q' w_x)   (w_x = dw/dx: the
//   spin's rate cos(beta_p) w_x' in the apparent-mass term), so
//     C = (rho a c / 2) int r w^2 dx + rho pi b^2 e int w w_x dx,
//     M_a = rho pi b^2 int w^2 dx.
//   With rho a c / 2 = gamma I_b / 2 (Eq. A2) and I_b = 1/3 (uniform, no offset) the
//   leading term gives Re = -(gamma / 12) int x w^2 / (int m w^2 + M_a): the issue's
//   formula; the rigid hinged blade (w = x, m = 1, no air mass) gives -gamma/16.
//
// Torsion mode (x_A = 0): u_P = -r phi, u_P' = -r phi', accel = u_P' + e phi'',
//   M_nc = -rho pi b^2 [e accel + (b/2) r phi' + (b^2/8) phi''] = -rho pi b^3 r phi'
//          - (3/8) rho pi b^4 phi''  (e = -b/2), and the circulatory lift acts at the EA, so
//     C = rho pi b^3 int r phi^2 dx,   M_a = (3/8) rho pi b^4 int phi^2 dx,
//   Re = -rho pi b^3 int x phi^2 / (2 (int m km^2 phi^2 + 3 rho pi b^4/8 int phi^2)): the
//   issue's formula. At a fixed Lock number rho = gamma I_b / (a c), so Re ~ c^2 / km^2.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/constants.h"
#include "io/case_reader.h"
#include "model/blade_system.h"

namespace rotoraero {
namespace {

Case Baseline() {
  Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml");
  c.rotor.drag_coefficient = 0.0;
  c.rotor.moment_coefficient = 0.0;
  c.solution.basis = Basis::kCoupled;
  return c;
}

// Stiff lag and torsion: the lowest coupled mode is flap1.
Case StiffLagAndTorsion() {
  Case c = Baseline();
  c.blade.targets.lag1 = 12.0;
  c.blade.targets.torsion1 = 20.0;
  return c;
}

// Stiff flap and lag: the lowest coupled mode is torsion1.
Case StiffBending() {
  Case c = Baseline();
  c.blade.targets.flap1 = 8.0;
  c.blade.targets.lag1 = 12.0;
  return c;
}

// Exponents of the linearization about the undeformed blade at `op` and azimuth psi
// (constant coefficients in hover): eigenvalues of [[0, I], [-M^-1 K, -M^-1 C]].
Eigen::VectorXcd Exponents(const BladeSystem& sys, double psi) {
  const int n = sys.num_coordinates();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd K, C, M;
  sys.Residual(psi, z, z, z, nullptr, &K, &C, &M);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -M.lu().solve(K);
  a.bottomRightCorner(n, n) = -M.lu().solve(C);
  return a.eigenvalues();
}

// The exponent with positive imaginary part nearest `freq`.
std::complex<double> Nearest(const Eigen::VectorXcd& ev, double freq) {
  std::complex<double> best(0, 1e300);
  for (auto e : ev)
    if (e.imag() > 0 && std::abs(e.imag() - freq) < std::abs(best.imag() - freq)) best = e;
  return best;
}

struct ModeIntegrals {
  double x_w2 = 0, w2 = 0, w_wx = 0, m_w2 = 0;  // flap
  double x_p2 = 0, p2 = 0, mk_p2 = 0;           // torsion
};

// Integrals of the mode's fields with the mesh's quadrature (exact for these
// polynomial integrands of degree <= 7 with 5 Gauss points).
ModeIntegrals Integrals(const Mesh& mesh, const Eigen::VectorXd& shape) {
  ModeIntegrals i;
  const Eigen::VectorXd w = mesh.field(kW) * shape, wx = mesh.field(kW1) * shape,
                        p = mesh.field(kPhi) * shape;
  for (int g = 0; g < mesh.num_stations(); ++g) {
    const auto& st = mesh.stations()[g];
    const double r = mesh.root_offset() + st.x, q = st.weight;
    i.x_w2 += q * r * w(g) * w(g);
    i.w2 += q * w(g) * w(g);
    i.w_wx += q * w(g) * wx(g);
    i.m_w2 += q * st.mass * w(g) * w(g);
    i.x_p2 += q * r * p(g) * p(g);
    i.p2 += q * p(g) * p(g);
    i.mk_p2 += q * st.mass * (st.km1_sq + st.km2_sq) * p(g) * p(g);
  }
  return i;
}

struct OneMode {
  Structure s;
  std::unique_ptr<BladeSystem> sys;
  std::vector<Mode> chosen;
};

OneMode Make(Case c, int modes, const OperatingPoint& op = {}) {
  c.solution.modes = modes;
  OneMode o{BuildStructure(c), nullptr, {}};
  o.sys = MakeBladeSystem(c, o.s, op, {}, &o.chosen);
  return o;
}

// The hover exponent nearest `freq` of the full finite-element model (every nodal degree
// of freedom), which couples the mode to the others, as a ratio to the one-mode closed form.
double NodalRatio(Case c, double freq, double reference) {
  c.solution.coordinates = Coordinates::kNodal;
  OneMode all = Make(c, 1);
  return Nearest(Exponents(*all.sys, 0.0), freq).real() / reference;
}

TEST(AeroDampingTest, HoverFlapModeMatchesStripTheory) {
  const Case c = StiffLagAndTorsion();
  OneMode one = Make(c, 1);
  ASSERT_EQ(one.chosen[0].label, "flap1");
  const Mesh& mesh = one.s.mesh;
  const ModeIntegrals i = Integrals(mesh, one.chosen[0].shape);
  const double rho = one.sys->blade_operator().air_density();
  const double b = 0.5 * mesh.chord(), e = -0.25 * mesh.chord();
  const double a = c.rotor.lift_slope;
  const double added = rho * kPi * b * b * i.w2;
  const double damping = 0.5 * rho * a * mesh.chord() * i.x_w2 + rho * kPi * b * b * e * i.w_wx;
  const double reference = -damping / (2.0 * (i.m_w2 + added));
  const std::complex<double> ev = Nearest(Exponents(*one.sys, 0.0), 1.1);
  EXPECT_NEAR(ev.real(), reference, 1e-10 * std::abs(reference));
  // The issue's closed form -(gamma/12) int x w^2 / (int w^2 + M_a) (uniform blade,
  // I_b = 1/3) omits only the spin-rate apparent-mass term, a 3e-4 share here.
  const double issue = -(c.rotor.lock_number / 12.0) * i.x_w2 / (i.m_w2 + added);
  EXPECT_NEAR(ev.real() / issue, 1.0, 1e-3);
  // The full coupled model (every finite-element degree of freedom) couples flap1 to
  // the higher flap modes through int x w_1 w_k; the single-mode value holds to 1 %.
  EXPECT_NEAR(NodalRatio(c, 1.1, reference), 1.0, 1e-2);
}

TEST(AeroDampingTest, HoverTorsionModeMatchesStripTheory) {
  const Case c = StiffBending();
  OneMode one = Make(c, 1);
  ASSERT_EQ(one.chosen[0].label, "torsion1");
  const Mesh& mesh = one.s.mesh;
  const ModeIntegrals i = Integrals(mesh, one.chosen[0].shape);
  const double rho = one.sys->blade_operator().air_density();
  const double b = 0.5 * mesh.chord();
  const double reference = -kPi * rho * std::pow(b, 3) * i.x_p2 /
                           (2.0 * (i.mk_p2 + 3.0 * kPi * rho * std::pow(b, 4) / 8.0 * i.p2));
  const std::complex<double> ev = Nearest(Exponents(*one.sys, 0.0), 3.17);
  EXPECT_NEAR(ev.real(), reference, 1e-10 * std::abs(reference));
  EXPECT_NEAR(NodalRatio(c, 3.17, reference), 1.0, 1e-2);
}

// At a fixed Lock number the torsion damping scales as c^2 / km^2 (apart from the
// apparent inertia 3 pi rho b^4 / 8, which the closed form carries).
TEST(AeroDampingTest, TorsionDampingScalesAsChordSquaredOverKmSquared) {
  auto real_part = [](const Case& c) {
    OneMode one = Make(c, 1);
    return Nearest(Exponents(*one.sys, 0.0), 3.17).real();
  };
  auto apparent_share = [](const Case& c) {  // 3 pi rho b^4 / 8 int phi^2 / int m km^2 phi^2
    OneMode one = Make(c, 1);
    const ModeIntegrals i = Integrals(one.s.mesh, one.chosen[0].shape);
    const double rho = one.sys->blade_operator().air_density();
    return 3.0 * kPi * rho * std::pow(0.5 * one.s.mesh.chord(), 4) / 8.0 * i.p2 / i.mk_p2;
  };
  const Case base = StiffBending();
  Case wide = base;
  wide.blade.chord = 2.0 * base.blade.chord;
  Case light = base;
  light.blade.km2 = 0.5 * base.blade.km2(0.0);
  const double r0 = real_part(base);
  // c -> 2c: x4, up to the apparent-inertia shares.
  EXPECT_NEAR(real_part(wide) / r0, 4.0 * (1 + apparent_share(base)) / (1 + apparent_share(wide)),
              1e-8);
  // km -> km/2: x4 (the mode shape is the same), likewise.
  EXPECT_NEAR(real_part(light) / r0, 4.0 * (1 + apparent_share(base)) / (1 + apparent_share(light)),
              1e-8);
  // At the baseline chord the apparent inertia is under 1 % of m km^2, so the plain
  // c^2 / km^2 law holds there to 1 %; doubling the chord makes it 4.6 % (ratio 3.85).
  EXPECT_LT(apparent_share(base), 0.01);
}

// Reversed flow: on the retreating side (psi = 270 deg) the sections inboard of
// r = mu see the air coming from the trailing edge; their circulatory flap damping is
// (rho a c / 2) |u_T| w^2 > 0, stabilizing, as on the rest of the blade (Johnson 1980,
// Ch. 5), not (rho a c / 2) u_T w^2 < 0.
TEST(AeroDampingTest, ReversedSectionsDampFlapping) {
  const Case c = StiffLagAndTorsion();
  for (double mu : {0.5, 1.0}) {
    OneMode one = Make(c, 1, OperatingPoint{.mu = mu});
    const Mesh& mesh = one.s.mesh;
    const double psi = 1.5 * kPi;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(1);
    Eigen::MatrixXd C;
    one.sys->Residual(psi, z, z, z, nullptr, nullptr, &C, nullptr);
    const Eigen::VectorXd& shape = one.chosen[0].shape;
    const Eigen::VectorXd w = mesh.field(kW) * shape, wx = mesh.field(kW1) * shape;
    const double rho = one.sys->blade_operator().air_density();
    const double b = 0.5 * mesh.chord(), e = -0.25 * mesh.chord();
    double circulatory = 0, reversed = 0, apparent = 0;
    for (int g = 0; g < mesh.num_stations(); ++g) {
      const auto& st = mesh.stations()[g];
      const double u_t = st.x - mu;  // r + mu sin(psi)
      const double term =
          st.weight * 0.5 * rho * c.rotor.lift_slope * mesh.chord() * std::abs(u_t) * w(g) * w(g);
      circulatory += term;
      if (u_t < 0) reversed += term;
      apparent += st.weight * rho * kPi * b * b * e * w(g) * wx(g);
    }
    ASSERT_GT(reversed, 0.0);
    EXPECT_NEAR(C(0, 0), circulatory + apparent, 1e-12 * circulatory) << mu;
    EXPECT_GT(C(0, 0), 0.0) << mu;
  }
}

}  // namespace
}  // namespace rotoraero
