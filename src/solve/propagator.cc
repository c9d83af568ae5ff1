#include "solve/propagator.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <unsupported/Eigen/MatrixFunctions>

#include "core/constants.h"
#include "core/error.h"
#include "solve/small_exponential.h"

namespace rotoraero {

namespace {

// Few-state systems (the rigid flapping blade) use fixed-size work matrices and the
// Taylor exponential of solve/small_exponential.h: no allocation and unrolled products
// per interval. N = Eigen::Dynamic: any size, Eigen's Pade exponential.
template <int N>
constexpr int kPlusOne = N == Eigen::Dynamic ? Eigen::Dynamic : N + 1;

template <class F>
decltype(auto) WithSize(int n, F&& f) {
  switch (n) {
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    case 4:
      return f(std::integral_constant<int, 4>{});
    default:
      return f(std::integral_constant<int, Eigen::Dynamic>{});
  }
}

// exp(omega): SmallExponential for the fixed few-state sizes, Eigen's Pade otherwise.
template <class M>
void Exponential(const M& omega, M* e) {
  constexpr int N = M::RowsAtCompileTime;
  if constexpr (N != Eigen::Dynamic)
    SmallExponential<N>(omega, nullptr, e, nullptr);
  else
    *e = omega.exp();
}

template <class M>
M Magnus(const M& A1, const M& A2, double h) {
  // Blanes, Casas, Oteo & Ros (2009) Eq. (253).
  M omega = 0.5 * h * (A1 + A2);
  omega.noalias() += (std::sqrt(3.0) / 12.0 * h * h) * (A2 * A1);
  omega.noalias() -= (std::sqrt(3.0) / 12.0 * h * h) * (A1 * A2);
  return omega;
}

// Balancing (Parlett & Reinsch, Numer. Math. 13, 1969; LAPACK dgebal's scaling without
// its permutations): powers of two d_i such that D A D^-1 (D = diag(d)) has off-diagonal
// row and column 1-norms of comparable size. For A ~ h [[0, I], [-K, -C]] in modal or
// nodal coordinates |A|_1 ~ omega_max^2 h, |D A D^-1|_1 ~ omega_max h: the scaling and
// squaring exponential (Higham, SIAM J. Matrix Anal. Appl. 26, 2005) then needs a lower
// Pade degree and fewer squarings. Powers of two make D A D^-1 and D^-1 E D exact.
template <class M>
Eigen::VectorXd BalancingScales(const M& a) {
  const int n = static_cast<int>(a.rows());
  Eigen::MatrixXd A = a.cwiseAbs();
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      const double c = A.col(i).sum() - A(i, i), r = A.row(i).sum() - A(i, i);
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0, cf = c;
      while (cf < r / 2.0) {
        f *= 2.0;
        cf *= 4.0;
      }
      while (cf >= 2.0 * r) {
        f /= 2.0;
        cf /= 4.0;
      }
      // Column i times f, row i divided by f, if that lowers their sum by 5 % (dgebal).
      if ((c * f + r / f) >= 0.95 * (c + r)) continue;
      changed = true;
      d(i) /= f;
      A.col(i) *= f;
      A.row(i) /= f;
    }
    if (!changed) break;
  }
  return d;
}

// D Omega D^-1 (or its inverse D^-1 E D) elementwise, exact for powers of two.
template <class M>
void Similarity(const Eigen::VectorXd& d, M* a, bool inverse) {
  const int n = static_cast<int>(d.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) (*a)(i, j) *= inverse ? d(j) / d(i) : d(i) / d(j);
}

// The scales of BalancingScales(omega), or empty if they do not lower |omega|_1 by a
// factor of 2 at least (few-state or already balanced systems: plain exponential).
template <class M>
Eigen::VectorXd UsefulBalancing(const M& omega) {
  Eigen::VectorXd d = BalancingScales(omega);
  M balanced = omega;
  Similarity(d, &balanced, false);
  const double before = omega.cwiseAbs().colwise().sum().maxCoeff();
  const double after = balanced.cwiseAbs().colwise().sum().maxCoeff();
  if (!(after < 0.5 * before)) d.resize(0);
  return d;
}

