// The adaptive step in s of the label continuation (solve/mode_continuation.h) against
// the fixed-step one (max_step = initial_step) on textbook systems: the same labels and
// continued branches, with fewer monodromies (counted, not timed). With several labels
// it is an option (max_step); with one label the default.
#include "solve/mode_continuation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solve/floquet.h"
#include "support/periodic_table.h"

namespace rotoraero {
namespace {

using testing_support::Table;

template <class MatrixAt>
std::vector<FloquetExponent> Exponents(const MatrixAt& B, int n) {
  FloquetOptions o;
  o.ode.tolerance = 1e-11;
  FloquetResult r = ComputeFloquet(B, n, o);
  EXPECT_TRUE(r.converged()) << r.message;
  return r.exponents;
}

ContinuationOptions Fixed() {
  ContinuationOptions o;
  o.max_step = o.max_step_one_label = o.initial_step;
  return o;
}

ContinuationOptions Adaptive() {
  ContinuationOptions o;
  o.max_step = 1.0;
  return o;
}

// Two weakly coupled damped oscillators, the first with a parametric stiffness:
//   x1'' + c1 x1' + (w1^2 + 2 q cos 2 psi) x1 + e x2 = 0,  x2'' + c2 x2' + w2^2 x2 + e x1 = 0.
// From s = 0 (mean system) to 1 the first frequency rises from 0.8 towards the edge of the
// first Mathieu tongue (a = 1 - q) and passes the second (0.85): their exponents cross.
struct Crossing {
  double w1 = 0.8, w2 = 0.85, c1 = 0.02, c2 = 0.06, q = 0.3, e = 0.005;
  void operator()(double psi, Eigen::MatrixXd* b) const {
    b->setZero(4, 4);
    b->topRightCorner(2, 2).setIdentity();
    (*b)(2, 0) = -(w1 * w1 + 2 * q * std::cos(2 * psi));
    (*b)(2, 1) = -e;
    (*b)(3, 0) = -e;
    (*b)(3, 1) = -w2 * w2;
    (*b)(2, 2) = -c1;
    (*b)(3, 3) = -c2;
  }
  ModeReference Reference() const {
    ModeReference r;
    r.labels = {"a", "b"};
    r.types = {"flap", "lag"};
    r.frequencies = {w1, w2};
    r.projection = Eigen::MatrixXd::Identity(2, 2);
    return r;
  }
};

const IdentifiedMode& ByLabel(const std::vector<IdentifiedMode>& modes, const std::string& l) {
  for (const auto& m : modes)
    if (m.label == l) return m;
  ADD_FAILURE() << "no mode labelled " << l;
  return modes.front();
}

TEST(ModeContinuationAdaptiveTest, CrossingPairKeepsTheLabelsOfTheFixedStep) {
  const Crossing system;
  const PeriodicInterpolant B = Table(system, 4);
  const auto exponents = Exponents(system, 4);
  const ModeReference ref = system.Reference();
  ContinuationCounts fixed_count, adaptive_count;
  const auto fixed = LabelByContinuation(exponents, B, ref, Fixed(), &fixed_count);
  const auto adaptive = LabelByContinuation(exponents, B, ref, Adaptive(), &adaptive_count);
  ASSERT_EQ(fixed.size(), 2u);
  ASSERT_EQ(adaptive.size(), 2u);
  for (size_t i = 0; i < fixed.size(); ++i) {
    EXPECT_EQ(adaptive[i].exponent, fixed[i].exponent);
    EXPECT_EQ(adaptive[i].label, fixed[i].label);
    EXPECT_EQ(adaptive[i].ambiguous, fixed[i].ambiguous);
    EXPECT_DOUBLE_EQ(adaptive[i].omega, fixed[i].omega);
    EXPECT_NEAR(adaptive[i].continued_omega, fixed[i].continued_omega, 1e-12);
  }
  // The pair did cross: 'a' (0.8 in the mean system) ends above 'b' (0.85), and each label
  // is on its own oscillator (the coupling is weak: participations near 1).
  const IdentifiedMode &a = ByLabel(adaptive, "a"), &b = ByLabel(adaptive, "b");
  EXPECT_GT(a.omega, b.omega + 0.01);
  EXPECT_GT(a.participations[0], 0.9);
  EXPECT_GT(b.participations[1], 0.9);
  // The fixed step takes its 8 steps of 1/8; the adaptive one fewer, so fewer monodromies.
  EXPECT_GE(fixed_count.s_steps, 8);
  EXPECT_LT(adaptive_count.s_steps, fixed_count.s_steps);
  EXPECT_LT(adaptive_count.monodromies, fixed_count.monodromies)
      << adaptive_count.s_steps << " " << adaptive_count.s_tries << " " << fixed_count.s_steps
      << " " << fixed_count.s_tries;
  // Step 2 (vacuum to mean) is the same fixed-step path in both.
  EXPECT_EQ(adaptive_count.t_steps, fixed_count.t_steps);
  EXPECT_EQ(adaptive_count.t_tries, fixed_count.t_tries);
}

TEST(ModeContinuationAdaptiveTest, OneLabelTakesOneStep) {
  // A single damped oscillator with a small parametric stiffness: no rival label, the
  // exponent moves little, so s goes 0 -> 1 in one step whose propagators are those the
  // periodic eigenvector needs anyway (one monodromy instead of eight), by default.
  auto matrix = [](double psi, Eigen::MatrixXd* b) {
    b->resize(2, 2);
    *b << 0, 1, -(1.1 * 1.1 + 0.1 * std::cos(psi)), -0.2;
  };
  const PeriodicInterpolant B = Table(matrix, 2);
  const auto exponents = Exponents(matrix, 2);
  ModeReference ref;
  ref.labels = {"flap1"};
  ref.frequencies = {1.1};
  ref.projection = Eigen::MatrixXd::Identity(1, 1);
  ContinuationCounts fixed_count, adaptive_count;
  const auto fixed = LabelByContinuation(exponents, B, ref, Fixed(), &fixed_count);
  const auto adaptive = LabelByContinuation(exponents, B, ref, {}, &adaptive_count);
  ASSERT_EQ(fixed.size(), 1u);
  ASSERT_EQ(adaptive.size(), 1u);
  EXPECT_EQ(adaptive[0].label, "flap1");
  EXPECT_EQ(fixed[0].label, "flap1");
  EXPECT_DOUBLE_EQ(adaptive[0].omega, fixed[0].omega);
  EXPECT_DOUBLE_EQ(adaptive[0].branch_confidence, fixed[0].branch_confidence);
  EXPECT_NEAR(adaptive[0].continued_omega, fixed[0].continued_omega, 1e-12);
  EXPECT_NEAR(adaptive[0].omega, 1.1, 0.05);
  EXPECT_EQ(fixed_count.s_steps, 8);
  EXPECT_EQ(fixed_count.monodromies, 8);
  EXPECT_EQ(adaptive_count.s_steps, 1);
  EXPECT_EQ(adaptive_count.s_tries, 1);
  EXPECT_EQ(adaptive_count.monodromies, 1);
}

}  // namespace
}  // namespace rotoraero
