#include "model/blade_system.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>

#include "aero/factory.h"
#include "aero/quasi_steady.h"
#include "core/error.h"
#include "core/phase_timer.h"

namespace rotoraero {

namespace {

// Forward AD through the whole operator (BladeOperator::Coefficients) costs one pass per
// kAdChunk of the 3n (3n + 3 with inflow) inputs; the station-local AD
// (BladeOperator::CoefficientJacobian) two passes per station and the chain rule. One
// Jacobian (bench/blade_system_bench, each route forced, CPU medians of 5, two rounds,
// load 3.7-4.9, session 12): 4 modes (2 passes) 95-101 us whole against 123 us local;
// 6 modes (3 passes) 144-153 against 133-137 us; 8 modes (3 passes) 149-159 against
// 143 us; 10 modes (4 passes) 203-217 against 159 us; 12 modes (5 passes) 252-263
// against 168 us. The station-local AD serves from 3 passes (bases of 6 modes and more,
// 5 with the inflow states, the nodal model).
constexpr int kStationLocalPasses = 3;
bool StationLocal(int inputs) { return (inputs + kAdChunk - 1) / kAdChunk >= kStationLocalPasses; }

// Q = sum_g w_g S_g^T c_g (Q = g c), its Jacobian `dforces` with respect to
// z = [y, y', y''] (and the inflow states d when `d` is non-null) and the disc loads with
// theirs (if `disc` is non-null), by forward AD through the whole operator: input j of z
// seeded at every station through the field map s (row g * kNumFields + f is field f at
// station g), kAdChunk inputs per pass.
void WholeOperatorAd(const BladeOperator& op, double psi, const OperatingPoint& point,
                     const Eigen::MatrixXd& s, const Eigen::MatrixXd& g,
                     const std::vector<std::array<Jet<double>, kNumFields>>& fields,
                     const OperatorTerms& terms, const std::array<double, 3>* d,
                     std::vector<std::array<double, kNumFields>>* coeffs, Eigen::MatrixXd* dforces,
                     std::array<double, 3>* disc, Eigen::MatrixXd* ddisc) {
  const int n = static_cast<int>(s.cols()), ns = static_cast<int>(fields.size());
  const int nin = 3 * n + (d ? 3 : 0);
  dforces->resize(n, nin);
  if (disc) ddisc->resize(3, nin);
  std::vector<std::array<Jet<Ad>, kNumFields>> jets(ns);
  std::vector<std::array<Ad, kNumFields>> c;
  std::array<Ad, 3> inflow, loads;
  Eigen::MatrixXd dc(ns * kNumFields, kAdChunk);
  for (int k0 = 0; k0 < nin; k0 += kAdChunk) {
    const int nk = std::min(kAdChunk, nin - k0);
    for (int k = 0; k < ns; ++k)
      for (int f = 0; f < kNumFields; ++f)
        jets[k][f] = {Ad(fields[k][f].v, AdVector::Zero()), Ad(fields[k][f].d, AdVector::Zero()),
                      Ad(fields[k][f].dd, AdVector::Zero())};
    for (int i = 0; i < nk; ++i) {
      const int j = k0 + i;
      if (j >= 3 * n) break;
      const int part = j / n;
      const auto col = s.col(j % n);
      for (int k = 0; k < ns; ++k)
        for (int f = 0; f < kNumFields; ++f) {
          Jet<Ad>& jt = jets[k][f];
          Ad& x = part == 0 ? jt.v : part == 1 ? jt.d : jt.dd;
          x.derivatives()(i) = col(k * kNumFields + f);
        }
    }
    if (d)
      // Inputs j in [3n, 3n + 3) are the inflow states d_(j - 3n).
      for (int k = 0; k < 3; ++k) {
        inflow[k] = Ad((*d)[k], AdVector::Zero());
        const int i = 3 * n + k - k0;
        if (i >= 0 && i < nk) inflow[k].derivatives()(i) = 1.0;
      }
    op.Coefficients(psi, point, jets, &c, terms, d ? &inflow : nullptr, disc ? &loads : nullptr);
    for (int r = 0; r < ns * kNumFields; ++r)
      dc.row(r) = c[r / kNumFields][r % kNumFields].derivatives().transpose();
    dforces->middleCols(k0, nk) = g * dc.leftCols(nk);
    if (disc)
      for (int k = 0; k < 3; ++k)
        ddisc->block(k, k0, 1, nk) = loads[k].derivatives().head(nk).transpose();
  }
  coeffs->resize(ns);
  for (int r = 0; r < ns * kNumFields; ++r)
    (*coeffs)[r / kNumFields][r % kNumFields] = c[r / kNumFields][r % kNumFields].value();
  if (disc)
    for (int k = 0; k < 3; ++k) (*disc)[k] = loads[k].value();
}

}  // namespace

BladeSystem::BladeSystem(BladeOperator op, const OperatingPoint& point, Eigen::MatrixXd basis,
                         ModeReference modes, const BladeSystemOptions& options)
    : op_(std::move(op)),
      point_(point),
      basis_(std::move(basis)),
      modes_(std::move(modes)),
      options_(options) {
  const Mesh& mesh = op_.mesh();
  ROTORAERO_ASSERT(basis_.rows() == mesh.num_dofs());
  n_ = static_cast<int>(basis_.cols());
  ns_ = mesh.num_stations();
  s_.resize(ns_ * kNumFields, n_);
  g_.resize(n_, ns_ * kNumFields);
  for (int f = 0; f < kNumFields; ++f) {
    Eigen::MatrixXd sf = mesh.field(Field(f)) * basis_;
    for (int g = 0; g < ns_; ++g) {
      s_.row(g * kNumFields + f) = sf.row(g);
      g_.col(g * kNumFields + f) = mesh.stations()[g].weight * sf.row(g).transpose();
    }
  }
  // M0 = dR/dy'' about the undeformed blade at the operating point's psi = 0 pitch,
  // without air (the structural mass; aerodynamic apparent mass stays in A).
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n_);
  Eigen::MatrixXd jac;
  ResidualJacobianAd(0.0, z, z, z, {.inertia = true, .elastic = false, .aerodynamic = false}, &jac);
  m0_ = jac.rightCols(n_);
  m0_ = 0.5 * (m0_ + m0_.transpose()).eval();
  m0_inv_ = m0_.inverse();
}