// ComputePropagators with N x N work matrices.
template <int N>
Propagators PropagatorsOfSize(const LinearSamples& Bf, int n, const std::vector<double>& ends,
                              bool forced) {
  using M = Eigen::Matrix<double, N, N>;
  using Augmented = Eigen::Matrix<double, kPlusOne<N>, kPlusOne<N>>;
  using V = Eigen::Matrix<double, N, 1>;
  const int intervals = static_cast<int>(ends.size()) - 1;
  const double c = std::sqrt(3.0) / 6.0;
  Propagators p;
  p.E.resize(n, n, intervals);
  if (forced) p.g.resize(n, 1, intervals);
  std::vector<double> psi;
  Eigen::MatrixXd entries;  // B and f at the Gauss points of one block of intervals
  M A1(n, n), A2(n, n);
  V w1(n), w2(n);
  Augmented e(n + 1, n + 1);
  Augmented augmented = Augmented::Zero(n + 1, n + 1);
  Eigen::VectorXd d;  // balancing scales from the first interval (empty: none)
  M omega(n, n), exp_omega(n, n);
  for (int k = 0; k < intervals; ++k) {
    const int i = k % kGaussBlock;
    if (i == 0) {
      psi.resize(2 * std::min(kGaussBlock, intervals - k));
      for (std::size_t j = 0; j < psi.size() / 2; ++j) {
        const double a = ends[k + j], b = ends[k + j + 1];
        psi[2 * j] = a + (0.5 - c) * (b - a);
        psi[2 * j + 1] = a + (0.5 + c) * (b - a);
      }
      Bf(psi, &entries);
      ROTORAERO_ASSERT(entries.rows() == n * n + n &&
                       entries.cols() == static_cast<Eigen::Index>(psi.size()));
    }
    A1 = Eigen::Map<const Eigen::MatrixXd>(entries.col(2 * i).data(), n, n);
    A2 = Eigen::Map<const Eigen::MatrixXd>(entries.col(2 * i + 1).data(), n, n);
    if (forced) {
      w1 = entries.col(2 * i).tail(n);
      w2 = entries.col(2 * i + 1).tail(n);
    }
    const double h = ends[k + 1] - ends[k];
    omega = Magnus(A1, A2, h);
    if (k == 0) d = UsefulBalancing(omega);
    if (d.size() > 0) Similarity(d, &omega, false);
    if (!forced) {
      Exponential(omega, &exp_omega);
      if (d.size() > 0) Similarity(d, &exp_omega, true);
      p.E[k] = exp_omega;
      continue;
    }
    // y = [q; 1], y' = [[B, f], [0, 0]] y: the same Magnus step (Eq. P2); its exponent's
    // last column is h/2 (f1 + f2) + sqrt(3)/12 h^2 (A2 f1 - A1 f2).
    V w = 0.5 * h * (w1 + w2) + std::sqrt(3.0) / 12.0 * h * h * (A2 * w1 - A1 * w2);
    // Balanced: D w, and the last coordinate scaled by a power of two s so that the last
    // column adds nothing to |.|_1 (the exponential is linear in that column).
    double s = 1.0;
    if (d.size() > 0) {
      w.array() *= d.array();
      const double column = w.cwiseAbs().sum();
      const double norm = omega.cwiseAbs().colwise().sum().maxCoeff();
      if (column > norm && norm > 0.0) s = std::exp2(std::ceil(std::log2(column / norm)));
    }
    if constexpr (N != Eigen::Dynamic) {
      const V scaled = w / s;
      SmallExponential<N>(omega, &scaled, &exp_omega, &w);
      w *= s;
    } else {
      augmented.topLeftCorner(n, n) = omega;
      augmented.topRightCorner(n, 1) = w / s;
      e = augmented.exp();
      exp_omega = e.topLeftCorner(n, n);
      w = e.topRightCorner(n, 1) * s;
    }
    if (d.size() > 0) {
      Similarity(d, &exp_omega, true);
      w.array() /= d.array();
    }
    p.E[k] = exp_omega;
    p.g[k] = w;
  }
  return p;
}

}  // namespace

