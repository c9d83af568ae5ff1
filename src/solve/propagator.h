// Piecewise propagators of a linear periodic system q' = B(psi) q + f(psi) over one
// period (docs/solvers.md, "Propagator method", Eqs. P1-P5): on each of K equal intervals
// the fourth-order Magnus exponent from B at the two Gauss points (Blanes, Casas, Oteo &
// Ros, Phys. Rep. 470, 2009, Eq. 253; Iserles & Norsett, Phil. Trans. R. Soc. A 357,
// 1999), and the interval's particular solution from the exponential of the augmented
// matrix [[Omega, w], [0, 0]] (the same Magnus step for y = [q; 1]). The monodromy is the
// product of the propagators (Hsu 1974's piecewise approximation of the transition matrix).
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "solve/floquet.h"

namespace rotoraero {

// B(psi) and f(psi); f may be null (homogeneous problem, f = 0).
using LinearFunction = std::function<void(double psi, Eigen::MatrixXd* B, Eigen::VectorXd* f)>;

// The fourth-order Magnus exponent of one interval of length h from B at its two Gauss
// points t1 = (1/2 - sqrt(3)/6) h, t2 = (1/2 + sqrt(3)/6) h (Eq. P1):
//   Omega = h/2 (A1 + A2) + sqrt(3)/12 h^2 [A2, A1].
Eigen::MatrixXd MagnusExponent(const Eigen::MatrixXd& A1, const Eigen::MatrixXd& A2, double h);

// The Gauss points of interval k of K over [0, 2 pi).
void GaussPoints(int k, int intervals, double* psi1, double* psi2);

// `count` matrices of one size side by side in one allocation; [k] is the k-th (a block).
class MatrixSequence {
 public:
  void resize(Eigen::Index rows, Eigen::Index cols, int count) {
    data_.resize(rows, cols * count);
    cols_ = cols;
  }
  int size() const { return cols_ > 0 ? static_cast<int>(data_.cols() / cols_) : 0; }
  bool empty() const { return size() == 0; }
  auto operator[](int k) { return data_.middleCols(k * cols_, cols_); }
  auto operator[](int k) const { return data_.middleCols(k * cols_, cols_); }

 private:
  Eigen::MatrixXd data_;
  Eigen::Index cols_ = 0;
};

struct Propagators {
  MatrixSequence E;  // n x n: q(psi_{k+1}) = E_k q(psi_k) + g_k
  MatrixSequence g;  // n x 1; empty for a homogeneous problem
  int intervals() const { return E.size(); }
  // Phi(2 pi) = E_{K-1} ... E_0 (Eq. P3).
  Eigen::MatrixXd Monodromy() const;
  // q(psi_k), k = 0..K (psi_K = 2 pi), from q(0) (Eq. P4): column k.
  Eigen::MatrixXd March(const Eigen::VectorXd& q0) const;
};

// exp(Omega_k) of intervals k = 0..K-1 of length h from A = [A1_0, A2_0, A1_1, ...], B at
// their Gauss points (2K matrices), balanced once for all as ComputePropagators (work on
// the stack for a few states). Column j of `A` is the j-th matrix, n x n column-major; the
// exponentials go to *e (g empty).
void MagnusPropagators(const Eigen::MatrixXd& A, int n, double h, Propagators* e);
std::vector<Eigen::MatrixXd> MagnusPropagators(const std::vector<Eigen::MatrixXd>& A, double h);

// B and f at many azimuths at once: column j of *entries is [vec(B(psi_j)); f(psi_j)]
// (B column-major, n^2 + n rows; the f rows are ignored for a homogeneous problem).
using LinearSamples = std::function<void(const std::vector<double>& psi, Eigen::MatrixXd* entries)>;

// The K propagators (and particular increments if `forced`) of q' = B q + f, q of size n.
// B and f are asked for at the Gauss points of kGaussBlock intervals at a time.
Propagators ComputePropagators(const LinearSamples& Bf, int n, int intervals, bool forced);
// On the intervals [ends_k, ends_{k+1}] (increasing, from 0 to 2 pi): intervals that end
// where B or f jump keep the fourth order (docs/solvers.md Eq. P6).
Propagators ComputePropagators(const LinearSamples& Bf, int n, const std::vector<double>& ends,
                               bool forced);
// The ends of K equal intervals of [0, 2 pi] with the azimuths `breaks` (any real, taken
// modulo 2 pi) added as further ends: 0 = psi_0 < ... < 2 pi, the K + 1 equal ends kept.
std::vector<double> IntervalEnds(int intervals, const std::vector<double>& breaks);
Propagators ComputePropagators(const LinearFunction& Bf, int n, int intervals, bool forced);
inline constexpr int kGaussBlock = 32;

// Floquet analysis from K Magnus propagators: the transition matrix, its exponents
// (with `trusted`, see floquet.h), rhs_evaluations = 2 K evaluations of B, steps = K.
FloquetResult MagnusFloquet(const MatrixFunction& B, int n, int intervals);

}  // namespace rotoraero