template <class T>
void BladeSystem::FieldJets(const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                            const Eigen::VectorXd& ydd,
                            std::vector<std::array<Jet<T>, kNumFields>>* jets) const {
  Eigen::VectorXd a = s_ * y, b = s_ * yd, c = s_ * ydd;
  jets->resize(ns_);
  for (int g = 0; g < ns_; ++g)
    for (int f = 0; f < kNumFields; ++f) {
      int r = g * kNumFields + f;
      (*jets)[g][f] = {T(a(r)), T(b(r)), T(c(r))};
    }
}

double BladeSystem::FieldAt(Field f, int g, const Eigen::VectorXd& y) const {
  return s_.row(g * kNumFields + f).dot(y);
}

void BladeSystem::ResidualValue(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                const Eigen::VectorXd& ydd, Eigen::VectorXd* R) const {
  std::vector<std::array<Jet<double>, kNumFields>> jets;
  FieldJets(y, yd, ydd, &jets);
  std::vector<std::array<double, kNumFields>> c;
  op_.Coefficients(psi, point_, jets, &c, options_.terms);
  Eigen::Map<const Eigen::VectorXd> cv(c.data()->data(), ns_ * kNumFields);
  *R = -(g_ * cv);
}

void BladeSystem::ResidualJacobianAd(double psi, const Eigen::VectorXd& y,
                                     const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                                     const OperatorTerms& terms, Eigen::MatrixXd* J,
                                     Eigen::VectorXd* R) const {
  std::vector<std::array<Jet<double>, kNumFields>> jets;
  FieldJets(y, yd, ydd, &jets);
  std::vector<std::array<double, kNumFields>> c;
  Eigen::MatrixXd dq;
  if (StationLocal(3 * n_))
    op_.CoefficientJacobian(psi, point_, jets, s_, terms, nullptr, &c, &dq);
  else
    WholeOperatorAd(op_, psi, point_, s_, g_, jets, terms, nullptr, &c, &dq, nullptr, nullptr);
  *J = -dq;
  if (R) {
    // The values are those of ResidualValue: the same operations on the same doubles.
    Eigen::Map<const Eigen::VectorXd> cv(c.data()->data(), ns_ * kNumFields);
    *R = -(g_ * cv);
  }
}