Eigen::MatrixXd MagnusExponent(const Eigen::MatrixXd& A1, const Eigen::MatrixXd& A2, double h) {
  return Magnus(A1, A2, h);
}

void MagnusPropagators(const Eigen::MatrixXd& A, int n, double h, Propagators* e) {
  ROTORAERO_ASSERT(A.cols() > 0 && A.cols() % 2 == 0 && A.rows() == n * n);
  const int intervals = static_cast<int>(A.cols() / 2);
  e->E.resize(n, n, intervals);
  e->g.resize(n, 1, 0);
  WithSize(n, [&](auto size) {
    using M = Eigen::Matrix<double, decltype(size)::value, decltype(size)::value>;
    Eigen::VectorXd d;  // from the first interval, as in PropagatorsOfSize
    M a1(n, n), a2(n, n), omega(n, n), exp_omega(n, n);
    for (int k = 0; k < intervals; ++k) {
      a1 = Eigen::Map<const Eigen::MatrixXd>(A.col(2 * k).data(), n, n);
      a2 = Eigen::Map<const Eigen::MatrixXd>(A.col(2 * k + 1).data(), n, n);
      omega = Magnus(a1, a2, h);
      if (k == 0) d = UsefulBalancing(omega);
      if (d.size() > 0) Similarity(d, &omega, false);
      Exponential(omega, &exp_omega);
      if (d.size() > 0) Similarity(d, &exp_omega, true);
      e->E[k] = exp_omega;
    }
  });
}

std::vector<Eigen::MatrixXd> MagnusPropagators(const std::vector<Eigen::MatrixXd>& A, double h) {
  ROTORAERO_ASSERT(!A.empty() && A.size() % 2 == 0);
  const auto n = A[0].rows();
  Eigen::MatrixXd columns(n * n, static_cast<Eigen::Index>(A.size()));
  for (std::size_t j = 0; j < A.size(); ++j)
    columns.col(static_cast<Eigen::Index>(j)) =
        Eigen::Map<const Eigen::VectorXd>(A[j].data(), n * n);
  Propagators p;
  MagnusPropagators(columns, static_cast<int>(n), h, &p);
  std::vector<Eigen::MatrixXd> e(A.size() / 2);
  for (std::size_t k = 0; k < e.size(); ++k) e[k] = p.E[static_cast<int>(k)];
  return e;
}

void GaussPoints(int k, int intervals, double* psi1, double* psi2) {
  const double h = 2.0 * kPi / intervals, c = std::sqrt(3.0) / 6.0;
  *psi1 = (k + 0.5 - c) * h;
  *psi2 = (k + 0.5 + c) * h;
}

Eigen::MatrixXd Propagators::Monodromy() const {
  ROTORAERO_ASSERT(!E.empty());
  return WithSize(static_cast<int>(E[0].rows()), [&](auto size) -> Eigen::MatrixXd {
    constexpr int N = decltype(size)::value;
    Eigen::Matrix<double, N, N> phi = E[0];
    for (int k = 1; k < E.size(); ++k) {
      if constexpr (N == Eigen::Dynamic)
        phi = E[k] * phi;
      else
        phi = Eigen::Map<const Eigen::Matrix<double, N, N>>(E[k].data()) * phi;
    }
    return phi;
  });
}

