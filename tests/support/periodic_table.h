// B(psi) sampled at K equally spaced azimuths as the trigonometric interpolant that the
// label continuation reads (solve/periodic_interpolant.h): shared by its tests.
#pragma once

#include <Eigen/Core>

#include "solve/periodic_interpolant.h"

namespace rotoraero::testing_support {

// B(psi, &b) fills the n x n matrix b.
template <class MatrixAt>
PeriodicInterpolant Table(const MatrixAt& B, int n, int K = 64) {
  Eigen::MatrixXd t(n * n, K);
  Eigen::MatrixXd b(n, n);
  const auto psi = PeriodicInterpolant::Azimuths(K);
  for (int j = 0; j < K; ++j) {
    B(psi[j], &b);
    t.col(j) = Eigen::Map<const Eigen::VectorXd>(b.data(), n * n);
  }
  return PeriodicInterpolant(t);
}

}  // namespace rotoraero::testing_support