void BladeSystem::InflowResidualValue(double psi, const Eigen::VectorXd& y,
                                      const Eigen::VectorXd& yd, const Eigen::VectorXd& ydd,
                                      const Eigen::Vector3d& d, Eigen::VectorXd* R,
                                      Eigen::Vector3d* D) const {
  std::vector<std::array<Jet<double>, kNumFields>> jets;
  FieldJets(y, yd, ydd, &jets);
  std::vector<std::array<double, kNumFields>> c;
  const std::array<double, 3> inflow = {d(0), d(1), d(2)};
  std::array<double, 3> loads;
  op_.Coefficients(psi, point_, jets, &c, options_.terms, &inflow, &loads);
  Eigen::Map<const Eigen::VectorXd> cv(c.data()->data(), ns_ * kNumFields);
  *R = -(g_ * cv);
  *D = {loads[0], loads[1], loads[2]};
}

void BladeSystem::InflowResidual(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                                 const Eigen::VectorXd& ydd, const Eigen::Vector3d& d,
                                 Eigen::VectorXd* R, Eigen::Vector3d* D, Eigen::MatrixXd* J) const {
  Eigen::VectorXd r0;
  Eigen::Vector3d d0;
  InflowResidualValue(psi, y, yd, ydd, d, &r0, &d0);
  if (R) *R = r0;
  if (D) *D = d0;
  if (!J) return;
  const int nin = 3 * n_ + 3;
  J->resize(n_ + 3, nin);
  if (options_.jacobian == JacobianMethod::kFiniteDifference) {
    // Celi & Friedmann Eqs. (20)-(21), as Residual.
    const double h = options_.fd_step;
    Eigen::VectorXd z[3] = {y, yd, ydd}, r1;
    Eigen::Vector3d dd = d, d1;
    for (int j = 0; j < nin; ++j) {
      const int part = j / n_;
      if (part < 3) {
        const double saved = z[part](j % n_);
        z[part](j % n_) += h;
        InflowResidualValue(psi, z[0], z[1], z[2], dd, &r1, &d1);
        z[part](j % n_) = saved;
      } else {
        const int k = j - 3 * n_;
        dd(k) += h;
        InflowResidualValue(psi, z[0], z[1], z[2], dd, &r1, &d1);
        dd(k) = d(k);
      }
      J->col(j).head(n_) = (r1 - r0) / h;
      J->col(j).tail(3) = (d1 - d0) / h;
    }
    return;
  }
  std::vector<std::array<Jet<double>, kNumFields>> jets;
  FieldJets(y, yd, ydd, &jets);
  std::vector<std::array<double, kNumFields>> c;
  const std::array<double, 3> inflow = {d(0), d(1), d(2)};
  std::array<double, 3> loads;
  Eigen::MatrixXd dq, dl;
  if (StationLocal(nin))
    op_.CoefficientJacobian(psi, point_, jets, s_, options_.terms, &inflow, &c, &dq, &loads, &dl);
  else
    WholeOperatorAd(op_, psi, point_, s_, g_, jets, options_.terms, &inflow, &c, &dq, &loads, &dl);
  J->topRows(n_) = -dq;
  J->bottomRows(3) = dl;
}

