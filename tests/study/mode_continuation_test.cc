// Labels and frequency branches by continuation (solve/mode_continuation.h), each against
// a reference computed here another way: eigenvalues of B for constant coefficients, the
// harmonic content of the periodic eigenvector from Phi(psi) integrated by the ODE solver
// (not the continuation's Magnus product) in forward flight, the trace identity, and the
// failure cases of issue 9 on the paper's blades.
#include "solve/mode_continuation.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <map>
#include <unsupported/Eigen/MatrixFunctions>

#include "analysis/analysis.h"
#include "core/constants.h"
#include "io/analysis_report.h"
#include "io/case_reader.h"
#include "model/blade_system.h"
#include "problems/textbook.h"
#include "solve/ode.h"
#include "study/sweep.h"
#include "support/periodic_table.h"

namespace rotoraero {
namespace {

using Complex = std::complex<double>;

using testing_support::Table;

Eigen::MatrixXd At(const PeriodicInterpolant& B, double psi) {
  Eigen::VectorXd e;
  B.Evaluate(psi, &e, nullptr);
  const int n = static_cast<int>(std::lround(std::sqrt(e.size())));
  return Eigen::Map<const Eigen::MatrixXd>(e.data(), n, n);
}

std::vector<FloquetExponent> Exponents(const PeriodicInterpolant& B, int n) {
  FloquetOptions o;
  o.ode.tolerance = 1e-10;
  FloquetResult r = ComputeFloquet([&](double psi, Eigen::MatrixXd* b) { *b = At(B, psi); }, n, o);
  EXPECT_TRUE(r.converged()) << r.message;
  return r.exponents;
}

// Independent reference of the branch: Phi(psi) v by the ODE solver at K azimuths,
// p = exp(-eta psi) Phi v in reference coordinates weighted to mechanical energy
// (w_r a_r, a'_r), its DFT, and the frequency |omega_p + k| of the largest harmonic
// (for a real multiplier the mirror harmonics -k - 2 omega_p summed in).
struct Branch {
  double omega = 0.0, share = 0.0;
};
Branch HarmonicReference(const PeriodicInterpolant& B, const FloquetExponent& e,
                         const ModeReference& ref, double continued) {
  const int n = static_cast<int>(e.eigenvector.size());
  const int m = static_cast<int>(ref.projection.cols()),
            R = static_cast<int>(ref.projection.rows());
  const int K = 64;
  OdeOptions o;
  o.tolerance = 1e-10;
  std::vector<double> psi;
  for (int k = 0; k < K; ++k) psi.push_back(2 * kPi * k / K);
  Eigen::MatrixXcd x = Eigen::MatrixXcd::Zero(n, K);
  for (int part = 0; part < 2; ++part) {  // real and imaginary parts of v
    const Eigen::VectorXd v0 =
        part == 0 ? Eigen::VectorXd(e.eigenvector.real()) : Eigen::VectorXd(e.eigenvector.imag());
    OdeResult r = Integrate([&](double p, const Eigen::Ref<const Eigen::VectorXd>& q,
                                Eigen::Ref<Eigen::VectorXd> qd) { qd = At(B, p) * q; },
                            0.0, 2 * kPi, v0, psi, o);
    EXPECT_TRUE(r.summary.converged());
    for (int k = 0; k < K; ++k)
      x.col(k) += (part == 0 ? Complex(1) : Complex(0, 1)) * r.x[k].cast<Complex>();
  }
  const double wp = std::abs(e.omega);
  const Complex eta(e.zeta, wp);
  std::map<int, double> energy;
  for (int k = -K / 2 + 1; k <= K / 2; ++k) {
    Eigen::VectorXcd c = Eigen::VectorXcd::Zero(2 * R);
    for (int j = 0; j < K; ++j) {
      Eigen::VectorXcd a(2 * R);
      for (int r = 0; r < R; ++r) {
        a[r] = std::max(ref.frequencies[r], 0.1) *
               (ref.projection.row(r).cast<Complex>() * x.col(j).head(m))(0);
        a[R + r] = (ref.projection.row(r).cast<Complex>() * x.col(j).segment(m, m))(0);
      }
      c += std::exp(-eta * psi[j]) * std::polar(1.0 / K, -k * psi[j]) * a;
    }
    // keyed by the signed frequency omega_p + k (doubled, an integer for real multipliers)
    const int key = static_cast<int>(std::lround(2 * (wp + k)));
    energy[e.is_real() ? std::abs(key) : key] += c.squaredNorm();
  }
  double total = 0, best = -1;
  int best_key = 0;
  for (auto [key, en] : energy) {
    total += en;
    if (en > best) best = en, best_key = key;
  }
  double f = best_key / 2.0;
  if (!e.is_real()) f = wp + std::lround(f - wp);
  f += K * std::lround((continued - f) / K);  // alias, as the code under test
  return {std::abs(f), best / total};
}

// Continuation result for the member of a pair nearest `zeta` and its reference.
const IdentifiedMode* ByLabel(const std::vector<IdentifiedMode>& modes, const std::string& l) {
  for (const auto& m : modes)
    if (m.label == l) return &m;
  return nullptr;
}

TEST(ModeContinuationTest, ConstantCoefficientsGiveTheEigenvaluesOfB) {
  // Coupled, damped oscillators with frequencies on every kind of branch (0.7 = 1 - 0.3,
  // 1.15, 3.45, 8.7): the frequencies are Im eig(B), the labels those of the nearest
  // uncoupled oscillator, nothing flagged.
  const std::vector<double> w = {0.7, 1.15, 3.45, 8.7};
  const int m = 4, n = 8;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  A.topRightCorner(m, m).setIdentity();
  for (int i = 0; i < m; ++i) {
    A(m + i, i) = -w[i] * w[i];
    A(m + i, m + i) = -0.05 * (i + 1);
    if (i + 1 < m) A(m + i, i + 1) = A(m + i + 1, i) = -0.1;
  }
  ModeReference ref;
  ref.projection = Eigen::MatrixXd::Identity(m, m);
  ref.frequencies = w;
  for (int i = 0; i < m; ++i) ref.labels.push_back("mode" + std::to_string(i + 1));
  const PeriodicInterpolant B = Table([&](double, Eigen::MatrixXd* b) { *b = A; }, n, 8);
  const auto modes = LabelByContinuation(Exponents(B, n), B, ref);
  ASSERT_EQ(modes.size(), 4u);
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
  for (int i = 0; i < m; ++i) {
    const IdentifiedMode* mode = ByLabel(modes, ref.labels[i]);
    ASSERT_NE(mode, nullptr) << i;
    Complex exact = eig[0];
    for (int k = 0; k < n; ++k)
      if (std::abs(eig[k].imag() - w[i]) < std::abs(exact.imag() - w[i])) exact = eig[k];
    EXPECT_NEAR(mode->omega, exact.imag(), 1e-9) << mode->label;
    EXPECT_NEAR(mode->zeta, exact.real(), 1e-7) << mode->label;
    EXPECT_EQ(mode->branch_confidence, 1.0);
    EXPECT_FALSE(mode->ambiguous) << mode->note;
  }
}

TEST(ModeContinuationTest, PeriodicBranchesMatchTheHarmonicContentOfTheODESolution) {
  const CoupledOscillators system(4, 0.3, 0.04);
  const int n = system.size();
  const PeriodicInterpolant B =
      Table([&](double psi, Eigen::MatrixXd* b) { system.Matrix(psi, b); }, n);
  const auto exponents = Exponents(B, n);
  const ModeReference ref = system.Modes();
  const auto modes = LabelByContinuation(exponents, B, ref);
  ASSERT_EQ(modes.size(), 4u);
  std::map<std::string, int> seen;
  for (const auto& mode : modes) {
    ++seen[mode.label];
    const Branch b = HarmonicReference(B, exponents[mode.exponent], ref, mode.continued_omega);
    EXPECT_NEAR(mode.omega, b.omega, 1e-9) << mode.label;
    EXPECT_NEAR(mode.branch_confidence, b.share, 2e-3) << mode.label;
  }
  EXPECT_EQ(seen.size(), 4u);  // every label once
}

TEST(ModeContinuationTest, ALockedPairIsOneEntryWithBothRealParts) {
  // Mathieu's equation x'' + 0.1 x' + (a + 2 q cos 2 psi) x = 0 inside the first
  // instability tongue (a = 1, q = 0.4): the pair locks at 1/rev (two real positive
  // multipliers; in psi-per-rev units the tongue of cos 2 psi sits at omega = 1).
  const double a = 1.0, q = 0.4, c = 0.1;
  auto matrix = [&](double psi, Eigen::MatrixXd* b) {
    b->resize(2, 2);
    *b << 0, 1, -(a + 2 * q * std::cos(2 * psi)), -c;
  };
  const PeriodicInterpolant B = Table(matrix, 2);
  const auto exponents = Exponents(B, 2);
  ASSERT_TRUE(exponents[0].is_real() && exponents[1].is_real());
  ModeReference ref;
  ref.projection = Eigen::MatrixXd::Identity(1, 1);
  ref.frequencies = {1.0};
  ref.labels = {"flap1"};
  const auto modes = LabelByContinuation(exponents, B, ref);
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_EQ(modes[0].label, "flap1");
  EXPECT_TRUE(modes[0].locked);
  EXPECT_NEAR(modes[0].zeta, std::max(exponents[0].zeta, exponents[1].zeta), 1e-12);
  EXPECT_NEAR(modes[0].locked_zeta, std::min(exponents[0].zeta, exponents[1].zeta), 1e-12);
  // Trace: the two real parts sum to the mean of tr B = -c.
  EXPECT_NEAR(modes[0].zeta + modes[0].locked_zeta, -c, 1e-8);
  EXPECT_NEAR(modes[0].omega, 1.0, 1e-12);
}

// ---- the paper's blades -------------------------------------------------------------

Case Baseline(const std::string& name) {
  return LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + name + ".toml");
}

AnalysisResult AnalyzeCase(Case c, double mu) {
  Structure s = BuildStructure(c);
  AnalysisResult r = Analyze(c, s, mu);
  EXPECT_TRUE(r.ok()) << r.failure;
  return r;
}

// Hover: every reported frequency and real part is an eigenvalue of the Jacobian of the
// blade system about the converged steady state (computed here, not from the table; the
// steady state is converged to ql_tolerance = 1e-5, hence 1e-4).
void ExpectHoverEigenvalues(Case c) {
  Structure s = BuildStructure(c);
  AnalysisResult r = Analyze(c, s, 0.0);
  ASSERT_TRUE(r.ok()) << r.failure;
  auto sys = MakeBladeSystem(c, s, r.point, SystemOptionsFrom(c.solution));
  const int n = sys->size();
  Eigen::VectorXd q = r.response.response.sample_matrix().rowwise().mean(), F;
  Eigen::MatrixXd dq, dqd;
  sys->Evaluate(0.0, q, Eigen::VectorXd::Zero(n), &F, &dq, &dqd);
  const Eigen::MatrixXd A = (Eigen::MatrixXd::Identity(n, n) - dqd).lu().solve(dq);
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
  std::map<std::string, int> seen;
  for (const IdentifiedMode& m : r.modes) {
    ++seen[m.label];
    double best = 1e9;
    for (int i = 0; i < n; ++i) best = std::min(best, std::abs(eig[i] - Complex(m.zeta, m.omega)));
    EXPECT_LT(best, 1e-4) << m.label << " " << m.zeta << " + " << m.omega << "i";
    EXPECT_FALSE(m.ambiguous) << m.label << ": " << m.note;
  }
  EXPECT_EQ(seen.size(), r.modes.size());  // each label once
  EXPECT_EQ(seen.count(""), 0u);
}

TEST(ModeContinuationTest, HoverFrequenciesAreEigenvaluesOfBForBothBases) {
  ExpectHoverEigenvalues(Baseline("stiff-inplane"));
  ExpectHoverEigenvalues(Baseline("soft-inplane"));
  Case c = Baseline("stiff-inplane");
  c.solution.basis = Basis::kUncoupled;
  ExpectHoverEigenvalues(c);  // was flap2 at 3.620 (eig: 3.380)
  // Issue 9: flap1 was at 1.950, flap2 at 7.628 (eig: 1.050, 3.372).
  c.blade.targets.lag1 = 8.0;
  c.blade.targets.torsion1 = 20.0;
  ExpectHoverEigenvalues(c);
}

// Forward flight: every branch is the one of the independently computed harmonic
// content, and the labels of the failure cases.
void ExpectHarmonicBranches(const AnalysisResult& r) {
  for (const IdentifiedMode& m : r.modes) {
    const Branch b = HarmonicReference(r.response.linearization, r.response.exponents()[m.exponent],
                                       r.reference, m.continued_omega);
    EXPECT_NEAR(m.omega, b.omega, 0.01) << m.label;
    EXPECT_NEAR(m.branch_confidence, b.share, 0.02) << m.label;
  }
}

TEST(ModeContinuationTest, TableOnePointBranchesAndLabels) {
  Case c = Baseline("stiff-inplane");
  c.solution.basis = Basis::kUncoupled;
  const AnalysisResult r = AnalyzeCase(c, 0.4);
  ExpectHarmonicBranches(r);
  const IdentifiedMode* flap2 = ByLabel(r.modes, "flap2");
  ASSERT_NE(flap2, nullptr);
  // Was 3.615. The harmonic content gave 3.376 before the section-spin correction of
  // issue 9 section 3, which lowers flap2 by about 0.014/rev at this point (the branch
  // itself is checked against the harmonic content above).
  EXPECT_NEAR(flap2->omega, 3.36, 0.01);
  EXPECT_GT(flap2->branch_confidence, 0.8);
  // lag1 is locked at 1.5/rev: one entry with both real multipliers.
  const IdentifiedMode* lag1 = ByLabel(r.modes, "lag1");
  ASSERT_NE(lag1, nullptr);
  EXPECT_TRUE(lag1->locked);
  EXPECT_DOUBLE_EQ(lag1->omega, 1.5);
  EXPECT_EQ(r.modes.size(), 6u);
  // The JSON: one entry per mode with its branch confidence, the locked pair's two real
  // parts under one label, and the trace check.
  const nlohmann::json j = AnalysisJson("stiff-inplane", r);
  const auto& ex = j["stability"]["exponents"];
  ASSERT_EQ(ex.size(), 6u);
  for (const auto& e : ex) {
    EXPECT_TRUE(e.contains("branch_confidence"));
    if (e["mode"] == "lag1") {
      ASSERT_TRUE(e.contains("reals"));
      EXPECT_EQ(e["reals"][0].get<double>(), lag1->zeta);
      EXPECT_EQ(e["reals"][1].get<double>(), lag1->locked_zeta);
    }
  }
  const auto& tc = j["stability"]["trace_check"];
  EXPECT_NEAR(tc["sum_exponents"].get<double>(), tc["mean_trace"].get<double>(), 1e-6);
}

TEST(ModeContinuationTest, HighAdvanceRatioLag2StaysOnItsBranch) {
  Case c = Baseline("stiff-inplane");
  const AnalysisResult coupled = AnalyzeCase(c, 0.5);
  c.solution.basis = Basis::kUncoupled;
  const AnalysisResult r = AnalyzeCase(c, 0.5);
  ExpectHarmonicBranches(r);
  const IdentifiedMode* lag2 = ByLabel(r.modes, "lag2");
  const IdentifiedMode* lag2c = ByLabel(coupled.modes, "lag2");
  ASSERT_TRUE(lag2 && lag2c);
  EXPECT_NEAR(lag2->omega, lag2c->omega, 0.06);  // was 8.296 against 8.73
  EXPECT_NEAR(lag2->omega, 8.70, 0.01);
}

TEST(ModeContinuationTest, WiderChordKeepsTorsionAndFlapLabels) {
  for (double chord : {0.0733, 0.078}) {
    Case c = Baseline("stiff-inplane");
    c.solution.basis = Basis::kUncoupled;
    c.blade.chord = chord;
    const AnalysisResult r = AnalyzeCase(c, 0.4);
    ExpectHarmonicBranches(r);
    std::map<std::string, int> seen;
    for (const auto& m : r.modes) ++seen[m.label];
    EXPECT_EQ(seen.size(), 6u) << chord;
    EXPECT_EQ(seen.count(""), 0u) << chord;
    // The torsion exponent (real part -0.33 / -0.36) is torsion1, not unlabelled, and
    // neither torsion1 nor flap1 is on the real pair at 1.5/rev.
    const IdentifiedMode* t1 = ByLabel(r.modes, "torsion1");
    const IdentifiedMode* f1 = ByLabel(r.modes, "flap1");
    ASSERT_TRUE(t1 && f1);
    EXPECT_LT(t1->zeta, -0.3) << chord;
    EXPECT_FALSE(t1->is_real || f1->is_real) << chord;
  }
}

// Stiff blade, x_I = -0.05 c, mu = 0.5, the paper's six modes: flap1 is locked at
// 1.5/rev and flap2 and lag1 are close to it. Every label is one entry and the real pair
// is one locked entry. (Before the physics corrections of issue 9 section 3, flap1 and
// flap2 both locked on the way and unlocked with exchanged members here; that exchange no
// longer occurs at this point, so its flag is not exercised by this test.)
TEST(ModeContinuationTest, LockedPairNearOtherModesKeepsOneLabelEach) {
  Case c = Baseline("stiff-inplane");
  c.solution.modes = 6;
  c.blade.x_I = -0.05;
  const AnalysisResult r = AnalyzeCase(c, 0.5);
  std::map<std::string, int> seen;
  for (const auto& m : r.modes) ++seen[m.label];
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ(seen.count(""), 0u);
  for (const auto& [label, count] : seen) EXPECT_EQ(count, 1) << label;
  int locked = 0;
  for (const auto& m : r.modes) locked += m.locked;
  EXPECT_EQ(locked, 1);
}

// Nodal coordinates in hover: the analysis itself is slow (n ~ 120), so the hover
// linearization about the undeflected blade at the trimmed collective stands in for it.
// Every labelled exponent must be the one of the same label in modal coordinates (within
// the truncation of the coupled basis), not a nearly undamped spurious exponent.
TEST(ModeContinuationTest, NodalHoverLabelsTheModalExponents) {
  Case c = Baseline("stiff-inplane");
  Structure s = BuildStructure(c);
  const TrimResult trim = TrimCase(c, s, 0.0);
  ASSERT_TRUE(trim.converged());
  const OperatingPoint point{
      .theta0 = trim.theta0, .theta1c = 0, .theta1s = 0, .mu = 0, .lambda = trim.lambda};
  auto labels = [&](Coordinates coordinates) {
    Case k = c;
    k.solution.coordinates = coordinates;
    auto sys = MakeBladeSystem(k, s, point, SystemOptionsFrom(k.solution));
    const int n = sys->size();
    Eigen::VectorXd F;
    Eigen::MatrixXd dq, dqd;
    sys->Evaluate(0.0, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), &F, &dq, &dqd);
    const Eigen::MatrixXd A = (Eigen::MatrixXd::Identity(n, n) - dqd).lu().solve(dq);
    const PeriodicInterpolant B = Table([&](double, Eigen::MatrixXd* b) { *b = A; }, n, 8);
    const Eigen::MatrixXd phi = (2 * kPi * A).exp();
    return LabelByContinuation(CharacteristicExponents(phi), B, sys->Modes());
  };
  const auto modal = labels(Coordinates::kModal);
  const auto nodal = labels(Coordinates::kNodal);
  int labelled = 0;
  for (const auto& m : nodal) {
    if (m.label.empty()) continue;
    ++labelled;
    const IdentifiedMode* ref = ByLabel(modal, m.label);
    ASSERT_NE(ref, nullptr) << m.label;
    EXPECT_NEAR(m.zeta, ref->zeta, 0.02) << m.label;
    EXPECT_NEAR(m.omega, ref->omega, 0.05) << m.label;
  }
  EXPECT_EQ(labelled, c.solution.modes);  // every mode of the modal reference
  const IdentifiedMode* t1 = ByLabel(nodal, "torsion1");
  ASSERT_NE(t1, nullptr);
  EXPECT_LT(t1->zeta, -0.1);  // was a nearly undamped exponent (-0.0008)
}

