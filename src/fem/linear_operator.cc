#include "fem/linear_operator.h"

#include <cmath>

namespace rotoraero {

Eigen::VectorXd CentrifugalTension(const Mesh& mesh, double theta) {
  const double cb = std::cos(mesh.precone()), sb = std::sin(mesh.precone());
  const auto& st = mesh.stations();
  Eigen::VectorXd axial(mesh.num_stations());
  for (int g = 0; g < mesh.num_stations(); ++g) {
    const auto& p = st[g];
    double x0 = mesh.root_offset() + cb * p.x;
    double g0 = p.mass * p.e_g * sb * std::sin(theta + p.twist);
    axial(g) = cb * (p.mass * x0 - g0);
  }
  return mesh.outboard_integral() * axial;
}

std::vector<StationQuadraticForms> StationForms(const Mesh& mesh, double theta) {
  const double cb = std::cos(mesh.precone()), sb = std::sin(mesh.precone());
  const Eigen::VectorXd tension = CentrifugalTension(mesh, theta);
  std::vector<StationQuadraticForms> out(mesh.num_stations());
  for (int g = 0; g < mesh.num_stations(); ++g) {
    const auto& p = mesh.stations()[g];
    const double th = theta + p.twist;
    const double c = std::cos(th), s = std::sin(th);
    const double m = p.mass, eg = p.e_g;
    const double iyy = m * (p.km2_sq * c * c + p.km1_sq * s * s);
    const double izz = m * (p.km2_sq * s * s + p.km1_sq * c * c);
    const double iyz = m * (p.km2_sq - p.km1_sq) * s * c;
    const double x0 = mesh.root_offset() + cb * p.x;

    FieldMatrix& M = out[g].mass;
    M.setZero();
    M(kV, kV) = m;
    M(kW, kW) = m;
    M(kV, kPhi) = M(kPhi, kV) = -m * eg * s;
    M(kW, kPhi) = M(kPhi, kW) = m * eg * c;
    M(kV1, kV1) = iyy;
    M(kW1, kW1) = izz;
    M(kV1, kW1) = M(kW1, kV1) = iyz;
    M(kPhi, kPhi) = m * (p.km1_sq + p.km2_sq);

    FieldMatrix& K = out[g].stiffness;
    K.setZero();
    auto add = [&K](Field a, Field b, double v) {
      K(a, b) += v;
      if (a != b) K(b, a) += v;
    };
    // Bending about the principal axes rotated by the pitch, and torsion.
    add(kV2, kV2, p.EI_flap * s * s + p.EI_lag * c * c);
    add(kW2, kW2, p.EI_flap * c * c + p.EI_lag * s * s);
    add(kV2, kW2, (p.EI_lag - p.EI_flap) * s * c);
    add(kPhi1, kPhi1, p.GJ);
    // Tension-torsion (trapeze) stiffness N kA^2 (docs/theory.md Eq. (S4)); its terms of
    // order kA^2 theta_tw' (through the foreshortening) are not in these forms.
    add(kPhi1, kPhi1, tension(g) * p.kA_sq);
    // Centrifugal tension.
    add(kV1, kV1, tension(g));
    add(kW1, kW1, tension(g));
    // Second-order expansion of the centrifugal potential -1/2 int rho (X^2 + Y^2).
    add(kW, kW, -m * sb * sb);
    add(kV1, kPhi, -x0 * m * eg * cb * s);
    add(kW1, kPhi, x0 * m * eg * cb * c);
    add(kPhi, kPhi, -x0 * m * eg * sb * s);
    add(kW, kV1, -sb * m * eg * cb * c);
    add(kW, kW1, -sb * m * eg * cb * s);
    add(kW, kPhi, -sb * sb * m * eg * c);
    add(kW1, kW1, -x0 * m * eg * sb * s);
    add(kV, kV, -m);
    add(kV, kPhi, m * eg * s);
    // Section inertia: V = (1/2) g^T J g with g the spin axis in section axes
    // (g_eta, g_zeta), expanded to second order in (v', w', phi); this gives the
    // propeller moment m (km2^2 - km1^2) cos(2 theta) phi^2 / 2 among others.
    const Field z3[3] = {kV1, kW1, kPhi};
    const double g_eta[3] = {-sb * c, -sb * s, cb * c};
    const double g_zeta[3] = {sb * s, -sb * c, -cb * s};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        K(z3[i], z3[j]) += m * (p.km2_sq * g_eta[i] * g_eta[j] + p.km1_sq * g_zeta[i] * g_zeta[j]);
    const double a2 = m * p.km2_sq * cb * s, a1 = m * p.km1_sq * cb * c;
    add(kV1, kPhi, a2 * sb * s + a1 * sb * c);
    add(kW1, kPhi, -a2 * sb * c + a1 * sb * s);
    add(kPhi, kPhi, -a2 * cb * s - a1 * cb * c);
    add(kW1, kW1, -a2 * cb * s - a1 * cb * c);
  }
  return out;
}

Eigen::MatrixXd AssembleFieldForms(const Mesh& mesh, const std::vector<FieldMatrix>& forms) {
  const int nd = mesh.num_dofs();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(nd, nd);
  std::vector<int> cols;
  for (int g = 0; g < mesh.num_stations(); ++g) {
    // The element's (at most 11) degrees of freedom that are nonzero at this station.
    cols.clear();
    for (int j = 0; j < nd; ++j)
      for (int f = 0; f < kNumFields; ++f)
        if (mesh.field(Field(f))(g, j) != 0.0) {
          cols.push_back(j);
          break;
        }
    const int nc = static_cast<int>(cols.size());
    Eigen::MatrixXd s(kNumFields, nc);
    for (int f = 0; f < kNumFields; ++f)
      for (int c = 0; c < nc; ++c) s(f, c) = mesh.field(Field(f))(g, cols[c]);
    Eigen::MatrixXd local = mesh.stations()[g].weight * (s.transpose() * forms[g] * s);
    for (int a = 0; a < nc; ++a)
      for (int b = 0; b < nc; ++b) out(cols[a], cols[b]) += local(a, b);
  }
  return out;
}

LinearOperators AssembleLinearOperators(const Mesh& mesh, double theta) {
  auto forms = StationForms(mesh, theta);
  std::vector<FieldMatrix> m(forms.size()), k(forms.size());
  for (size_t g = 0; g < forms.size(); ++g) {
    m[g] = forms[g].mass;
    k[g] = forms[g].stiffness;
  }
  LinearOperators ops;
  ops.mass = AssembleFieldForms(mesh, m);
  ops.stiffness = AssembleFieldForms(mesh, k);
  return ops;
}

}  // namespace rotoraero
