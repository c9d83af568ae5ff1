// Trigonometric interpolation of a 2 pi-periodic vector function from N equally
// spaced samples psi_j = 2 pi j / N: spectrally accurate for smooth periodic functions,
// with an exact derivative of the interpolant. Used for the periodic response q^k(psi)
// and for the tabulated linearization B^k(psi), f^k(psi) of quasilinearization.
// A function with jumps at known azimuths (B and f where reversed flow begins or ends at
// a station) is interpolated with those jumps removed (Krylov-Lanczos; Eckhoff, Math.
// Comp. 64, 1995): the trigonometric interpolant of the smoother remainder
// x - sum_c [J_c H(psi - psi_c) + D_c G(psi - psi_c)] plus those terms, J_c and D_c the
// jumps of x and x' (docs/solvers.md Eq. P6).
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
  // With jumps: column c of `jumps` is x(psi_c+) - x(psi_c-) at psi_c = jump_azimuths[c]
  // (any real psi_c), of `slope_jumps` x'(psi_c+) - x'(psi_c-) (or empty: none); the
  // samples are the function's values.
  PeriodicInterpolant(const Eigen::MatrixXd& samples, std::vector<double> jump_azimuths,
                      const Eigen::MatrixXd& jumps, const Eigen::MatrixXd& slope_jumps);

  // The unit sawtooth H(t) = 1/2 - tau / (2 pi), tau = t mod 2 pi: periodic, a jump of +1
  // at t = 0 (H(0) = 1/2, the right limit), slope -1 / (2 pi) elsewhere; and its
  // integral G(t) = tau / 2 - tau^2 / (4 pi): continuous, periodic, G' = H (Eq. P6).
  static double Sawtooth(double t);
  static double SawtoothIntegral(double t);

  static std::vector<double> Azimuths(int n);  // psi_j, j = 0..n-1

  bool empty() const { return n_ == 0; }
  int samples() const { return n_; }
  int dimension() const { return static_cast<int>(coefficients_.rows()); }
  // Value and derivative at psi (any real psi); either may be null.
  void Evaluate(double psi, Eigen::VectorXd* x, Eigen::VectorXd* xdot) const;
  // The interpolant's mean over a period: the remainder's, plus pi / 6 per slope jump
  // (the mean of G; H has mean zero).
  Eigen::VectorXd Mean() const;
  // Values and derivatives at many azimuths, columns j of *x and *xdot (either may be
  // null) at psi[j]: the numbers of Evaluate at each, with the harmonics of the azimuths
  // kept per thread (no trigonometric calls for azimuths seen before).
  void EvaluateAt(const std::vector<double>& psi, Eigen::MatrixXd* x, Eigen::MatrixXd* xdot) const;
  // Values at many azimuths: column j of *x is the value at psi[j] (one matrix product).
  void EvaluateMany(const std::vector<double>& psi, Eigen::MatrixXd* x) const;
  // The interpolant of the first `rows` rows (without jumps): those rows of this one, with
  // its harmonics (one fitted to those rows of the samples might keep fewer).
  PeriodicInterpolant TopRows(int rows) const;
  // The stored sample j.
  Eigen::VectorXd Sample(int j) const { return samples_.col(j); }
  const Eigen::MatrixXd& sample_matrix() const { return samples_; }
  // Azimuths of the jumps, in [0, 2 pi), in the order given (empty: a smooth function).
  const std::vector<double>& jump_azimuths() const { return jump_psi_; }

 private:
  int n_ = 0;
  Eigen::MatrixXd samples_;
  // d x 2 (K + 1): the coefficients of cos(k psi) and sin(k psi), k = 0..K, interleaved;
  // K = N / 2 less the trailing harmonics that are round-off in every row (Fit).
  Eigen::MatrixXd coefficients_;
  // The same, row-major, for Evaluate if there are at most kMaxRowMajorRows rows.
  static constexpr int kMaxRowMajorRows = 32;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major_;
  std::vector<double> jump_psi_;
  Eigen::MatrixXd jumps_, slope_jumps_;  // d x C (slope_jumps_: or empty)

  // sum_c [J_c H(psi_j - psi_c) + D_c G(psi_j - psi_c)], column j for psi[j].
  Eigen::MatrixXd JumpTerms(const std::vector<double>& psi) const;

  void Fit(const Eigen::MatrixXd& samples);
  // Evaluate at psi with t its harmonics (Harmonics' layout).
  void EvaluateWith(double psi, const Eigen::Ref<const Eigen::VectorXd>& t, Eigen::VectorXd* x,
                    Eigen::VectorXd* xdot) const;
};

}  // namespace rotoraero
