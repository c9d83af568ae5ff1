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

// The harmonics of EvaluateMany's azimuths are kept per thread: asking again for the
// same azimuths, or with another interpolant of the same N, gives the same values.
TEST(PeriodicInterpolantTest, EvaluateManyRepeatsItself) {
  const int N = 16;
  Eigen::MatrixXd samples(2, N), other(1, N);
  const auto psi_j = PeriodicInterpolant::Azimuths(N);
  for (int j = 0; j < N; ++j) {
    samples.col(j) = Trig(psi_j[j]);
    other(0, j) = std::cos(2.0 * psi_j[j]);
  }
  const PeriodicInterpolant p(samples), q(other);
  std::vector<double> psi{0.1, 0.7, 2.0};
  Eigen::MatrixXd first, again, x;
  p.EvaluateMany(psi, &first);
  q.EvaluateMany(psi, &x);
  p.EvaluateMany(psi, &again);
  EXPECT_EQ(first, again);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(x(0, i), std::cos(2.0 * psi[i]), 1e-14);
  psi[1] = 0.8;  // other azimuths: not the kept table
  p.EvaluateMany(psi, &again);
  EXPECT_EQ(first.col(0), again.col(0));
  EXPECT_LT((again.col(1) - Trig(0.8)).lpNorm<Eigen::Infinity>(), 1e-13);
  // More tables than are kept, and a large one that is not kept.
  for (int i = 0; i < 40; ++i) p.EvaluateMany({0.01 * i}, &x);
  std::vector<double> many(10000, 0.3);
  p.EvaluateMany(many, &x);
  EXPECT_LT((x.col(9999) - Trig(0.3)).lpNorm<Eigen::Infinity>(), 1e-13);
  p.EvaluateMany({0.1, 0.7, 2.0}, &again);
  EXPECT_EQ(first, again);
}

// A piecewise-smooth function: sin psi + 0.3 cos 2 psi, plus (1 + 0.5 sin psi) on
// [a, b). Its jumps at a and b are +-(1 + 0.5 sin), those of its slope +-0.5 cos.
constexpr double kA = 3.7, kB = 5.2;
double Piecewise(double psi) {
  const double t = psi - 2.0 * kPi * std::floor(psi / (2.0 * kPi));
  const double inside = (t >= kA && t < kB) ? 1.0 + 0.5 * std::sin(t) : 0.0;
  return std::sin(t) + 0.3 * std::cos(2.0 * t) + inside;
}

// Largest error over 2000 azimuths of the interpolant of N samples, the jumps removed
// (values only, or values and slopes) or not.
double PiecewiseError(int N, bool jumps, bool slopes) {
  Eigen::MatrixXd samples(1, N);
  const auto psi_j = PeriodicInterpolant::Azimuths(N);
  for (int j = 0; j < N; ++j) samples(0, j) = Piecewise(psi_j[j]);
  Eigen::MatrixXd J(1, 2), D(1, 2);
  J << 1.0 + 0.5 * std::sin(kA), -(1.0 + 0.5 * std::sin(kB));
  D << 0.5 * std::cos(kA), -0.5 * std::cos(kB);
  const PeriodicInterpolant p =
      jumps ? PeriodicInterpolant(samples, {kA, kB - 2.0 * kPi}, J, slopes ? D : Eigen::MatrixXd())
            : PeriodicInterpolant(samples);
  double worst = 0.0;
  Eigen::VectorXd x;
  for (int i = 0; i < 2000; ++i) {
    const double psi = 2.0 * kPi * (i + 0.5) / 2000.0;
    p.Evaluate(psi, &x, nullptr);
    worst = std::max(worst, std::abs(x(0) - Piecewise(psi)));
  }
  return worst;
}

// Krylov-Lanczos (docs/solvers.md Eq. P6): with the jumps removed the interpolant
// converges; without, the Gibbs overshoot stays at about 9 % of the jump.
TEST(PeriodicInterpolantTest, JumpsRemovedConvergeWhereGibbsDoesNot) {
  EXPECT_GT(PiecewiseError(64, false, false), 0.05);
  EXPECT_GT(PiecewiseError(256, false, false), 0.05);
  // Values only: a kink remains, the largest error ~ 1/N (measured 2.9e-3 and 1.0e-3 at
  // 128 and 256 samples, as an independent numpy computation).
  const double v128 = PiecewiseError(128, true, false), v256 = PiecewiseError(256, true, false);
  EXPECT_LT(v128, 5e-3);
  EXPECT_LT(v256, v128 / 2.0);
  // Values and slopes: C1, ~ 1/N^2 (measured 2.6e-5 and 6.8e-6).
  const double s128 = PiecewiseError(128, true, true), s256 = PiecewiseError(256, true, true);
  EXPECT_LT(s128, v128 / 50.0);
  EXPECT_LT(s256, s128 / 3.0);
}

TEST(PeriodicInterpolantTest, JumpTermsAreExactOnASawtooth) {
  // x = 2 H(psi - 1) + 3 G(psi - 4) is reproduced exactly (zero smooth remainder), with
  // its derivative -2 / (2 pi) + 3 H(psi - 4).
  const int N = 16;
  Eigen::MatrixXd samples(1, N);
  const auto psi_j = PeriodicInterpolant::Azimuths(N);
  auto x = [](double psi) {
    return 2.0 * PeriodicInterpolant::Sawtooth(psi - 1.0) +
           3.0 * PeriodicInterpolant::SawtoothIntegral(psi - 4.0);
  };
  for (int j = 0; j < N; ++j) samples(0, j) = x(psi_j[j]);
  Eigen::MatrixXd J(1, 2), D(1, 2);
  J << 2.0, 0.0;
  D << 0.0, 3.0;
  const PeriodicInterpolant p(samples, {1.0, 4.0}, J, D);
  Eigen::VectorXd v, vdot;
  for (double psi : {0.3, 0.999, 1.001, 2.5, 3.99, 4.01, 6.0, 7.5}) {
    p.Evaluate(psi, &v, &vdot);
    EXPECT_NEAR(v(0), x(psi), 1e-13) << psi;
    EXPECT_NEAR(vdot(0), -2.0 / (2.0 * kPi) + 3.0 * PeriodicInterpolant::Sawtooth(psi - 4.0), 1e-13)
        << psi;
  }
  EXPECT_NEAR(p.Mean()(0), 3.0 * kPi / 6.0, 1e-13);  // mean H = 0, mean G = pi / 6
  EXPECT_DOUBLE_EQ(PeriodicInterpolant::Sawtooth(0.0), 0.5);
  EXPECT_NEAR(PeriodicInterpolant::Sawtooth(-1e-12), -0.5, 1e-12);
  EXPECT_NEAR(PeriodicInterpolant::SawtoothIntegral(2.0 * kPi - 1e-12), 0.0, 1e-12);
}

}  // namespace
}  // namespace rotoraero
