// The Taylor exponential of few-state Magnus exponents (solve/small_exponential.h)
// against Eigen's MatrixExponential of the augmented matrix [[Omega, w], [0, 0]]:
// complex, real distinct and repeated eigenvalues (a Jordan block), tiny and large
// norms (squarings), zero, 3 and 4 states.
#include "solve/small_exponential.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

namespace rotoraero {
namespace {

template <int N>
void ExpectLikeEigen(const Eigen::Matrix<double, N, N>& omega, const Eigen::Matrix<double, N, 1>& w,
                     double tolerance) {
  Eigen::Matrix<double, N + 1, N + 1> augmented = Eigen::Matrix<double, N + 1, N + 1>::Zero();
  augmented.template topLeftCorner<N, N>() = omega;
  augmented.template topRightCorner<N, 1>() = w;
  const Eigen::Matrix<double, N + 1, N + 1> reference = augmented.exp();
  Eigen::Matrix<double, N, N> E, E_alone;
  Eigen::Matrix<double, N, 1> g;
  SmallExponential<N>(omega, &w, &E, &g);
  SmallExponential<N>(omega, nullptr, &E_alone, nullptr);
  const Eigen::Matrix<double, N, N> E_ref = reference.template topLeftCorner<N, N>();
  const Eigen::Matrix<double, N, 1> g_ref = reference.template topRightCorner<N, 1>();
  EXPECT_LE((E - E_ref).norm(), tolerance * E_ref.norm()) << omega;
  EXPECT_LE((g - g_ref).norm(), tolerance * std::max(g_ref.norm(), w.norm())) << omega;
  EXPECT_EQ(E, E_alone);  // the forcing does not touch E
}

constexpr double kRoundOff = 8 * std::numeric_limits<double>::epsilon();

TEST(SmallExponentialTest, ComplexEigenvalues) {
  // A damped oscillator's Magnus exponent over h: eigenvalues h (-zeta w +- i w_d).
  for (double h : {1e-3, 0.05, 0.2, 1.0, 7.0}) {
    Eigen::Matrix2d omega;
    omega << 0.0, h, -1.27 * h, -0.69 * h;
    ExpectLikeEigen<2>(omega, Eigen::Vector2d(0.3 * h, -1.1 * h), kRoundOff);
  }
}

TEST(SmallExponentialTest, RealDistinctEigenvalues) {
  Eigen::Matrix2d omega;
  omega << -0.3, 0.2, 0.1, 0.05;  // eigenvalues about -0.35 and 0.1
  ExpectLikeEigen<2>(omega, Eigen::Vector2d(1.0, 2.0), kRoundOff);
  omega << -4.0, 1.0, 0.5, 2.5;  // |Omega|_1 > 1: squarings
  ExpectLikeEigen<2>(omega, Eigen::Vector2d(-0.7, 0.4), 64 * kRoundOff);
  omega << 0.0, 0.0, 0.0, -0.4;  // singular: phi1 is not Omega^-1 (e^Omega - I)
  ExpectLikeEigen<2>(omega, Eigen::Vector2d(1.0, 1.0), kRoundOff);
}

TEST(SmallExponentialTest, RepeatedEigenvalues) {
  Eigen::Matrix2d omega;
  omega << -0.2, 1e-3, 0.0, -0.2;  // a Jordan block
  ExpectLikeEigen<2>(omega, Eigen::Vector2d(0.5, -0.25), kRoundOff);
  omega << 0.1, 0.0, 0.0, 0.1;  // a multiple of I
  ExpectLikeEigen<2>(omega, Eigen::Vector2d(0.5, -0.25), kRoundOff);
  omega << 3.0, 2.0, -2.0, -1.0;  // eigenvalue 1 twice, not diagonalizable, squarings
  ExpectLikeEigen<2>(omega, Eigen::Vector2d(0.5, -0.25), 64 * kRoundOff);
}

TEST(SmallExponentialTest, ZeroIsTheIdentity) {
  Eigen::Matrix2d E;
  Eigen::Vector2d g;
  const Eigen::Vector2d w(0.3, -0.2);
  SmallExponential<2>(Eigen::Matrix2d::Zero(), &w, &E, &g);
  EXPECT_EQ(E, Eigen::Matrix2d::Identity());
  EXPECT_EQ(g, w);
}

TEST(SmallExponentialTest, ThreeAndFourStates) {
  Eigen::Matrix3d a3;
  a3 << 0.0, 0.1, 0.0, -0.2, -0.05, 0.03, 0.01, 0.0, -0.1;
  ExpectLikeEigen<3>(a3, Eigen::Vector3d(0.1, 0.2, 0.3), kRoundOff);
  ExpectLikeEigen<3>(20.0 * a3, Eigen::Vector3d(0.1, 0.2, 0.3), 64 * kRoundOff);
  Eigen::Matrix4d a4;
  a4 << 0, 0, 0.1, 0, 0, 0, 0, 0.1, -0.4, 0.05, -0.02, 0.01, 0.03, -2.5, 0.0, -0.04;
  ExpectLikeEigen<4>(a4, Eigen::Vector4d(0.0, 0.0, 0.01, -0.02), kRoundOff);
}

TEST(SmallExponentialTest, NonFiniteStaysNonFinite) {
  Eigen::Matrix2d omega;
  omega << std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0;
  Eigen::Matrix2d E;
  SmallExponential<2>(omega, nullptr, &E, nullptr);
  EXPECT_FALSE(E.allFinite());
}

}  // namespace
}  // namespace rotoraero
