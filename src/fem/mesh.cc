#include "fem/mesh.h"

#include <cmath>

#include "core/constants.h"
#include "core/error.h"
#include "fem/gauss.h"

namespace rotoraero {

namespace {

// Cubic Hermite shape functions on xi in [0, 1] for an element of length l and their
// x-derivatives: N1 = 1 - 3 xi^2 + 2 xi^3, N2 = l (xi - 2 xi^2 + xi^3),
// N3 = 3 xi^2 - 2 xi^3, N4 = l (xi^3 - xi^2).
void Hermite(double xi, double l, int deriv, double n[4]) {
  double x2 = xi * xi, x3 = x2 * xi;
  switch (deriv) {
    case 0:
      n[0] = 1 - 3 * x2 + 2 * x3;
      n[1] = l * (xi - 2 * x2 + x3);
      n[2] = 3 * x2 - 2 * x3;
      n[3] = l * (x3 - x2);
      break;
    case 1:
      n[0] = (-6 * xi + 6 * x2) / l;
      n[1] = 1 - 4 * xi + 3 * x2;
      n[2] = (6 * xi - 6 * x2) / l;
      n[3] = 3 * x2 - 2 * xi;
      break;
    default:
      n[0] = (-6 + 12 * xi) / (l * l);
      n[1] = (-4 + 6 * xi) / l;
      n[2] = (6 - 12 * xi) / (l * l);
      n[3] = (6 * xi - 2) / l;
  }
}

// Quadratic Lagrange functions with nodes at xi = 0, 1/2, 1 (end, mid, end).
void Quadratic(double xi, double l, int deriv, double n[3]) {
  if (deriv == 0) {
    n[0] = (1 - xi) * (1 - 2 * xi);
    n[1] = 4 * xi * (1 - xi);
    n[2] = xi * (2 * xi - 1);
  } else {
    n[0] = (4 * xi - 3) / l;
    n[1] = (4 - 8 * xi) / l;
    n[2] = (4 * xi - 1) / l;
  }
}

// Lagrange basis through the Gauss points, integrated from 0 to each point:
// A(i, h) = int_0^{xi_i} l_h(xi) dxi.
Eigen::MatrixXd CumulativeWeights(const GaussRule& rule) {
  int n = static_cast<int>(rule.points.size());
  GaussRule fine = GaussLegendre(n + 2);
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i) {
    for (int h = 0; h < n; ++h) {
      double sum = 0.0;
      for (size_t k = 0; k < fine.points.size(); ++k) {
        double xi = rule.points[i] * fine.points[k];
        double l = 1.0;
        for (int j = 0; j < n; ++j)
          if (j != h) l *= (xi - rule.points[j]) / (rule.points[h] - rule.points[j]);
        sum += fine.weights[k] * l;
      }
      a(i, h) = sum * rule.points[i];
    }
  }
  return a;
}

}  // namespace