void BladeSystem::Residual(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yd,
                           const Eigen::VectorXd& ydd, Eigen::VectorXd* R, Eigen::MatrixXd* Ry,
                           Eigen::MatrixXd* Ryd, Eigen::MatrixXd* Rydd) const {
  if (!Ry && !Ryd && !Rydd) {
    if (R) ResidualValue(psi, y, yd, ydd, R);
    return;
  }
  Eigen::MatrixXd J(n_, 3 * n_);
  if (options_.jacobian == JacobianMethod::kAutomatic) {
    // R from the AD evaluation's values.
    ResidualJacobianAd(psi, y, yd, ydd, options_.terms, &J, R);
  } else {
    Eigen::VectorXd r0;
    ResidualValue(psi, y, yd, ydd, &r0);
    if (R) *R = r0;
    // Celi & Friedmann Eqs. (20)-(21): forward differences with step h.
    const double h = options_.fd_step;
    Eigen::VectorXd z[3] = {y, yd, ydd}, r1;
    for (int part = 0; part < 3; ++part)
      for (int j = 0; j < n_; ++j) {
        Eigen::VectorXd saved = z[part];
        z[part](j) += h;
        ResidualValue(psi, z[0], z[1], z[2], &r1);
        z[part] = saved;
        J.col(part * n_ + j) = (r1 - r0) / h;
      }
  }
  if (Ry) *Ry = J.leftCols(n_);
  if (Ryd) *Ryd = J.middleCols(n_, n_);
  if (Rydd) *Rydd = J.rightCols(n_);
}

void BladeSystem::DoEvaluateJacobians(double psi, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qdot, Eigen::VectorXd* F,
                                      Eigen::MatrixXd* dFdq, Eigen::MatrixXd* dFdqdot) const {
  PhaseScope phase(Phase::kProjection);
  const int n = n_;
  Eigen::VectorXd y = q.head(n), yd = q.tail(n), ydd = qdot.tail(n);
  const bool jac = dFdq || dFdqdot;
  Eigen::VectorXd R;
  Eigen::MatrixXd Ry, Ryd, Rydd;
  Residual(psi, y, yd, ydd, &R, jac ? &Ry : nullptr, jac ? &Ryd : nullptr, jac ? &Rydd : nullptr);
  if (F) {
    F->resize(2 * n);
    F->head(n) = yd;
    F->tail(n) = ydd - m0_inv_ * R;
  }
  if (dFdq) {
    dFdq->setZero(2 * n, 2 * n);
    dFdq->block(0, n, n, n).setIdentity();
    dFdq->block(n, 0, n, n) = -m0_inv_ * Ry;
    dFdq->block(n, n, n, n) = -m0_inv_ * Ryd;
  }
  if (dFdqdot) {
    dFdqdot->setZero(2 * n, 2 * n);
    dFdqdot->block(n, n, n, n) = Eigen::MatrixXd::Identity(n, n) - m0_inv_ * Rydd;
  }
}

int BladeSystem::num_switches() const {
  const bool air = op_.aero() && op_.air_density() > 0.0 && options_.terms.aerodynamic;
  return air ? ns_ : 0;
}

void BladeSystem::DoSwitches(double psi, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                             Eigen::VectorXd* s) const {
  std::vector<std::array<Jet<double>, kNumFields>> jets;
  FieldJets(Eigen::VectorXd(q.head(n_)), Eigen::VectorXd(q.tail(n_)),
            Eigen::VectorXd(qdot.tail(n_)), &jets);
  const std::vector<double> u_T = op_.TangentialVelocities(psi, point_, jets);
  *s = Eigen::Map<const Eigen::VectorXd>(u_T.data(), ns_);
}

