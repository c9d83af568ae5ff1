// The section frame's own kinematics against finite differences of the frame itself:
// its twist curvature along the span (docs/theory.md Eq. (S3)) and its angular velocity
// about e_xi in inertial space (Eq. (K1)), which the section aerodynamics take as the
// pitch rate; and the elastic virtual-work coefficients against the energy they derive
// from.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/constants.h"
#include "fem/structure.h"
#include "io/case_reader.h"
#include "model/blade_operator.h"

namespace rotoraero {
namespace {

// The rotation Rz(a) Ry(-b) Rx(t) of docs/theory.md section 2, built from Eigen's
// axis-angle rotations (not from the code's closed-form columns).
Eigen::Matrix3d SectionRotation(double a, double b, double t) {
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(-b, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Smooth sample fields along the span (large slopes, so that second-order terms show).
struct SampleFields {
  double v1(double x) const { return 0.15 * std::sin(1.3 * x) + 0.05 * x * x; }
  double v2(double x) const { return 0.195 * std::cos(1.3 * x) + 0.1 * x; }
  double w1(double x) const { return 0.3 * x - 0.12 * x * x * x; }
  double w2(double x) const { return 0.3 - 0.36 * x * x; }
  double phi(double x) const { return 0.2 * x * x - 0.05 * x; }
  double phi1(double x) const { return 0.4 * x - 0.05; }
  double twist(double x) const { return 0.1 - 0.14 * x; }  // theta_tw, twist rate -0.14
};

// kappa_x = e_eta' . e_zeta of the frame (the component about e_xi of its spatial
// curvature vector), minus the built-in twist rate, equals ElasticTwistRate.
TEST(SectionKinematicsTest, TwistCurvatureIsThatOfTheSectionFrame) {
  const SampleFields f;
  const double h = 1e-5;
  double worst = 0.0, worst_hd = 0.0;
  for (double x : {0.1, 0.35, 0.6, 0.8, 0.97}) {
    auto frame = [&](double s) { return SectionRotation(f.v1(s), f.w1(s), f.twist(s) + f.phi(s)); };
    const Eigen::Matrix3d r = frame(x);
    const Eigen::Vector3d deta = (frame(x + h).col(1) - frame(x - h).col(1)) / (2 * h);
    const double kx_frame = deta.dot(r.col(2)) - (-0.14);
    const double kx = ElasticTwistRate(f.phi1(x), f.v2(x), f.w1(x));
    worst = std::max(worst, std::abs(kx - kx_frame));
    // Hodges & Dowell's phi' + w'' v' belongs to their own angle sequence, not to this frame.
    worst_hd = std::max(worst_hd, std::abs(f.phi1(x) + f.w2(x) * f.v1(x) - kx_frame));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(worst_hd, 1e-2);  // the test tells the two apart at these deflections
}

// The elastic coefficients are minus the gradient of the strain-energy density
// U = 1/2 (EI_flap k1^2 + EI_lag k2^2 + GJ kx^2) (docs/theory.md Eqs. (S1)-(S3)),
// checked by central differences of U in each field.
TEST(SectionKinematicsTest, ElasticCoefficientsAreTheEnergyGradient) {
  Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml");
  c.blade.twist_deg = Distribution({0.0, 1.0}, {0.0, -8.0});
  Structure s = BuildStructure(c);
  BladeOperator op(s.mesh, nullptr, 0.0);
  const OperatingPoint point{.theta0 = 0.12, .theta1c = 0.03, .theta1s = -0.05};
  const double psi = 0.9;
  const SampleFields sf;
  const int ns = s.mesh.num_stations();
  std::vector<std::array<Jet<double>, kNumFields>> fields(ns);
  for (int g = 0; g < ns; ++g) {
    const double x = s.mesh.stations()[g].x;
    const double vals[kNumFields] = {0.01 * x, sf.v1(x), sf.v2(x),  0.02 * x,
                                     sf.w1(x), sf.w2(x), sf.phi(x), sf.phi1(x)};
    for (int k = 0; k < kNumFields; ++k) fields[g][k].v = vals[k];
  }
  std::vector<std::array<double, kNumFields>> coeffs;
  op.Coefficients(psi, point, fields, &coeffs,
                  {.inertia = false, .elastic = true, .aerodynamic = false});
  const double pitch0 =
      point.theta0 + point.theta1c * std::cos(psi) + point.theta1s * std::sin(psi);
  double worst = 0.0, scale = 0.0;
  for (int g = 0; g < ns; ++g) {
    const auto& st = s.mesh.stations()[g];
    auto energy = [&](const std::array<double, kNumFields>& z) {
      const double t = pitch0 + st.twist + z[kPhi];
      const double k1 = z[kW2] * std::cos(t) - z[kV2] * std::sin(t);
      const double k2 = z[kV2] * std::cos(t) + z[kW2] * std::sin(t);
      const double kx = z[kPhi1] + z[kV2] * std::sin(z[kW1]);
      return 0.5 * (st.EI_flap * k1 * k1 + st.EI_lag * k2 * k2 + st.GJ * kx * kx);
    };
    std::array<double, kNumFields> z;
    for (int k = 0; k < kNumFields; ++k) z[k] = fields[g][k].v;
    for (int k = 0; k < kNumFields; ++k) {
      const double h = 1e-6;
      auto zp = z, zm = z;
      zp[k] += h;
      zm[k] -= h;
      const double grad = (energy(zp) - energy(zm)) / (2 * h);
      worst = std::max(worst, std::abs(coeffs[g][k] + grad));
      scale = std::max(scale, std::abs(grad));
    }
  }
  EXPECT_LT(worst, 1e-7 * scale);
}

// The section's angular velocity about e_xi in inertial space, from the frame itself:
// E(psi) = Rz(psi) P(beta_p) R(v', w', theta + phi), omega_xi = dE_eta/dpsi . E_zeta
// (central differences in psi). AeroKinematics gives it as pitch_rate, and its rate as
// pitch_accel; it includes the hub rotation carried by a coned or flapped section,
// sin(beta_p + w') when v' = 0.
TEST(SectionKinematicsTest, PitchRateIsTheSectionSpinInInertialSpace) {
  Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml");
  c.blade.precone_deg = 3.0;
  c.blade.root_offset = 0.05;
  c.blade.twist_deg = Distribution({0.0, 1.0}, {0.0, -8.0});
  Structure s = BuildStructure(c);
  BladeOperator op(s.mesh, nullptr, 0.0);
  const OperatingPoint point{
      .theta0 = 0.12, .theta1c = 0.03, .theta1s = -0.05, .mu = 0.3, .lambda = 0.02};
  const double beta = 3.0 * kDegToRad;
  const int g = s.mesh.num_stations() - 3;
  const double twist = s.mesh.stations()[g].twist;
  // Motions of the section fields in psi.
  auto v1 = [](double p) { return 0.04 * std::sin(p) + 0.01; };
  auto w1 = [](double p) { return 0.09 + 0.05 * std::cos(2 * p); };
  auto phi = [](double p) { return 0.03 * std::sin(3 * p + 0.4); };
  auto pitch = [&](double p) {
    return point.theta0 + twist + point.theta1c * std::cos(p) + point.theta1s * std::sin(p) +
           phi(p);
  };
  auto inertial = [&](double p) {
    const Eigen::Matrix3d hub = Eigen::AngleAxisd(p, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d cone =
        Eigen::AngleAxisd(-beta, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return Eigen::Matrix3d(hub * cone * SectionRotation(v1(p), w1(p), pitch(p)));
  };
  auto spin = [&](double p) {
    const double h = 1e-5;
    const Eigen::Vector3d deta = (inertial(p + h).col(1) - inertial(p - h).col(1)) / (2 * h);
    return deta.dot(inertial(p).col(2));
  };
  auto jet = [](auto fn, double p) {
    const double h = 1e-4;
    return Jet<double>{fn(p), (fn(p + h) - fn(p - h)) / (2 * h),
                       (fn(p + h) - 2 * fn(p) + fn(p - h)) / (h * h)};
  };
  for (double psi : {0.3, 2.0, 4.4}) {
    std::array<Jet<double>, kNumFields> f{};
    f[kV1] = jet(v1, psi);
    f[kW1] = jet(w1, psi);
    f[kPhi] = jet(phi, psi);
    const SectionKinematics<double> k = op.AeroKinematics(psi, point, g, f, Jet<double>{});
    EXPECT_NEAR(k.pitch_rate, spin(psi), 1e-7) << psi;
    const double h = 1e-3;
    EXPECT_NEAR(k.pitch_accel, (spin(psi + h) - spin(psi - h)) / (2 * h), 1e-5) << psi;
  }
  // A coned, flapped section with v' = 0 and steady pitch spins at sin(beta_p + w').
  std::array<Jet<double>, kNumFields> f{};
  f[kW1].v = 0.07;
  const SectionKinematics<double> k =
      op.AeroKinematics(0.0, OperatingPoint{.theta0 = 0.1}, g, f, Jet<double>{});
  EXPECT_NEAR(k.pitch_rate, std::sin(beta + 0.07), 1e-15);
  EXPECT_NEAR(k.pitch_accel, 0.0, 1e-15);
}

}  // namespace
}  // namespace rotoraero
