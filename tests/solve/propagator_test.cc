// Magnus propagators (solve/propagator.h) and the propagator method of
// quasilinearization on systems with exact answers: constant coefficients (closed-form
// damped oscillator), Liouville's formula, Mathieu's characteristic numbers (Abramowitz
// & Stegun Table 20.1), the fourth order of the Magnus step, the manufactured Duffing
// solution, and the round-off floor of heavily damped multipliers.
#include "solve/propagator.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/constants.h"
#include "core/error.h"
#include "problems/textbook.h"
#include "solve/quasilinearization.h"

namespace rotoraero {
namespace {

// x'' + 2 z w x' + w^2 x = 0: its transition matrix over t, closed form.
Eigen::Matrix2d DampedOscillatorTransition(double w, double z, double t) {
  const double wd = w * std::sqrt(1.0 - z * z), s = z * w;
  const double e = std::exp(-s * t), c = std::cos(wd * t), sn = std::sin(wd * t);
  Eigen::Matrix2d phi;
  phi << e * (c + s / wd * sn), e * sn / wd, -e * w * w / wd * sn, e * (c - s / wd * sn);
  return phi;
}

TEST(PropagatorTest, ConstantCoefficientsAreTheExactExponential) {
  const double w = 3.7, z = 0.05;
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -w * w, -2 * z * w;
  for (int K : {1, 8, 64}) {
    const FloquetResult r = MagnusFloquet([&](double, Eigen::MatrixXd* B) { *B = A; }, 2, K);
    ASSERT_TRUE(r.converged()) << r.message;
    // Omega = h A exactly, so Phi = exp(h A)^K = exp(2 pi A) to round-off.
    EXPECT_LT((r.transition - DampedOscillatorTransition(w, z, 2.0 * kPi)).norm(), 1e-12) << K;
    EXPECT_EQ(r.rhs_evaluations, 2 * K);
    for (const FloquetExponent& e : r.exponents) {
      EXPECT_NEAR(e.zeta, -z * w, 1e-13);
      EXPECT_TRUE(e.trusted);
    }
  }
}

TEST(PropagatorTest, ConstantForcingGivesTheExactParticularSolution) {
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -2.0, -0.3;
  const Eigen::Vector2d c(0.4, -1.1);
  const Propagators p = ComputePropagators(
      [&](double, Eigen::MatrixXd* B, Eigen::VectorXd* f) {
        *B = A;
        if (f) *f = c;
      },
      2, 16, true);
  // qbar(2 pi) = int_0^{2 pi} exp(A (2 pi - s)) c ds = A^{-1} (exp(2 pi A) - I) c.
  const Eigen::MatrixXd E = (2.0 * kPi * A).exp();
  const Eigen::VectorXd exact = A.inverse() * (E - Eigen::MatrixXd::Identity(2, 2)) * c;
  const auto q = p.March(Eigen::VectorXd::Zero(2));
  ASSERT_EQ(q.cols(), 17);
  EXPECT_LT((q.col(16) - exact).norm(), 1e-12);
  EXPECT_LT((p.Monodromy() - E).norm(), 1e-12);
}

// Hill's equation with periodic damping: x'' + c(psi) x' + k(psi) x = 0.
void Hill(double psi, Eigen::MatrixXd* B) {
  B->resize(2, 2);
  *B << 0, 1, -(1.3 + 0.6 * std::cos(psi) + 0.2 * std::sin(2 * psi)), -(0.1 + 0.08 * std::cos(psi));
}

TEST(PropagatorTest, LiouvilleDeterminantAndFourthOrder) {
  // det Phi(2 pi) = exp(int tr B) = exp(-0.2 pi) exactly (the cos term integrates to 0).
  double previous = 0.0;
  Eigen::MatrixXd reference;
  {
    const FloquetResult fine = MagnusFloquet(Hill, 2, 4096);
    ASSERT_TRUE(fine.converged());
    reference = fine.transition;
    EXPECT_NEAR(reference.determinant(), std::exp(-0.2 * kPi), 1e-13);
  }
  for (int K : {16, 32, 64, 128}) {
    const FloquetResult r = MagnusFloquet(Hill, 2, K);
    const double err = (r.transition - reference).norm();
    // Fourth order: doubling K divides the error by about 16.
    if (previous > 0.0) {
      EXPECT_NEAR(previous / err, 16.0, 2.0) << K;
    }
    previous = err;
  }
  // The independent reference: the Adams single pass at a tight tolerance.
  FloquetOptions o;
  o.ode.tolerance = 1e-12;
  const FloquetResult adams = ComputeFloquet(Hill, 2, o);
  ASSERT_TRUE(adams.converged());
  EXPECT_LT((adams.transition - reference).norm(), 1e-9);
}

TEST(PropagatorTest, MathieuCharacteristicNumbers) {
  // tr Phi(2 pi) = +2 at a_0, b_2 and -2 at b_1, a_1 (q = 1; A & S Table 20.1, 8 digits:
  // d tr Phi / da is O(1), so tr Phi to ~1e-7).
  struct Point {
    double a, trace;
  };
  for (const Point& p : {Point{-0.45513860, 2.0}, Point{-0.11024882, -2.0}, Point{1.85910807, -2.0},
                         Point{3.91702477, 2.0}}) {
    const MathieuSystem system(p.a, 1.0);
    const FloquetResult r = MagnusFloquet(
        [&](double psi, Eigen::MatrixXd* B) {
          const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
          Eigen::VectorXd F;
          system.Evaluate(psi, zero, zero, &F, B, nullptr);
        },
        2, 512);
    ASSERT_TRUE(r.converged());
    EXPECT_NEAR(r.transition.trace(), p.trace, 5e-7) << p.a;
    EXPECT_NEAR(r.transition.determinant(), 1.0, 1e-12);  // Hamiltonian
  }
}

TEST(PropagatorTest, HeavilyDampedMultipliersBelowRoundOffAreNotTrusted) {
  // Multipliers 1, exp(-2 pi 3) and exp(-2 pi 8) ~ 1e-22: the last is below the
  // round-off floor n u |Phi| of the product.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
  A.diagonal() << 0.0, -3.0, -8.0;
  A(0, 1) = A(1, 2) = 0.5;  // not normal
  const FloquetResult r = MagnusFloquet([&](double, Eigen::MatrixXd* B) { *B = A; }, 3, 32);
  ASSERT_TRUE(r.converged());
  int trusted = 0;
  for (const FloquetExponent& e : r.exponents) {
    if (e.trusted) {
      ++trusted;
      EXPECT_TRUE(std::abs(e.zeta) < 1e-9 || std::abs(e.zeta + 3.0) < 1e-6) << e.zeta;
    } else {
      EXPECT_LT(e.zeta, -3.0);
    }
  }
  EXPECT_EQ(trusted, 2);
}

// Stiff "nodal-like" test system: undamped oscillators of frequencies w_i (up to 800, as
// the nodal blade's highest modes) in coordinates x = T eta, T a fixed non-orthogonal
// mixing; state [x; x'], B = [[0, I], [-T W^2 T^-1, 0]]. Its exponential is analytic:
// exp(t B) = diag(T, T) R(t) diag(T^-1, T^-1), R the rotations of [eta_i; eta_i'].
struct StiffOscillators {
  Eigen::VectorXd w;
  Eigen::MatrixXd T, B;
  explicit StiffOscillators(int m) : w(m), T(m, m) {
    for (int i = 0; i < m; ++i)
      w(i) = std::pow(800.0, m == 1 ? 1.0 : static_cast<double>(i) / (m - 1));
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        T(i, j) = (i == j ? 2.0 : 0.0) + 0.3 * std::cos(1.7 * i + 0.9 * j);
    const Eigen::MatrixXd K = T * w.cwiseAbs2().asDiagonal() * T.inverse();
    B = Eigen::MatrixXd::Zero(2 * m, 2 * m);
    B.topRightCorner(m, m).setIdentity();
    B.bottomLeftCorner(m, m) = -K;
  }
  Eigen::MatrixXd Exp(double t) const {
    const int m = static_cast<int>(w.size());
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(2 * m, 2 * m),
                    S = Eigen::MatrixXd::Zero(2 * m, 2 * m);
    for (int i = 0; i < m; ++i) {
      R(i, i) = R(m + i, m + i) = std::cos(w(i) * t);
      R(i, m + i) = std::sin(w(i) * t) / w(i);
      R(m + i, i) = -w(i) * std::sin(w(i) * t);
    }
    S.topLeftCorner(m, m) = S.bottomRightCorner(m, m) = T;
    return S * R * S.inverse();
  }
};

// The error of E against the exact exponential, each entry relative to the size of its
// row and column scales (|x| ~ 1, |x'| ~ w): max |E - exact|_ij / (|exact| in that scaling).
double ScaledError(const Eigen::MatrixXd& E, const Eigen::MatrixXd& exact, double w_max) {
  const int m = static_cast<int>(E.rows()) / 2;
  Eigen::VectorXd s = Eigen::VectorXd::Ones(2 * m);
  s.tail(m).setConstant(w_max);
  const Eigen::MatrixXd scaled = s.cwiseInverse().asDiagonal() * (E - exact) * s.asDiagonal();
  const Eigen::MatrixXd ref = s.cwiseInverse().asDiagonal() * exact * s.asDiagonal();
  return scaled.cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

TEST(PropagatorTest, BalancedExponentialOfAStiffSystemIsTheAnalyticOne) {
  for (int m : {1, 6}) {  // 2 states (fixed-size path) and 12 (dynamic)
    const StiffOscillators sys(m);
    for (double h : {2.0 * kPi / 1024, 2.0 * kPi / 64}) {  // w_max h = 4.9 and 79
      const Eigen::MatrixXd exact = sys.Exp(h);
      const Eigen::MatrixXd plain = (h * sys.B).exp();
      const Eigen::MatrixXd balanced = MagnusPropagators({sys.B, sys.B}, h).front();
      const double e_plain = ScaledError(plain, exact, 800.0);
      const double e_balanced = ScaledError(balanced, exact, 800.0);
      // Measured (scaled errors): balanced 3e-16 to 5e-15; plain 2e-12 to 2.6e-10, the
      // worst for one oscillator at h = 2 pi / 64 (|h B|_1 = 6.3e4: Pade 13 after 14
      // squarings, which amplify its round-off).
      EXPECT_LT(e_balanced, 1e-13) << m << " " << h;
      EXPECT_LE(e_balanced, e_plain) << m << " " << h;
    }
  }
}

TEST(PropagatorTest, BalancedAugmentedExponentialGivesTheExactParticularSolution) {
  // Constant B and f: E = exp(h B), g = B^-1 (E - I) f (Eq. P2 exact for constant B);
  // K = 40 is not a multiple of the block of Gauss points (kGaussBlock).
  const StiffOscillators sys(6);
  const int n = 12, K = 40;
  Eigen::VectorXd c(n);
  for (int i = 0; i < n; ++i) c(i) = std::sin(1.0 + i) * (i < 6 ? 1.0 : 1e4);
  const Propagators p = ComputePropagators(
      [&](double, Eigen::MatrixXd* B, Eigen::VectorXd* f) {
        *B = sys.B;
        if (f) *f = c;
      },
      n, K, true);
  ASSERT_EQ(p.intervals(), K);
  const double h = 2.0 * kPi / K;
  const Eigen::MatrixXd E = sys.Exp(h);
  const Eigen::VectorXd g = sys.B.lu().solve((E - Eigen::MatrixXd::Identity(n, n)) * c);
  for (int k = 0; k < K; ++k) {
    EXPECT_LT(ScaledError(p.E[k], E, 800.0), 1e-12) << k;
    Eigen::VectorXd s = Eigen::VectorXd::Ones(n);
    s.tail(6).setConstant(800.0);
    EXPECT_LT((s.cwiseInverse().asDiagonal() * (p.g[k] - g)).lpNorm<Eigen::Infinity>() /
                  (s.cwiseInverse().asDiagonal() * g).lpNorm<Eigen::Infinity>(),
              1e-11)
        << k;
  }
  // The same from the bulk interface (B and f of the Gauss points in one call).
  const Propagators bulk = ComputePropagators(
      [&](const std::vector<double>& psi, Eigen::MatrixXd* entries) {
        entries->resize(n * n + n, static_cast<Eigen::Index>(psi.size()));
        for (Eigen::Index j = 0; j < entries->cols(); ++j) {
          entries->col(j).head(n * n) = Eigen::Map<const Eigen::VectorXd>(sys.B.data(), n * n);
          entries->col(j).tail(n) = c;
        }
      },
      n, K, true);
  for (int k = 0; k < K; ++k) {
    EXPECT_EQ(bulk.E[k], p.E[k]);
    EXPECT_EQ(bulk.g[k], p.g[k]);
  }
}

QuasilinearizationOptions PropagatorOptions() {
  QuasilinearizationOptions o;
  o.method = SolutionMethod::kPropagator;
  o.samples = 64;
  o.ode.tolerance = 1e-6;  // as before the library took the case files' defaults
  o.predictive_stop = false;
  o.tolerance = 1e-8;
  o.max_iterations = 12;
  return o;
}

TEST(PropagatorMethodTest, ConvergesToTheManufacturedSolution) {
  const ManufacturedDuffing system;  // implicit: dF/dq' != 0
  const QuasilinearizationReport r = SolvePeriodicResponse(system, PropagatorOptions());
  ASSERT_TRUE(r.converged()) << r.FullReport();
  double err = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double psi = 2.0 * kPi * i / 200.0;
    err = std::max(err, (r.q(psi) - system.Exact(psi)).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(err, 1e-7) << r.FullReport();
  // The intervals are chosen once (a multiple of the samples) and kept.
  const int K = r.history.front().intervals;
  EXPECT_EQ(K % 64, 0);
  for (const auto& it : r.history) EXPECT_EQ(it.intervals, K);
  EXPECT_EQ(r.history.back().function_evaluations, 2 * K);
}

TEST(PropagatorMethodTest, AgreesWithTheIntegratedSinglePassOnTheSameTable) {
  const CoupledOscillators system(6);
  QuasilinearizationOptions integrate = PropagatorOptions();
  integrate.method = SolutionMethod::kIntegrate;
  integrate.ode.tolerance = 1e-12;
  const QuasilinearizationReport a = SolvePeriodicResponse(system, PropagatorOptions());
  const QuasilinearizationReport b = SolvePeriodicResponse(system, integrate);
  ASSERT_TRUE(a.converged() && b.converged()) << a.FullReport() << b.FullReport();
  EXPECT_LT(ExponentChange(a.exponents(), b.exponents()), 1e-7);
}

TEST(PropagatorMethodTest, SamplesZeroEvaluatesTheModelAtTheGaussPoints) {
  const ManufacturedDuffing system;
  QuasilinearizationOptions o = PropagatorOptions();
  o.samples = 0;
  o.intervals = 256;  // a multiple of response_samples = 128
  const QuasilinearizationReport r = SolvePeriodicResponse(system, o);
  ASSERT_TRUE(r.converged()) << r.FullReport();
  EXPECT_EQ(r.history.front().model_evaluations, 512);
  EXPECT_LT((r.q(1.0) - system.Exact(1.0)).lpNorm<Eigen::Infinity>(), 1e-7);
  o.intervals = 100;  // not a multiple of the stored samples
  EXPECT_THROW(SolvePeriodicResponse(system, o), UsageError);
}

TEST(PropagatorMethodTest, PredictiveStopSavesTheConfirmingIteration) {
  const ManufacturedDuffing system;
  QuasilinearizationOptions o = PropagatorOptions();
  o.tolerance = 1e-6;
  const QuasilinearizationReport full = SolvePeriodicResponse(system, o);
  o.predictive_stop = true;
  const QuasilinearizationReport early = SolvePeriodicResponse(system, o);
  ASSERT_TRUE(full.converged() && early.converged()) << full.FullReport() << early.FullReport();
  EXPECT_EQ(early.iterations() + 1, full.iterations()) << early.FullReport();
  EXPECT_NE(early.message.find("predicted"), std::string::npos) << early.message;
  // What the confirming iteration would have changed is below the tolerance.
  EXPECT_LT(ExponentChange(early.exponents(), full.exponents()), o.tolerance);
  EXPECT_LT((early.q(1.0) - full.q(1.0)).lpNorm<Eigen::Infinity>(), o.tolerance);
}

TEST(PropagatorMethodTest, TheIterationObserverSeesEveryIteration) {
  const ManufacturedDuffing system;
  std::vector<int> seen;
  QuasilinearizationReport r;
  {
    ScopedIterationObserver observer(
        [&seen](const QuasilinearizationIteration& it) { seen.push_back(it.iteration); });
    r = SolvePeriodicResponse(system, PropagatorOptions());
  }
  ASSERT_EQ(seen.size(), r.history.size());
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], static_cast<int>(i));
  SolvePeriodicResponse(system, PropagatorOptions());  // the scope has ended
  EXPECT_EQ(seen.size(), r.history.size());
}

// IntervalEnds: the K equal ends kept exactly, breaks (taken modulo 2 pi) added between
// them, a break within 1e-9 of an end or of another break left out.
TEST(PropagatorTest, IntervalEndsAddTheBreaks) {
  const std::vector<double> ends =
      IntervalEnds(4, {1.0, 1.0 + 1e-12, 0.5 * kPi + 1e-10, -1.0, 2.0 * kPi + 2.0});
  const std::vector<double> expected = {0.0, 1.0,       0.5 * kPi,       2.0,
                                        kPi, 1.5 * kPi, 2.0 * kPi - 1.0, 2.0 * kPi};
  ASSERT_EQ(ends.size(), expected.size());
  for (std::size_t i = 0; i < ends.size(); ++i) EXPECT_NEAR(ends[i], expected[i], 1e-15) << i;
  EXPECT_EQ(ends[2], 2.0 * kPi * 1 / 4);  // exactly, for the stored response
  EXPECT_EQ(ends.back(), 2.0 * kPi);
}

// On uneven intervals the Magnus product is still fourth order and exact for constant B:
// x'' + x = 0 over one period with breaks gives the identity.
TEST(PropagatorTest, UnevenIntervalsKeepTheMonodromy) {
  const LinearFunction Bf = [](double, Eigen::MatrixXd* B, Eigen::VectorXd* f) {
    *B << 0.0, 1.0, -1.0, 0.0;
    if (f) f->setZero();
  };
  const Propagators p = ComputePropagators(
      [&](const std::vector<double>& psi, Eigen::MatrixXd* e) {
        e->resize(6, static_cast<Eigen::Index>(psi.size()));
        Eigen::MatrixXd B(2, 2);
        Eigen::VectorXd f(2);
        for (std::size_t j = 0; j < psi.size(); ++j) {
          Bf(psi[j], &B, &f);
          e->col(static_cast<Eigen::Index>(j)) << B(0, 0), B(1, 0), B(0, 1), B(1, 1), f;
        }
      },
      2, IntervalEnds(8, {0.3, 2.9, 4.0001}), false);
  EXPECT_EQ(p.intervals(), 11);
  EXPECT_LT((p.Monodromy() - Eigen::Matrix2d::Identity()).norm(), 1e-13);
}

}  // namespace
}  // namespace rotoraero
