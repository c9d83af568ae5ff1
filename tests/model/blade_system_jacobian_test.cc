// The elastic blade's Jacobians by station-local AD (BladeOperator::CoefficientJacobian)
// and BladeSystem's (station-local AD for large bases, AD through the whole operator for
// small ones) against forward AD through the whole operator (the 3n or 3n + 3 inputs
// seeded in chunks): the residual's Jacobian, the dynamic-inflow Jacobian with the
// disc loads and the structural mass M0, in modal and nodal coordinates, with the
// quasi-steady and the table section models. Both are exact, so they agree to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "aero/c81.h"
#include "core/constants.h"
#include "fem/structure.h"
#include "model/blade_system.h"
#include "support/paper_blade.h"

namespace rotoraero {
namespace {

struct Reference {
  Eigen::VectorXd R;
  Eigen::Vector3d D;
  Eigen::MatrixXd J;  // rows [R; D] (D only with inflow), columns [y, y', y'', d]
};

// The field maps of BladeSystem: row g * kNumFields + f of s is field f at station g,
// Q = g c.
struct Maps {
  Eigen::MatrixXd s, g;
};
Maps FieldMaps(const BladeSystem& sys) {
  const Mesh& mesh = sys.blade_operator().mesh();
  const int n = sys.num_coordinates(), ns = mesh.num_stations();
  Maps m{Eigen::MatrixXd(ns * kNumFields, n), Eigen::MatrixXd(n, ns * kNumFields)};
  for (int f = 0; f < kNumFields; ++f) {
    const Eigen::MatrixXd sf = mesh.field(Field(f)) * sys.basis();
    for (int k = 0; k < ns; ++k) {
      m.s.row(k * kNumFields + f) = sf.row(k);
      m.g.col(k * kNumFields + f) = mesh.stations()[k].weight * sf.row(k).transpose();
    }
  }
  return m;
}

// BladeOperator::CoefficientJacobian itself (BladeSystem takes it for large bases only).
Reference StationLocalAd(const BladeSystem& sys, double psi, const Eigen::VectorXd& y,
                         const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                         const Eigen::Vector3d* d, const OperatorTerms& terms) {
  const Maps maps = FieldMaps(sys);
  const int n = sys.num_coordinates(), ns = sys.blade_operator().mesh().num_stations();
  const Eigen::VectorXd z[3] = {maps.s * y, maps.s * yd, maps.s * ydd};
  std::vector<std::array<Jet<double>, kNumFields>> jets(ns);
  for (int r = 0; r < ns * kNumFields; ++r)
    jets[r / kNumFields][r % kNumFields] = {z[0](r), z[1](r), z[2](r)};
  const std::array<double, 3> inflow =
      d ? std::array<double, 3>{(*d)(0), (*d)(1), (*d)(2)} : std::array<double, 3>{};
  std::vector<std::array<double, kNumFields>> c;
  std::array<double, 3> loads;
  Eigen::MatrixXd dq, dl;
  sys.blade_operator().CoefficientJacobian(psi, sys.operating_point(), jets, maps.s, terms,
                                           d ? &inflow : nullptr, &c, &dq, d ? &loads : nullptr,
                                           d ? &dl : nullptr);
  Reference out;
  Eigen::VectorXd cv(ns * kNumFields);
  for (int r = 0; r < ns * kNumFields; ++r) cv(r) = c[r / kNumFields][r % kNumFields];
  out.R = -(maps.g * cv);
  out.J.resize(n + (d ? 3 : 0), dq.cols());
  out.J.topRows(n) = -dq;
  if (d) {
    out.J.bottomRows(3) = dl;
    out.D = {loads[0], loads[1], loads[2]};
  }
  return out;
}

// Forward AD through BladeOperator::Coefficients with every input z = [y, y', y'', d]
// seeded at every station through the field maps, kAdChunk inputs per pass.
Reference WholeOperatorAd(const BladeSystem& sys, double psi, const Eigen::VectorXd& y,
                          const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                          const Eigen::Vector3d* d, const OperatorTerms& terms) {
  const BladeOperator& op = sys.blade_operator();
  const Mesh& mesh = op.mesh();
  const int n = sys.num_coordinates(), ns = mesh.num_stations();
  const Maps maps = FieldMaps(sys);
  const Eigen::MatrixXd& s = maps.s;
  const Eigen::MatrixXd& g = maps.g;
  const Eigen::VectorXd z[3] = {s * y, s * yd, s * ydd};
  const int nin = 3 * n + (d ? 3 : 0);
  Reference ref;
  ref.J.resize(n + (d ? 3 : 0), nin);
  std::vector<std::array<Jet<Ad>, kNumFields>> jets(ns);
  std::vector<std::array<Ad, kNumFields>> c;
  std::array<Ad, 3> inflow, loads;
  for (int k0 = 0; k0 < nin; k0 += kAdChunk) {
    const int nk = std::min(kAdChunk, nin - k0);
    for (int k = 0; k < ns; ++k)
      for (int f = 0; f < kNumFields; ++f) {
        const int r = k * kNumFields + f;
        Jet<Ad>& jt = jets[k][f];
        jt = {Ad(z[0](r), AdVector::Zero()), Ad(z[1](r), AdVector::Zero()),
              Ad(z[2](r), AdVector::Zero())};
        for (int i = 0; i < nk; ++i) {
          const int j = k0 + i;
          if (j >= 3 * n) break;
          Ad& x = j < n ? jt.v : j < 2 * n ? jt.d : jt.dd;
          x.derivatives()(i) = s(r, j % n);
        }
      }
    if (d)
      for (int k = 0; k < 3; ++k) {
        inflow[k] = Ad((*d)(k), AdVector::Zero());
        const int i = 3 * n + k - k0;
        if (i >= 0 && i < nk) inflow[k].derivatives()(i) = 1.0;
      }
    op.Coefficients(psi, sys.operating_point(), jets, &c, terms, d ? &inflow : nullptr,
                    d ? &loads : nullptr);
    Eigen::MatrixXd dc(ns * kNumFields, nk);
    Eigen::VectorXd cv(ns * kNumFields);
    for (int r = 0; r < ns * kNumFields; ++r) {
      dc.row(r) = c[r / kNumFields][r % kNumFields].derivatives().head(nk).transpose();
      cv(r) = c[r / kNumFields][r % kNumFields].value();
    }
    ref.J.block(0, k0, n, nk) = -(g * dc);
    ref.R = -(g * cv);
    if (d)
      for (int k = 0; k < 3; ++k) {
        ref.J.block(n + k, k0, 1, nk) = loads[k].derivatives().head(nk).transpose();
        ref.D(k) = loads[k].value();
      }
  }
  return ref;
}

// max |a - b| / max |b| over the column block [c0, c0 + nc) and the row block [r0, r0 + nr).
double BlockError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int r0, int nr, int c0,
                  int nc) {
  const double scale = b.block(r0, c0, nr, nc).cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 0.0);
  return (a - b).block(r0, c0, nr, nc).cwiseAbs().maxCoeff() / scale;
}

