// Mode identification of Floquet exponents (solve/mode_identification.h): labels,
// frequency branches, ambiguity flags, and tracking along a sweep.
#include "solve/mode_identification.h"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/constants.h"
#include "core/error.h"
#include "problems/textbook.h"

namespace rotoraero {
namespace {

// q' = A q for y'' + C y' + K y = 0.
Eigen::MatrixXd Oscillators(const Eigen::MatrixXd& K, const Eigen::MatrixXd& C) {
  const int m = static_cast<int>(K.rows());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  A.topRightCorner(m, m).setIdentity();
  A.bottomLeftCorner(m, m) = -K;
  A.bottomRightCorner(m, m) = -C;
  return A;
}

std::vector<FloquetExponent> Exponents(const Eigen::MatrixXd& A, double tolerance = 1e-10) {
  FloquetOptions o;
  o.ode.tolerance = tolerance;
  const FloquetResult r = ComputeFloquet([&](double psi, Eigen::MatrixXd* B) { *B = A; },
                                         static_cast<int>(A.rows()), o);
  EXPECT_TRUE(r.converged()) << r.message;
  return r.exponents;
}

ModeReference Reference(const std::vector<double>& frequencies) {
  ModeReference ref;
  const int m = static_cast<int>(frequencies.size());
  ref.projection = Eigen::MatrixXd::Identity(m, m);
  ref.frequencies = frequencies;
  for (int i = 0; i < m; ++i) {
    ref.labels.push_back("mode" + std::to_string(i + 1));
    ref.types.push_back("mode");
  }
  return ref;
}

const IdentifiedMode* Find(const std::vector<IdentifiedMode>& modes, const std::string& label) {
  for (const auto& m : modes) {
    if (m.label == label) return &m;
  }
  return nullptr;
}

TEST(ModeIdentificationTest, LabelsAndTrueFrequenciesOfWeaklyCoupledModes) {
  // Frequencies on both families of branches: 0.7 = 1 - 0.3, 1.15 = 1 + 0.15,
  // 1.6 = 2 - 0.4, 2.3 = 2 + 0.3, 3.45 = 3 + 0.45.
  const std::vector<double> w = {0.7, 1.15, 1.6, 2.3, 3.45};
  const int m = 5;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m, m), C = Eigen::MatrixXd::Zero(m, m);
  for (int i = 0; i < m; ++i) {
    K(i, i) = w[i] * w[i];
    C(i, i) = 0.02 * (i + 1);
    if (i + 1 < m) K(i, i + 1) = K(i + 1, i) = 0.03;
  }
  const Eigen::MatrixXd A = Oscillators(K, C);
  const auto modes = IdentifyModes(Exponents(A), Reference(w));
  ASSERT_EQ(modes.size(), 5u);  // one per conjugate pair
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
  for (int i = 0; i < m; ++i) {
    const IdentifiedMode* mode = Find(modes, "mode" + std::to_string(i + 1));
    ASSERT_NE(mode, nullptr) << i;
    EXPECT_FALSE(mode->ambiguous) << mode->note;
    EXPECT_GT(mode->participation, 0.95);
    EXPECT_NEAR(mode->participations.sum(), 1.0, 1e-12);
    // The exact eigenvalue of A nearest the reference frequency.
    std::complex<double> exact = eig[0];
    for (int k = 0; k < eig.size(); ++k) {
      if (std::abs(eig[k].imag() - w[i]) < std::abs(exact.imag() - w[i])) exact = eig[k];
    }
    // Not modulo 1: the full frequency, to the Floquet accuracy (~100 e_R).
    EXPECT_NEAR(mode->omega, exact.imag(), 1e-7) << mode->label;
    EXPECT_NEAR(mode->zeta, exact.real(), 1e-7) << mode->label;
    EXPECT_EQ(mode->branch, static_cast<int>(std::lround(w[i])));
  }
}

TEST(ModeIdentificationTest, BranchFollowsTheEigenvectorWhenTheReferenceIsOff) {
  // True frequency 0.94 = 1 - 0.06; a reference of 1.2 is nearer 1.06 = 1 + 0.06, but the
  // eigenvector turns backward (j < 0): the branch is 1 - 0.06.
  Eigen::MatrixXd K(1, 1), C(1, 1);
  K << 0.94 * 0.94 + 0.01;
  C << 0.2;
  const auto modes = IdentifyModes(Exponents(Oscillators(K, C)), Reference({1.2}));
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_EQ(modes[0].direction, -1);
  EXPECT_NEAR(modes[0].omega, std::sqrt(K(0, 0) - 0.01), 1e-7);
}

TEST(ModeIdentificationTest, StronglyMixedModesAreAmbiguous) {
  // Equal frequencies, strong coupling: eigenvectors [1, +-1] / sqrt 2.
  Eigen::MatrixXd K(2, 2), C = 0.05 * Eigen::MatrixXd::Identity(2, 2);
  K << 1.69, 0.3, 0.3, 1.69;
  const auto modes = IdentifyModes(Exponents(Oscillators(K, C)), Reference({1.3, 1.3}));
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_NE(modes[0].label, modes[1].label);  // each label once
  for (const auto& mode : modes) {
    EXPECT_TRUE(mode.ambiguous);
    EXPECT_NE(mode.note.find("close participations"), std::string::npos) << mode.note;
    EXPECT_NEAR(mode.participations[0], 0.5, 1e-6);
  }
}

TEST(ModeIdentificationTest, MoreExponentsThanLabels) {
  // Overdamped x'' + 3 x' + x = 0: two real exponents, one reference mode.
  Eigen::MatrixXd K(1, 1), C(1, 1);
  K << 1.0;
  C << 3.0;
  const auto modes = IdentifyModes(Exponents(Oscillators(K, C)), Reference({1.0}));
  ASSERT_EQ(modes.size(), 2u);  // real multipliers are all reported
  int labelled = 0;
  for (const auto& mode : modes) {
    EXPECT_TRUE(mode.is_real);
    if (mode.label == "mode1") {
      ++labelled;
    } else {
      EXPECT_EQ(mode.label, "");
      EXPECT_EQ(mode.reference, -1);
      EXPECT_TRUE(mode.ambiguous);
      EXPECT_NE(mode.note.find("no free label"), std::string::npos) << mode.note;
    }
  }
  EXPECT_EQ(labelled, 1);
  const double z1 = (-3.0 + std::sqrt(5.0)) / 2.0, z2 = (-3.0 - std::sqrt(5.0)) / 2.0;
  // |Lambda_2| = exp(2 pi z2) ~ 7e-8 is resolved to the absolute error of Phi (~1e-10
  // at e_R = 1e-10): zeta_2 to ~1e-10 / (2 pi |Lambda_2|).
  EXPECT_NEAR(std::min(modes[0].zeta, modes[1].zeta), z2,
              1e-10 / (2.0 * kPi * std::exp(2.0 * kPi * z2)));
  EXPECT_NEAR(std::max(modes[0].zeta, modes[1].zeta), z1, 1e-7);
}

TEST(ModeIdentificationTest, PeriodicSystemModes) {
  // Weakly coupled periodic oscillators: labels follow the reference frequencies.
  const CoupledOscillators system(4, 0.02);
  FloquetOptions o;
  o.ode.tolerance = 1e-9;
  const FloquetResult r = ComputeFloquet(
      [&](double psi, Eigen::MatrixXd* B) { system.Matrix(psi, B); }, system.size(), o);
  ASSERT_TRUE(r.converged());
  const auto modes = IdentifyModes(r.exponents, system.Modes());
  ASSERT_EQ(modes.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const IdentifiedMode* mode = Find(modes, "mode" + std::to_string(i + 1));
    ASSERT_NE(mode, nullptr);
    EXPECT_FALSE(mode->ambiguous) << mode->note;
    // The periodic stiffness shifts frequencies by O(K1^2): well within 0.1.
    EXPECT_NEAR(mode->omega, system.frequencies()[i], 0.1) << mode->label;
  }
}

TEST(ModeIdentificationTest, MacIsScaleInvariant) {
  Eigen::VectorXcd a(3), b(3);
  a << 1.0, std::complex<double>(0.0, 2.0), -0.5;
  b << 0.0, 0.0, 1.0;
  EXPECT_NEAR(Mac(a, a), 1.0, 1e-15);
  EXPECT_NEAR(Mac(a, std::complex<double>(0.3, -2.0) * a), 1.0, 1e-14);
  EXPECT_NEAR(Mac(a, b), 0.25 / a.squaredNorm(), 1e-15);
  EXPECT_EQ(Mac(a, Eigen::VectorXcd::Zero(3)), 0.0);
}

TEST(ModeIdentificationTest, RejectsAnInconsistentReference) {
  ModeReference ref = Reference({1.0, 2.0, 3.0});  // m = 3 needs n >= 6
  Eigen::MatrixXd K = Eigen::MatrixXd::Identity(2, 2), C = 0.1 * K;
  EXPECT_THROW(IdentifyModes(Exponents(Oscillators(K, C)), ref), UsageError);
  ref = Reference({1.0});
  ref.labels.push_back("extra");
  EXPECT_THROW(IdentifyModes(Exponents(Oscillators(K, C)), ref), UsageError);
}

// Veering: w = 1.0 and 1.05, coupling kappa from 0 to 0.3. At the end the eigenvectors
// are mixed ~60/40 (identification alone flags them), but tracking by MAC keeps the
// labels on continuous branches: "mode1" is always the lower frequency.
TEST(ModeTrackingTest, FollowsVeeringModes) {
  const ModeReference ref = Reference({1.0, 1.05});
  const Eigen::MatrixXd C = 0.04 * Eigen::MatrixXd::Identity(2, 2);
  std::vector<IdentifiedMode> previous;
  for (int step = 0; step <= 15; ++step) {
    const double kappa = 0.02 * step;
    Eigen::MatrixXd K(2, 2);
    K << 1.0, kappa, kappa, 1.05 * 1.05;
    const Eigen::MatrixXd A = Oscillators(K, C);
    const auto exponents = Exponents(A);
    const auto modes =
        step == 0 ? IdentifyModes(exponents, ref) : TrackModes(previous, exponents, ref);
    const IdentifiedMode *m1 = Find(modes, "mode1"), *m2 = Find(modes, "mode2");
    ASSERT_TRUE(m1 && m2) << step;
    EXPECT_LT(m1->omega, m2->omega) << step;
    EXPECT_FALSE(m1->ambiguous) << step << ": " << m1->note;
    EXPECT_FALSE(m2->ambiguous) << step << ": " << m2->note;
    if (step > 0) {
      EXPECT_GT(m1->mac, 0.95) << step;
    }
    // Exact frequencies from eig(A).
    const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
    double lo = 1e9, hi = -1e9;
    for (int k = 0; k < eig.size(); ++k) {
      if (eig[k].imag() > 0) {
        lo = std::min(lo, eig[k].imag());
        hi = std::max(hi, eig[k].imag());
      }
    }
    EXPECT_NEAR(m1->omega, lo, 1e-7) << step;
    EXPECT_NEAR(m2->omega, hi, 1e-7) << step;
    if (step == 15) {
      const auto alone = IdentifyModes(exponents, ref);
      EXPECT_TRUE(alone[0].ambiguous && alone[1].ambiguous);
    }
    previous = modes;
  }
}

// A mode whose frequency rises through 1.5 (omega mod 1 through 1/2, where the member
// of the pair with Im Lambda > 0 swaps): tracking keeps the frequency continuous.
TEST(ModeTrackingTest, FrequencyContinuousThroughHalfInteger) {
  const ModeReference ref = Reference({1.3});
  std::vector<IdentifiedMode> previous;
  for (int step = 0; step <= 8; ++step) {
    const double w = 1.3 + 0.05 * step;
    Eigen::MatrixXd K(1, 1), C(1, 1);
    K << w * w + 0.0025;
    C << 0.1;
    const auto exponents = Exponents(Oscillators(K, C));
    const auto modes =
        step == 0 ? IdentifyModes(exponents, ref) : TrackModes(previous, exponents, ref);
    const IdentifiedMode* mode = Find(modes, "mode1");
    ASSERT_NE(mode, nullptr) << step;
    EXPECT_NEAR(mode->omega, w, 1e-7) << step;
    previous = modes;
  }
}

}  // namespace
}  // namespace rotoraero
