#include "model/rigid_flap.h"

#include <cmath>

#include <fmt/format.h>

#include "core/error.h"

namespace rotoraero {

RigidFlap::RigidFlap(const RigidFlapParameters& parameters) : p_(parameters) {
  if (!(p_.lock_number >= 0.0)) {
    throw InputError("", "model.lock_number", fmt::format("must be >= 0, got {}", p_.lock_number));
  }
  if (!(p_.flap_frequency > 0.0)) {
    throw InputError("", "model.flap_frequency",
                     fmt::format("must be > 0, got {}", p_.flap_frequency));
  }
  if (!(p_.mu >= 0.0)) {
    throw InputError("", "flight.mu", fmt::format("must be >= 0, got {}", p_.mu));
  }
}

// (gamma/8)(1 + (4/3) mu sin psi)
double RigidFlap::Damping(double psi) const {
  return p_.lock_number / 8.0 * (1.0 + 4.0 / 3.0 * p_.mu * std::sin(psi));
}

// p^2 + (gamma/8)((4/3) mu cos psi + mu^2 sin 2 psi)
double RigidFlap::Stiffness(double psi) const {
  return p_.flap_frequency * p_.flap_frequency +
         p_.lock_number / 8.0 *
             (4.0 / 3.0 * p_.mu * std::cos(psi) + p_.mu * p_.mu * std::sin(2.0 * psi));
}

// (gamma/8)[theta (1 + 8/3 mu s + 2 mu^2 s^2) + theta_tw (4/5 + 2 mu s + 4/3 mu^2 s^2)
//           - lambda (4/3 + 2 mu s)],  s = sin psi.
double RigidFlap::Forcing(double psi) const {
  const double s = std::sin(psi), mu = p_.mu;
  const double theta = p_.theta0 + p_.theta1c * std::cos(psi) + p_.theta1s * s;
  return p_.lock_number / 8.0 *
         (theta * (1.0 + 8.0 / 3.0 * mu * s + 2.0 * mu * mu * s * s) +
          p_.twist * (0.8 + 2.0 * mu * s + 4.0 / 3.0 * mu * mu * s * s) -
          p_.inflow * (4.0 / 3.0 + 2.0 * mu * s));
}

void RigidFlap::DoEvaluateJacobians(double psi, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qdot, Eigen::VectorXd* F,
                                    Eigen::MatrixXd* dFdq, Eigen::MatrixXd* dFdqdot) const {
  const double c = Damping(psi), k = Stiffness(psi);
  if (F) {
    F->resize(2);
    *F << q[1], Forcing(psi) - c * q[1] - k * q[0];
  }
  if (dFdq) {
    dFdq->resize(2, 2);
    *dFdq << 0.0, 1.0, -k, -c;
  }
  if (dFdqdot) dFdqdot->setZero(2, 2);
}

ModeReference RigidFlap::Modes() const {
  ModeReference modes;
  modes.labels = {"flap1"};
  modes.types = {"flap"};
  modes.frequencies = {p_.flap_frequency};
  modes.projection = Eigen::MatrixXd::Identity(1, 1);
  return modes;
}

}  // namespace rotoraero