// Trace identity (Liouville): sum of all exponents = mean of tr B.
TEST(ModeContinuationTest, TraceIdentityOnBothBaselinesAndTheRigidFlap) {
  for (const char* name : {"stiff-inplane", "soft-inplane"}) {
    const AnalysisResult r = AnalyzeCase(Baseline(name), 0.3);
    EXPECT_NEAR(r.trace.sum_exponents, r.trace.mean_trace, 1e-6 * std::abs(r.trace.mean_trace))
        << name;
    EXPECT_LT(r.trace.mean_trace, 0.0);
  }
  Case rigid = Baseline("rigid-flap");
  const AnalysisResult r = AnalyzeRigidFlap(rigid, 0.3);
  ASSERT_TRUE(r.ok()) << r.failure;
  // Rigid flap: tr B = -gamma/8 (aerodynamic flap damping, Johnson, Helicopter Theory).
  EXPECT_NEAR(r.trace.mean_trace, -rigid.model.lock_number / 8.0, 1e-9);
  EXPECT_NEAR(r.trace.sum_exponents, r.trace.mean_trace, 1e-8);
}

// A point of a sweep carries the labels and frequencies `analyze` gives it.
TEST(ModeContinuationTest, SweepAndAnalyzeAgree) {
  const SweepSpec spec = ParseSweepSpec("0:0.4:0.2", {});
  const SweepResult sweep = RunSweep(
      [](std::vector<std::string> overrides) {
        overrides.push_back("solution.basis=uncoupled");
        return LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml", overrides);
      },
      spec, {.jobs = 1});
  Case c = Baseline("stiff-inplane");
  c.solution.basis = Basis::kUncoupled;
  const AnalysisResult alone = AnalyzeCase(c, 0.4);
  const AnalysisResult& in_sweep = sweep.points.back().result;
  ASSERT_EQ(alone.modes.size(), in_sweep.modes.size());
  for (size_t i = 0; i < alone.modes.size(); ++i) {
    EXPECT_EQ(alone.modes[i].label, in_sweep.modes[i].label);
    EXPECT_EQ(alone.modes[i].omega, in_sweep.modes[i].omega);
  }
}

