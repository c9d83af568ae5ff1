#include "problems/textbook.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace rotoraero {

namespace {

void Resize(int n, Eigen::VectorXd* F, Eigen::MatrixXd* dFdq, Eigen::MatrixXd* dFdqdot) {
  if (F) F->resize(n);
  if (dFdq) dFdq->setZero(n, n);
  if (dFdqdot) dFdqdot->setZero(n, n);
}

}  // namespace

double MathieuSystem::Stiffness(double psi) const { return (a_ - 2.0 * q_ * std::cos(psi)) / 4.0; }

void MathieuSystem::DoEvaluateJacobians(double psi, const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& xdot, Eigen::VectorXd* F,
                                        Eigen::MatrixXd* dFdq, Eigen::MatrixXd* dFdqdot) const {
  Resize(2, F, dFdq, dFdqdot);
  const double k = Stiffness(psi);
  if (F) *F << x[1], -k * x[0];
  if (dFdq) *dFdq << 0.0, 1.0, -k, 0.0;
}

ConstantCoefficientSystem::ConstantCoefficientSystem(Eigen::MatrixXd A, Eigen::VectorXd c)
    : A_(std::move(A)), c_(std::move(c)) {
  ROTORAERO_ASSERT(A_.rows() == A_.cols() && A_.rows() > 0);
  if (c_.size() == 0) c_ = Eigen::VectorXd::Zero(A_.rows());
  ROTORAERO_ASSERT(c_.size() == A_.rows());
}

void ConstantCoefficientSystem::DoEvaluateJacobians(double psi, const Eigen::VectorXd& q,
                                                    const Eigen::VectorXd& qdot, Eigen::VectorXd* F,
                                                    Eigen::MatrixXd* dFdq,
                                                    Eigen::MatrixXd* dFdqdot) const {
  Resize(size(), F, dFdq, dFdqdot);
  if (F) *F = A_ * q + c_;
  if (dFdq) *dFdq = A_;
}

ModeReference ConstantCoefficientSystem::Modes() const {
  ModeReference modes;
  const int n = size();
  if (n % 2 != 0) return modes;
  const int m = n / 2;
  modes.projection = Eigen::MatrixXd::Identity(m, m);
  for (int i = 0; i < m; ++i) {
    modes.labels.push_back("mode" + std::to_string(i + 1));
    modes.types.push_back("mode");
    modes.frequencies.push_back(std::sqrt(std::max(0.0, -A_(m + i, i))));
  }
  return modes;
}

double ManufacturedDuffing::Forcing(double psi) const {
  const double c = std::cos(psi), s = std::sin(psi);
  const double x = p_.a * c + p_.b * s;
  const double xd = -p_.a * s + p_.b * c;
  const double xdd = -x;
  const double k = p_.k0 + p_.k1 * std::cos(2.0 * psi);
  return (1.0 + p_.alpha) * xdd + p_.c * xd + k * x + p_.eps * x * x * x;
}

Eigen::VectorXd ManufacturedDuffing::Exact(double psi) const {
  const double c = std::cos(psi), s = std::sin(psi);
  return Eigen::Vector2d(p_.a * c + p_.b * s, -p_.a * s + p_.b * c);
}

void ManufacturedDuffing::DoEvaluateJacobians(double psi, const Eigen::VectorXd& q,
                                              const Eigen::VectorXd& qdot, Eigen::VectorXd* F,
                                              Eigen::MatrixXd* dFdq,
                                              Eigen::MatrixXd* dFdqdot) const {
  Resize(2, F, dFdq, dFdqdot);
  const double k = p_.k0 + p_.k1 * std::cos(2.0 * psi);
  const double x = q[0], v = q[1];
  if (F) {
    *F << v, Forcing(psi) - p_.c * v - k * x - p_.eps * x * x * x - p_.alpha * qdot[1];
  }
  if (dFdq) *dFdq << 0.0, 1.0, -k - 3.0 * p_.eps * x * x, -p_.c;
  if (dFdqdot) (*dFdqdot)(1, 1) = -p_.alpha;
}

ModeReference ManufacturedDuffing::Modes() const {
  ModeReference modes;
  modes.labels = {"x"};
  modes.types = {"x"};
  modes.frequencies = {std::sqrt(p_.k0 / (1.0 + p_.alpha))};
  modes.projection = Eigen::MatrixXd::Identity(1, 1);
  return modes;
}

CoupledOscillators::CoupledOscillators(int modes, double coupling, double damping) : m_(modes) {
  ROTORAERO_ASSERT(modes > 0);
  static constexpr double kFrequencies[] = {0.7, 1.15, 1.6, 2.3, 3.1, 4.2, 5.3};
  w_.resize(m_);
  for (int i = 0; i < m_; ++i) w_[i] = i < 7 ? kFrequencies[i] : 5.3 + 1.1 * (i - 6);
  K0_ = w_.array().square().matrix().asDiagonal();
  C0_ = (2.0 * damping * w_).asDiagonal();
  C1_ = 0.3 * C0_;
  K1_.setZero(m_, m_);
  K2_.setZero(m_, m_);
  for (int i = 0; i < m_; ++i) {
    K1_(i, i) = 0.2 * w_[i];
    for (int j = 0; j < m_; ++j) {
      if (i == j) continue;
      const double scale = coupling * w_[i] * w_[j] / (1.0 + std::abs(i - j));
      K1_(i, j) = scale;
      K2_(i, j) = 0.5 * scale * ((i + j) % 2 == 0 ? 1.0 : -1.0);
    }
  }
}

void CoupledOscillators::Matrix(double psi, Eigen::MatrixXd* B) const {
  B->setZero(2 * m_, 2 * m_);
  B->topRightCorner(m_, m_).setIdentity();
  B->bottomLeftCorner(m_, m_) = -(K0_ + std::cos(psi) * K1_ + std::sin(2.0 * psi) * K2_);
  B->bottomRightCorner(m_, m_) = -(C0_ + std::sin(psi) * C1_);
}

void CoupledOscillators::DoEvaluateJacobians(double psi, const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& qdot, Eigen::VectorXd* F,
                                             Eigen::MatrixXd* dFdq,
                                             Eigen::MatrixXd* dFdqdot) const {
  Eigen::MatrixXd B;
  Matrix(psi, &B);
  Resize(size(), F, nullptr, dFdqdot);
  if (F) *F = B * q;
  if (dFdq) *dFdq = B;
}

ModeReference CoupledOscillators::Modes() const {
  ModeReference modes;
  modes.projection = Eigen::MatrixXd::Identity(m_, m_);
  for (int i = 0; i < m_; ++i) {
    modes.labels.push_back("mode" + std::to_string(i + 1));
    modes.types.push_back("mode");
    modes.frequencies.push_back(w_[i]);
  }
  return modes;
}

}  // namespace rotoraero