Mesh::Mesh(const BladeProperties& blade, int gauss_points, RootCondition root)
    : pinned_(root == RootCondition::kPinned),
      root_offset_(blade.root_offset),
      precone_(blade.precone_deg * kDegToRad),
      chord_(blade.chord) {
  ROTORAERO_ASSERT(blade.nodes.size() >= 2 && gauss_points >= 2);
  length_ = 1.0 - root_offset_;
  for (double s : blade.nodes) nodes_.push_back(s * length_);
  const int ne = num_elements();
  const int nd = num_dofs();

  dof_types_.assign(nd, DofType::kTorsion);
  for (int node = 0; node <= ne; ++node) {
    for (int k = 0; k < 4; ++k) {
      int d = node_dof(node, k);
      if (d >= 0) dof_types_[d] = k < 2 ? DofType::kFlap : DofType::kLag;
    }
  }

  GaussRule rule = GaussLegendre(gauss_points);
  const int ng = gauss_points;
  for (int e = 0; e < ne; ++e) {
    double l = nodes_[e + 1] - nodes_[e];
    for (int g = 0; g < ng; ++g) {
      StationProperties p;
      p.x = nodes_[e] + rule.points[g] * l;
      p.weight = rule.weights[g] * l;
      p.element = e;
      double s = p.x / length_;  // fraction of the span, as the distributions use
      p.mass = blade.mass(s);
      p.EI_flap = blade.EI_flap(s);
      p.EI_lag = blade.EI_lag(s);
      p.GJ = blade.GJ(s);
      p.km1_sq = std::pow(blade.km1(s), 2);
      p.km2_sq = std::pow(blade.km2(s), 2);
      p.e_g = blade.x_I(s) * blade.chord;
      p.x_A = blade.x_A(s);
      p.twist = blade.twist_deg(s) * kDegToRad;
      p.twist_rate = blade.twist_deg.Slope(s) * kDegToRad / length_;
      p.kA_sq = std::pow(blade.kA(s), 2);
      stations_.push_back(p);
    }
  }

  const int ns = num_stations();
  for (auto& f : fields_) f = Eigen::MatrixXd::Zero(ns, nd);
  for (int e = 0; e < ne; ++e) {
    for (int g = 0; g < ng; ++g) {
      int row = e * ng + g;
      for (int f = 0; f < kNumFields; ++f) {
        double values[4];
        int dofs[4];
        ElementShape(e, rule.points[g], Field(f), values, dofs);
        for (int k = 0; k < 4; ++k)
          if (dofs[k] >= 0) fields_[f](row, dofs[k]) += values[k];
      }
    }
  }

  Eigen::MatrixXd a = CumulativeWeights(rule);
  inboard_ = Eigen::MatrixXd::Zero(ns, ns);
  outboard_ = Eigen::MatrixXd::Zero(ns, ns);
  for (int e = 0; e < ne; ++e) {
    double l = nodes_[e + 1] - nodes_[e];
    for (int i = 0; i < ng; ++i) {
      int row = e * ng + i;
      for (int e2 = 0; e2 < ne; ++e2) {
        double l2 = nodes_[e2 + 1] - nodes_[e2];
        for (int h = 0; h < ng; ++h) {
          int col = e2 * ng + h;
          double full = rule.weights[h] * l2;
          if (e2 < e) inboard_(row, col) = full;
          if (e2 > e) outboard_(row, col) = full;
          if (e2 == e) {
            inboard_(row, col) = a(i, h) * l;
            outboard_(row, col) = (rule.weights[h] - a(i, h)) * l;
          }
        }
      }
    }
  }
}

// Up to four (value, global dof) pairs of field f in element e at xi; dof -1 = clamped.
void Mesh::ElementShape(int e, double xi, Field f, double* values, int* dofs) const {
  double l = nodes_[e + 1] - nodes_[e];
  for (int k = 0; k < 4; ++k) {
    values[k] = 0.0;
    dofs[k] = -1;
  }
  auto nd = [&](int node, int k) { return node_dof(node, k); };
  if (f == kPhi || f == kPhi1) {
    double n[3];
    Quadratic(xi, l, f == kPhi ? 0 : 1, n);
    values[0] = n[0];
    dofs[0] = nd(e, 4);
    values[1] = n[1];
    dofs[1] = mid_dof(e);
    values[2] = n[2];
    dofs[2] = nd(e + 1, 4);
    return;
  }
  bool flap = f == kW || f == kW1 || f == kW2;
  int deriv = (f == kV || f == kW) ? 0 : (f == kV1 || f == kW1) ? 1 : 2;
  int base = flap ? 0 : 2;
  double n[4];
  Hermite(xi, l, deriv, n);
  for (int k = 0; k < 4; ++k) {
    values[k] = n[k];
    dofs[k] = nd(e + k / 2, base + k % 2);
  }
}

Eigen::RowVectorXd Mesh::FieldRow(Field f, double x) const {
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(num_dofs());
  int e = 0;
  while (e < num_elements() - 1 && x > nodes_[e + 1]) ++e;
  double xi = (x - nodes_[e]) / (nodes_[e + 1] - nodes_[e]);
  double values[4];
  int dofs[4];
  ElementShape(e, xi, f, values, dofs);
  for (int k = 0; k < 4; ++k)
    if (dofs[k] >= 0) row(dofs[k]) += values[k];
  return row;
}

}  // namespace rotoraero
