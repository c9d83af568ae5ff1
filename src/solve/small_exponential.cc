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
  // Horner: [T, t] <- I + (X / k) [[T, t], [0, 1]], k = m..1, X = [[a, w], [0, 0]].
  M T = M::Identity();
  V t = V::Zero();
  const V v = w ? V(*w * scale) : V::Zero();
  for (int k = m; k >= 1; --k) {
    const double r = 1.0 / k;
    if (w) t = r * (a * t + v);
    T = M::Identity() + r * (a * T);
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