// The sweep's cross-check flags a label that MAC tracking from the previous point
// contradicts, and leaves agreeing labels alone.
TEST(ModeContinuationTest, SweepCrossCheckFlagsOnlyContradictedLabels) {
  auto mode = [](const std::string& label, int axis) {
    IdentifiedMode m;
    m.label = label;
    m.eigenvector = Eigen::VectorXcd::Unit(4, axis);
    return m;
  };
  AnalysisResult previous, agree, swapped;
  previous.mu = 0.1;
  previous.modes = {mode("flap1", 0), mode("lag1", 1)};
  agree.modes = {mode("flap1", 0), mode("lag1", 1)};
  swapped.modes = {mode("flap1", 1), mode("lag1", 0)};
  CrossCheckLabels(previous, &agree);
  CrossCheckLabels(previous, &swapped);
  for (const auto& m : agree.modes) EXPECT_FALSE(m.ambiguous) << m.note;
  for (const auto& m : swapped.modes) {
    EXPECT_TRUE(m.ambiguous);
    EXPECT_NE(m.note.find("tracking from mu = 0.1 would call it"), std::string::npos) << m.note;
  }
  EXPECT_EQ(swapped.modes[0].label, "flap1");  // flagged, not relabelled
}

}  // namespace
}  // namespace rotoraero
