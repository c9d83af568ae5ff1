// Trigonometric interpolation of a 2 pi-periodic vector function from N equally
// spaced samples psi_j = 2 pi j / N: spectrally accurate for smooth periodic functions,
// with an exact derivative of the interpolant. Used for the periodic response q^k(psi)
// and for the tabulated linearization B^k(psi), f^k(psi) of quasilinearization.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace rotoraero {

// cos and sin of the n sample angles 2 pi m / n, m = 0..n-1 (k psi_j is the angle of
// m = k j mod n): computed once per thread and n, so that the discrete Fourier sums
// of equally spaced samples need no trigonometric calls.
struct SampleAngles {
  std::vector<double> cos, sin;
};
const SampleAngles& SampleAnglesOf(int n);

class PeriodicInterpolant {
 public:
  PeriodicInterpolant() = default;
  // Column j of `samples` is the value at psi_j = 2 pi j / N (N = samples.cols() >= 2).
  explicit PeriodicInterpolant(const Eigen::MatrixXd& samples);

  static std::vector<double> Azimuths(int n);  // psi_j, j = 0..n-1

  bool empty() const { return n_ == 0; }
  int samples() const { return n_; }
  int dimension() const { return static_cast<int>(coefficients_.rows()); }
  // Value and derivative at psi (any real psi); either may be null.
  void Evaluate(double psi, Eigen::VectorXd* x, Eigen::VectorXd* xdot) const;
  // Values at many azimuths: column j of *x is the value at psi[j] (one matrix product).
  void EvaluateMany(const std::vector<double>& psi, Eigen::MatrixXd* x) const;
  // The stored sample j.
  Eigen::VectorXd Sample(int j) const { return samples_.col(j); }
  const Eigen::MatrixXd& sample_matrix() const { return samples_; }

 private:
  int n_ = 0;
  Eigen::MatrixXd samples_;
  // d x 2 (K + 1): the coefficients of cos(k psi), k = 0..K, then of sin(k psi).
  Eigen::MatrixXd coefficients_;
};

}  // namespace rotoraero
