#include "solve/periodic_interpolant.h"

#include <cmath>
#include <map>

#include "core/constants.h"
#include "core/error.h"

namespace rotoraero {

const SampleAngles& SampleAnglesOf(int n) {
  thread_local std::map<int, SampleAngles> cache;
  SampleAngles& a = cache[n];
  if (a.cos.empty()) {
    a.cos.resize(n);
    a.sin.resize(n);
    for (int m = 0; m < n; ++m) {
      a.cos[m] = std::cos(2.0 * kPi * m / n);
      a.sin[m] = std::sin(2.0 * kPi * m / n);
    }
  }
  return a;
}

std::vector<double> PeriodicInterpolant::Azimuths(int n) {
  std::vector<double> psi(n);
  for (int j = 0; j < n; ++j) psi[j] = 2.0 * kPi * j / n;
  return psi;
}

PeriodicInterpolant::PeriodicInterpolant(const Eigen::MatrixXd& samples)
    : n_(static_cast<int>(samples.cols())), samples_(samples) {
  ROTORAERO_ASSERT(n_ >= 2);
  const SampleAngles& angles = SampleAnglesOf(n_);
  const int d = static_cast<int>(samples.rows());
  const int k_max = n_ / 2;
  cos_.setZero(d, k_max + 1);
  sin_.setZero(d, k_max + 1);
  for (int k = 0; k <= k_max; ++k) {
    // Nyquist and mean terms carry half the weight of the others.
    const bool half = k == 0 || (n_ % 2 == 0 && k == k_max);
    const double scale = (half ? 1.0 : 2.0) / n_;
    for (int j = 0; j < n_; ++j) {
      const int m = static_cast<int>(static_cast<long>(k) * j % n_);
      cos_.col(k) += scale * angles.cos[m] * samples.col(j);
      if (!half) sin_.col(k) += scale * angles.sin[m] * samples.col(j);
    }
  }
}

void PeriodicInterpolant::Evaluate(double psi, Eigen::VectorXd* x, Eigen::VectorXd* xdot) const {
  ROTORAERO_ASSERT(n_ > 0);
  const int k_max = static_cast<int>(cos_.cols()) - 1;
  // Work vectors kept per thread: Evaluate is called at every Gauss point.
  thread_local Eigen::VectorXd c, s, kc, ks;
  c.resize(k_max + 1);
  s.resize(k_max + 1);
  const double c1 = std::cos(psi), s1 = std::sin(psi);
  double ck = 1.0, sk = 0.0;
  c(0) = ck;
  s(0) = sk;
  for (int k = 1; k <= k_max; ++k) {  // angle-addition recurrence
    const double next = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = next;
    c(k) = ck;
    s(k) = sk;
  }
  if (x) {
    x->noalias() = cos_ * c;
    x->noalias() += sin_ * s;
  }
  if (xdot) {
    kc.resize(k_max + 1);
    ks.resize(k_max + 1);
    for (int k = 0; k <= k_max; ++k) {
      kc(k) = k * c(k);
      ks(k) = k * s(k);
    }
    xdot->noalias() = sin_ * kc;
    xdot->noalias() -= cos_ * ks;
  }
}

}  // namespace rotoraero
