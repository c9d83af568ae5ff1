#include "solve/small_exponential.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotoraero {

template <int N>
void SmallExponential(const Eigen::Matrix<double, N, N>& omega,
                      const Eigen::Matrix<double, N, 1>* w, Eigen::Matrix<double, N, N>* E,
                      Eigen::Matrix<double, N, 1>* g) {
  using M = Eigen::Matrix<double, N, N>;
  using V = Eigen::Matrix<double, N, 1>;
  const double norm = omega.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 1.0 && std::isfinite(norm)) squarings = std::max(0, std::ilogb(norm) + 1);
  const double scale = std::ldexp(1.0, -squarings);
  const M a = omega * scale;
  const double nu = norm * scale;
  // Lowest degree m with nu^(m+1) / (m+1)! / (1 - nu / (m+2)) <= eps / 2, the bound of
  // the series' remainder (nu <= 1: m <= 18).
  int m = 1;
  double term = 0.5 * nu * nu;  // nu^(m+1) / (m+1)!
  while (m < 18 && term / (1.0 - nu / (m + 2)) > 0.5 * std::numeric_limits<double>::epsilon()) {
    ++m;
    term *= nu / (m + 1);
  }
  // Paterson & Stockmeyer (SIAM J. Comput. 2, 1973): with P = a^3,
  // E = sum_j P^j (c_3j I + c_3j+1 a + c_3j+2 a^2), c_k = 1/k! (0 beyond m), by Horner's
  // rule in P; g = sum_j P^j (d_3j v + d_3j+1 a v + d_3j+2 a^2 v), d_k = 1/(k+1)! (0 from
  // m on). About m / 3 + 2 products where Horner's rule in a takes m.
  constexpr double kInverseFactorial[20] = {1.0,
                                            1.0,
                                            1.0 / 2,
                                            1.0 / 6,
                                            1.0 / 24,
                                            1.0 / 120,
                                            1.0 / 720,
                                            1.0 / 5040,
                                            1.0 / 40320,
                                            1.0 / 362880,
                                            1.0 / 3628800,
                                            1.0 / 39916800,
                                            1.0 / 479001600,
                                            1.0 / 6227020800,
                                            1.0 / 87178291200,
                                            1.0 / 1307674368000,
                                            1.0 / 20922789888000,
                                            1.0 / 355687428096000,
                                            1.0 / 6402373705728000,
                                            1.0 / 121645100408832000};
  auto c = [&](int k) { return k <= m ? kInverseFactorial[k] : 0.0; };
  auto d = [&](int k) { return k < m ? kInverseFactorial[k + 1] : 0.0; };
  const M a2 = a * a;
  const M P = a2 * a;
  auto block = [&](int j) {
    M b = c(3 * j + 1) * a + c(3 * j + 2) * a2;
    b.diagonal().array() += c(3 * j);
    return b;
  };
  const int blocks = m / 3;
  M T = block(blocks);
  for (int j = blocks - 1; j >= 0; --j) T = block(j) + P * T;
  V t = V::Zero();
  if (w) {
    const V u0 = *w * scale, u1 = a * u0, u2 = a * u1;
    auto vector_block = [&](int j) {
      return V(d(3 * j) * u0 + d(3 * j + 1) * u1 + d(3 * j + 2) * u2);
    };
    t = vector_block(blocks);
    for (int j = blocks - 1; j >= 0; --j) t = vector_block(j) + P * t;
  }
  for (int s = 0; s < squarings; ++s) {
    if (w) t += T * t;
    T = (T * T).eval();
  }
  *E = T;
  if (w && g) *g = t;
}

template void SmallExponential<2>(const Eigen::Matrix2d&, const Eigen::Vector2d*, Eigen::Matrix2d*,
                                  Eigen::Vector2d*);
template void SmallExponential<3>(const Eigen::Matrix3d&, const Eigen::Vector3d*, Eigen::Matrix3d*,
                                  Eigen::Vector3d*);
template void SmallExponential<4>(const Eigen::Matrix4d&, const Eigen::Vector4d*, Eigen::Matrix4d*,
                                  Eigen::Vector4d*);

}  // namespace rotoraero