BasisChoice ChooseBasis(const Structure& s, const BasisOptions& o, double theta0) {
  BasisChoice b;
  const Mesh& mesh = s.mesh;
  const int nd = mesh.num_dofs();
  ModeSet set = ComputeModes(mesh, {.uncoupled = o.basis == Basis::kUncoupled, .theta = theta0});
  std::vector<Mode>& chosen = b.chosen;
  if (o.basis == Basis::kCoupled) {
    if (o.modes > nd)
      throw InputError("", "solution.modes",
                       "more modes than the mesh's " + std::to_string(nd) + " degrees of freedom");
    chosen.assign(set.modes.begin(), set.modes.begin() + o.modes);
  } else {
    for (const char* t : {"flap", "lag", "torsion"}) {
      auto m = ModesOfType(set, t, o.modes_per_dof);
      if (static_cast<int>(m.size()) < o.modes_per_dof)
        throw InputError("", "solution.modes_per_dof", "more than the mesh has");
      chosen.insert(chosen.end(), m.begin(), m.end());
    }
    std::stable_sort(chosen.begin(), chosen.end(),
                     [](const Mode& a, const Mode& c) { return a.omega_sq < c.omega_sq; });
  }
  const int n = static_cast<int>(chosen.size());
  if (o.coordinates == Coordinates::kModal) {
    b.basis.resize(nd, n);
    for (int i = 0; i < n; ++i) b.basis.col(i) = chosen[i].shape;
    b.modes.projection = Eigen::MatrixXd::Identity(n, n);
  } else {
    b.basis = Eigen::MatrixXd::Identity(nd, nd);
    // Modal amplitudes of a nodal displacement: a = Phi^T M y (mass-normalized Phi).
    Eigen::MatrixXd phi(nd, n);
    for (int i = 0; i < n; ++i) phi.col(i) = chosen[i].shape;
    b.modes.projection = phi.transpose() * set.operators.mass;
    b.modes.shapes = phi;
    // Start of the label continuation: the vacuum structure about the undeflected blade,
    // y'' = -M^{-1} K y, whose modes include the labelled ones (solve/mode_continuation.h).
    b.modes.start = Eigen::MatrixXd::Zero(2 * nd, 2 * nd);
    b.modes.start.topRightCorner(nd, nd).setIdentity();
    b.modes.start.bottomLeftCorner(nd, nd) =
        -set.operators.mass.llt().solve(set.operators.stiffness);
  }
  for (const Mode& m : chosen) {
    b.modes.labels.push_back(m.label);
    b.modes.types.push_back(m.type);
    b.modes.frequencies.push_back(m.frequency);
  }
  return b;
}

std::unique_ptr<BladeSystem> MakeBladeSystem(const Structure& s, const RotorProperties& rotor,
                                             const AeroOptions& aero, const BasisOptions& basis,
                                             const OperatingPoint& point,
                                             const BladeSystemOptions& options,
                                             std::vector<Mode>* chosen) {
  const Mesh& mesh = s.mesh;
  double flap_inertia = 0.0;
  for (const auto& st : mesh.stations())
    flap_inertia += st.weight * st.mass * std::pow(mesh.root_offset() + st.x, 2);
  std::shared_ptr<const SectionModel> section;
  double rho = 0.0;
  if (rotor.lock_number > 0.0) {
    section = MakeSectionModel(aero,
                               {.lift_slope = rotor.lift_slope,
                                .drag_coefficient = rotor.drag_coefficient,
                                .moment_coefficient = rotor.moment_coefficient},
                               rotor.tip_mach);
    rho = AirDensityFromLockNumber(rotor.lock_number, rotor.lift_slope, mesh.chord(), flap_inertia);
  }
  BasisChoice b = ChooseBasis(s, basis, point.theta0);
  if (chosen) *chosen = b.chosen;
  return std::make_unique<BladeSystem>(BladeOperator(mesh, section, rho), point, std::move(b.basis),
                                       std::move(b.modes), options);
}

}  // namespace rotoraero
