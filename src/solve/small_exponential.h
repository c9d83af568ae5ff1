// The exponential of a few-state Magnus exponent and its particular increment, for the
// fixed-size paths of solve/propagator.cc: exp([[Omega, w], [0, 0]]) = [[E, g], [0, 1]]
// with E = exp(Omega), g = phi1(Omega) w = sum_k Omega^k w / (k + 1)!. A truncated
// Taylor series (Paterson-Stockmeyer evaluation) after scaling to |Omega|_1 <= 1, then squaring
// ([[E, g], [0, 1]]^2 = [[E^2, E g + g], [0, 1]]); the degree is the lowest whose
// remainder bound is below the unit round-off (Al-Mohy & Higham, SIAM J. Matrix Anal.
// Appl. 31, 2009, use the same series with a backward-error bound). For 2 to 4 states it
// needs no LU and no allocation, unlike Eigen's Pade; a closed form for 2 states would
// lose accuracy in phi1 at small Omega (the divided difference cancels, ~eps / |Omega|^2).
#pragma once

#include <Eigen/Core>

namespace rotoraero {

// E = exp(omega) and, if w is given, g = phi1(omega) w. N = 2, 3 or 4 (instantiated in
// small_exponential.cc).
template <int N>
void SmallExponential(const Eigen::Matrix<double, N, N>& omega,
                      const Eigen::Matrix<double, N, 1>* w, Eigen::Matrix<double, N, N>* E,
                      Eigen::Matrix<double, N, 1>* g);

}  // namespace rotoraero