// A hingeless blade with offsets, twist, trapeze, precone and root offset, so every term
// of the operator is active, at a forward-flight operating point.
std::unique_ptr<BladeSystem> MakeBlade(const Structure& s, Coordinates coordinates, int modes,
                                       const AeroOptions& aero) {
  const OperatingPoint op{.theta0 = 8.0 * kDegToRad,
                          .theta1c = 1.0 * kDegToRad,
                          .theta1s = -3.0 * kDegToRad,
                          .mu = 0.3,
                          .lambda = 0.02,
                          .lambda_c = 0.01,
                          .lambda_s = -0.005};
  return MakeBladeSystem(s, RotorProperties{}, aero, {.modes = modes, .coordinates = coordinates},
                         op, BladeSystemOptions{});
}

Structure MakeStructure() {
  BladeProperties blade = testing_support::PaperTestBlade();
  blade.kA = Distribution(0.02);
  blade.km1 = Distribution(0.01);
  blade.root_offset = 0.05;
  blade.precone_deg = 2.0;
  return BuildStructure(blade, 5);
}

TEST(BladeSystemJacobianTest, StationLocalAdIsTheWholeOperatorAd) {
  const Structure s = MakeStructure();
  AeroOptions table;
  table.model = SectionModelType::kTable;
  table.table = std::make_shared<const AirfoilTable>(
      ReadC81File(std::string(ROTORAERO_SOURCE_DIR) + "/cases/airfoils/naca0012.c81"));
  // 4 modes: BladeSystem takes the whole-operator AD (also with the inflow states); 14
  // modes (like the default 12) and nodal: the station-local.
  const std::vector<std::pair<Coordinates, int>> bases = {
      {Coordinates::kModal, 4}, {Coordinates::kModal, 14}, {Coordinates::kNodal, 6}};
  for (const auto& [coordinates, modes] : bases)
    for (const AeroOptions& aero : {AeroOptions{}, table}) {
      const auto sys = MakeBlade(s, coordinates, modes, aero);
      const int n = sys->num_coordinates();
      SCOPED_TRACE(std::to_string(n) + " coordinates, " + SectionModelName(aero.model));
      // Deflections of a few per cent in modal coordinates (mass-normalized modes), a
      // few tenths of that per nodal dof.
      const double a = coordinates == Coordinates::kModal ? 0.03 : 0.005;
      for (double psi : {0.4, 2.3}) {
        Eigen::VectorXd y(n), yd(n), ydd(n);
        for (int i = 0; i < n; ++i) {
          y(i) = a * std::sin(1.3 * i + psi);
          yd(i) = a * std::cos(0.7 * i - psi);
          ydd(i) = a * std::sin(2.1 * i + 0.5);
        }
        Eigen::VectorXd R;
        Eigen::MatrixXd Ry, Ryd, Rydd;
        sys->Residual(psi, y, yd, ydd, &R, &Ry, &Ryd, &Rydd);
        Eigen::MatrixXd J(n, 3 * n);
        J << Ry, Ryd, Rydd;
        const Reference ref = WholeOperatorAd(*sys, psi, y, yd, ydd, nullptr, {});
        // The values come from the same operations on the same doubles.
        EXPECT_EQ(R, ref.R);
        const Reference local = StationLocalAd(*sys, psi, y, yd, ydd, nullptr, {});
        EXPECT_EQ(local.R, ref.R);
        for (int p = 0; p < 3; ++p) {
          EXPECT_LT(BlockError(J, ref.J, 0, n, p * n, n), 1e-13) << "part " << p;
          EXPECT_LT(BlockError(local.J, ref.J, 0, n, p * n, n), 1e-13) << "local, part " << p;
        }

        // With the inflow states and the disc loads (model/dynamic_inflow.h).
        const Eigen::Vector3d d(0.01, -0.004, 0.006);
        Eigen::VectorXd Ri;
        Eigen::Vector3d D;
        Eigen::MatrixXd Ji;
        sys->InflowResidual(psi, y, yd, ydd, d, &Ri, &D, &Ji);
        const Reference refi = WholeOperatorAd(*sys, psi, y, yd, ydd, &d, {});
        EXPECT_EQ(Ri, refi.R);
        EXPECT_EQ(D, refi.D);
        const Reference locali = StationLocalAd(*sys, psi, y, yd, ydd, &d, {});
        EXPECT_EQ(locali.R, refi.R);
        EXPECT_EQ(locali.D, refi.D);
        for (int p = 0; p < 4; ++p) {
          const int nc = p < 3 ? n : 3;
          for (const Eigen::MatrixXd* j : {static_cast<const Eigen::MatrixXd*>(&Ji), &locali.J}) {
            EXPECT_LT(BlockError(*j, refi.J, 0, n, p * n, nc), 1e-13) << "R, part " << p;
            EXPECT_LT(BlockError(*j, refi.J, n, 3, p * n, nc), 1e-13) << "D, part " << p;
          }
        }
      }
      // Each term alone (the station-local AD takes the inputs other than the jets of v',
      // w', phi in closed form, term by term), with and without the inflow states.
      {
        const double psi = 1.1;
        Eigen::VectorXd y(n), yd(n), ydd(n);
        for (int i = 0; i < n; ++i) {
          y(i) = a * std::cos(0.9 * i + psi);
          yd(i) = a * std::sin(1.7 * i - psi);
          ydd(i) = a * std::cos(0.4 * i + 0.3);
        }
        const Eigen::Vector3d d(-0.006, 0.003, 0.008);
        for (const OperatorTerms terms :
             {OperatorTerms{.inertia = true, .elastic = false, .aerodynamic = false},
              OperatorTerms{.inertia = false, .elastic = true, .aerodynamic = false},
              OperatorTerms{.inertia = false, .elastic = false, .aerodynamic = true}})
          for (const Eigen::Vector3d* di : {static_cast<const Eigen::Vector3d*>(nullptr), &d}) {
            SCOPED_TRACE(std::string(terms.inertia   ? "inertia"
                                     : terms.elastic ? "elastic"
                                                     : "air") +
                         (di ? ", inflow states" : ""));
            const Reference ref = WholeOperatorAd(*sys, psi, y, yd, ydd, di, terms);
            const Reference loc = StationLocalAd(*sys, psi, y, yd, ydd, di, terms);
            EXPECT_EQ(loc.R, ref.R);
            for (int p = 0; p < (di ? 4 : 3); ++p) {
              const int nc = p < 3 ? n : 3;
              // Parts that vanish identically (e.g. the elastic terms' in y'') vanish in both.
              if (ref.J.block(0, p * n, n, nc).isZero(0.0)) {
                EXPECT_TRUE(loc.J.block(0, p * n, n, nc).isZero(0.0)) << "part " << p;
              } else {
                EXPECT_LT(BlockError(loc.J, ref.J, 0, n, p * n, nc), 1e-13) << "part " << p;
              }
              if (di && terms.aerodynamic) {
                EXPECT_LT(BlockError(loc.J, ref.J, n, 3, p * n, nc), 1e-13) << "D, part " << p;
              }
            }
            if (di && terms.aerodynamic) {
              EXPECT_EQ(loc.D, ref.D);
            }
          }
      }

      // The structural mass M0 (inertia only, about the undeformed blade at psi = 0).
      const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
      const Reference m = WholeOperatorAd(
          *sys, 0.0, z, z, z, nullptr, {.inertia = true, .elastic = false, .aerodynamic = false});
      const Eigen::MatrixXd m0 = m.J.rightCols(n);
      const Reference ml = StationLocalAd(
          *sys, 0.0, z, z, z, nullptr, {.inertia = true, .elastic = false, .aerodynamic = false});
      EXPECT_LT(BlockError(ml.J, m.J, 0, n, 0, 3 * n), 1e-13);
      EXPECT_LT((sys->mass() - 0.5 * (m0 + m0.transpose())).cwiseAbs().maxCoeff() /
                    m0.cwiseAbs().maxCoeff(),
                1e-13);
    }
}

}  // namespace
}  // namespace rotoraero