Eigen::MatrixXd Propagators::March(const Eigen::VectorXd& q0) const {
  Eigen::MatrixXd q(q0.size(), E.size() + 1);
  q.col(0) = q0;
  WithSize(static_cast<int>(q0.size()), [&](auto size) {
    constexpr int N = decltype(size)::value;
    using V = Eigen::Matrix<double, N, 1>;
    for (int k = 0; k < E.size(); ++k) {
      if constexpr (N == Eigen::Dynamic)
        q.col(k + 1).noalias() = E[k] * q.col(k);
      else
        q.col(k + 1) = Eigen::Map<const Eigen::Matrix<double, N, N>>(E[k].data()) *
                       Eigen::Map<const V>(q.col(k).data());
      if (!g.empty()) q.col(k + 1) += g[k];
    }
  });
  return q;
}

Propagators ComputePropagators(const LinearSamples& Bf, int n, const std::vector<double>& ends,
                               bool forced) {
  ROTORAERO_ASSERT(n > 0 && ends.size() >= 2);
  return WithSize(
      n, [&](auto size) { return PropagatorsOfSize<decltype(size)::value>(Bf, n, ends, forced); });
}

Propagators ComputePropagators(const LinearSamples& Bf, int n, int intervals, bool forced) {
  ROTORAERO_ASSERT(intervals > 0);
  return ComputePropagators(Bf, n, IntervalEnds(intervals, {}), forced);
}

std::vector<double> IntervalEnds(int intervals, const std::vector<double>& breaks) {
  std::vector<double> ends(intervals + 1);
  for (int k = 0; k <= intervals; ++k) ends[k] = 2.0 * kPi * k / intervals;
  ends.back() = 2.0 * kPi;
  // A break this close to an end would only add a vanishing interval.
  const double min_gap = 1e-9;
  for (double b : breaks) {
    b -= 2.0 * kPi * std::floor(b / (2.0 * kPi));
    const double k = std::round(b / (2.0 * kPi) * intervals);
    if (std::abs(b - 2.0 * kPi * k / intervals) > min_gap) ends.push_back(b);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(
      std::unique(ends.begin(), ends.end(), [&](double a, double b) { return b - a <= min_gap; }),
      ends.end());
  return ends;
}

Propagators ComputePropagators(const LinearFunction& Bf, int n, int intervals, bool forced) {
  Eigen::MatrixXd B(n, n);
  Eigen::VectorXd f(n);
  const LinearSamples samples = [&](const std::vector<double>& psi, Eigen::MatrixXd* entries) {
    entries->resize(n * n + n, static_cast<Eigen::Index>(psi.size()));
    for (std::size_t j = 0; j < psi.size(); ++j) {
      Bf(psi[j], &B, forced ? &f : nullptr);
      entries->col(j).head(n * n) = Eigen::Map<const Eigen::VectorXd>(B.data(), n * n);
      if (forced)
        entries->col(j).tail(n) = f;
      else
        entries->col(j).tail(n).setZero();
    }
  };
  return ComputePropagators(samples, n, intervals, forced);
}

FloquetResult MagnusFloquet(const MatrixFunction& B, int n, int intervals) {
  FloquetResult result;
  const Propagators p = ComputePropagators(
      [&](double psi, Eigen::MatrixXd* b, Eigen::VectorXd*) { B(psi, b); }, n, intervals, false);
  result.rhs_evaluations = 2L * intervals;
  result.steps = intervals;
  result.transition = p.Monodromy();
  if (!result.transition.allFinite()) {
    result.SetFailed(TerminationReason::kNonFinite,
                     "Floquet (propagators): the transition matrix is not finite");
    return result;
  }
  result.exponents = CharacteristicExponents(result.transition);
  if (static_cast<int>(result.exponents.size()) != n) {
    result.SetFailed(TerminationReason::kEigensolverFailure,
                     "Floquet (propagators): the eigen-decomposition of the transition matrix "
                     "failed");
    return result;
  }
  result.SetConverged("");
  return result;
}

}  // namespace rotoraero
