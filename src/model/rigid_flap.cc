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

namespace {

// The coefficients from sin psi, cos psi and sin 2 psi (one sincos per evaluation).
// (gamma/8)(1 + (4/3) mu sin psi)
double DampingOf(const RigidFlapParameters& p, double s) {
  return p.lock_number / 8.0 * (1.0 + 4.0 / 3.0 * p.mu * s);
}

// p^2 + (gamma/8)((4/3) mu cos psi + mu^2 sin 2 psi)
double StiffnessOf(const RigidFlapParameters& p, double c, double s2) {
  return p.flap_frequency * p.flap_frequency +
         p.lock_number / 8.0 * (4.0 / 3.0 * p.mu * c + p.mu * p.mu * s2);
}

// (gamma/8)[theta (1 + 8/3 mu s + 2 mu^2 s^2) + theta_tw (4/5 + 2 mu s + 4/3 mu^2 s^2)
//           - lambda (4/3 + 2 mu s)],  s = sin psi.
double ForcingOf(const RigidFlapParameters& p, double s, double c) {
  const double mu = p.mu;
  const double theta = p.theta0 + p.theta1c * c + p.theta1s * s;
  return p.lock_number / 8.0 *
         (theta * (1.0 + 8.0 / 3.0 * mu * s + 2.0 * mu * mu * s * s) +
          p.twist * (0.8 + 2.0 * mu * s + 4.0 / 3.0 * mu * mu * s * s) -
          p.inflow * (4.0 / 3.0 + 2.0 * mu * s));
}

}  // namespace

double RigidFlap::Damping(double psi) const { return DampingOf(p_, std::sin(psi)); }

double RigidFlap::Stiffness(double psi) const {
  return StiffnessOf(p_, std::cos(psi), std::sin(2.0 * psi));
}

double RigidFlap::Forcing(double psi) const { return ForcingOf(p_, std::sin(psi), std::cos(psi)); }

void RigidFlap::DoEvaluateJacobians(double psi, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qdot, Eigen::VectorXd* F,
                                    Eigen::MatrixXd* dFdq, Eigen::MatrixXd* dFdqdot) const {
  const double s = std::sin(psi), cp = std::cos(psi), s2 = std::sin(2.0 * psi);
  const double c = DampingOf(p_, s), k = StiffnessOf(p_, cp, s2);
  if (F) {
    F->resize(2);
    *F << q[1], ForcingOf(p_, s, cp) - c * q[1] - k * q[0];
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
