// The trigonometric interpolant (solve/periodic_interpolant.h): exact on trigonometric
// polynomials of degree < N/2, and EvaluateMany is Evaluate at many azimuths.
#include "solve/periodic_interpolant.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/constants.h"

namespace rotoraero {
namespace {

Eigen::Vector2d Trig(double psi) {
  return {1.0 + 0.5 * std::cos(psi) - 0.25 * std::sin(3.0 * psi),
          std::sin(2.0 * psi) + 0.1 * std::cos(7.0 * psi)};
}

TEST(PeriodicInterpolantTest, EvaluateManyIsEvaluateAtEachAzimuth) {
  const int N = 32;
  Eigen::MatrixXd samples(2, N);
  const auto psi_j = PeriodicInterpolant::Azimuths(N);
  for (int j = 0; j < N; ++j) samples.col(j) = Trig(psi_j[j]);
  const PeriodicInterpolant p(samples);
  std::vector<double> psi;
  for (int i = 0; i < 70; ++i) psi.push_back(-1.0 + 0.137 * i);  // beyond [0, 2 pi) too
  Eigen::MatrixXd many;
  p.EvaluateMany(psi, &many);
  ASSERT_EQ(many.rows(), 2);
  ASSERT_EQ(many.cols(), 70);
  Eigen::VectorXd x;
  for (int i = 0; i < 70; ++i) {
    p.Evaluate(psi[i], &x, nullptr);
    EXPECT_LT((many.col(i) - x).lpNorm<Eigen::Infinity>(), 1e-14) << psi[i];
    EXPECT_LT((many.col(i) - Trig(psi[i])).lpNorm<Eigen::Infinity>(), 1e-13) << psi[i];
  }
}

}  // namespace
}  // namespace rotoraero
