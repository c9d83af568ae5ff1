// The complete analysis of the paper's baselines: convergence, hover against the
// independently computed eigenvalues of the constant-coefficient linearized system
// (the tabulated linearization against the paper's direct evaluation is in
// direct_linearization_test.cc).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "analysis/analysis.h"
#include "core/constants.h"
#include "core/error.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

// With the paper's six coupled modes (the default is 12): these tests are about the
// solvers, not the basis.
Case Baseline(const std::string& name) {
  return LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/" + name + ".toml",
                  {"solution.modes=6"});
}

// In hover the blade's equations have constant coefficients about the converged
// (steady) response, so the Floquet exponents must be the eigenvalues of the Jacobian
// A = [I - dF/dq']^{-1} dF/dq there, up to multiples of i (per rev).
TEST(AnalysisTest, HoverExponentsAreEigenvaluesOfTheLinearizedSystem) {
  Case c = Baseline("stiff-inplane");
  c.solution.ql_tolerance = 1e-9;  // linearize about the steady state to round-off
  Structure s = BuildStructure(c);
  AnalysisResult r = Analyze(c, s, 0.0);
  ASSERT_TRUE(r.ok()) << r.failure;
  auto sys = MakeBladeSystem(c, s, r.point, SystemOptionsFrom(c.solution));
  const int n = sys->size();
  // The hover response is steady: its samples agree to the integration accuracy.
  const Eigen::MatrixXd& samples = r.response.response.sample_matrix();
  Eigen::VectorXd q = samples.rowwise().mean(), qd = Eigen::VectorXd::Zero(n), F;
  EXPECT_LT((samples.colwise() - q).lpNorm<Eigen::Infinity>(), 1e-5 * q.lpNorm<Eigen::Infinity>());
  Eigen::MatrixXd dq, dqd;
  sys->Evaluate(0.7, q, qd, &F, &dq, &dqd);
  EXPECT_LT(F.lpNorm<Eigen::Infinity>(), 1e-8);  // and an equilibrium
  Eigen::MatrixXd A = (Eigen::MatrixXd::Identity(n, n) - dqd).lu().solve(dq);
  Eigen::ComplexEigenSolver<Eigen::MatrixXd> es(A);
  for (const auto& e : r.response.exponents()) {
    double best = 1e9;
    for (int i = 0; i < n; ++i) {
      std::complex<double> l = es.eigenvalues()(i);
      double dim = l.imag() - e.omega;
      dim -= std::round(dim);  // frequency modulo 1/rev
      best = std::min(best, std::hypot(l.real() - e.zeta, dim));
    }
    EXPECT_LT(best, 2e-7) << "exponent " << e.zeta << " + " << e.omega << "i";
  }
}

// Both baselines converge from the rigid blade. In hover the convergence is quadratic
// (changes at least squared, up to the integration floor). In forward flight the loads
// jump where reversed flow begins or ends, and the linearization of Eqs. (4)-(8) does not
// see those azimuths move with q (no saltation term), so once the jumps are resolved
// (docs/solvers.md Eqs. P6-P7) the last iterations converge linearly: measured ratios of
// successive changes 0.02 to 0.14 (6 modes), where the Gibbs-smoothed plain table had
// converged quadratically to a less accurate response.
TEST(AnalysisTest, BaselinesConverge) {
  for (const char* name : {"stiff-inplane", "soft-inplane"}) {
    Case c = Baseline(name);
    Structure s = BuildStructure(c);
    for (double mu : {0.0, 0.3, 0.5}) {
      AnalysisResult r = Analyze(c, s, mu);
      ASSERT_TRUE(r.ok()) << name << " mu " << mu << ": " << r.failure;
      EXPECT_LE(r.response.iterations(), 8) << name << " mu " << mu;
      const auto& h = r.response.history;
      const int k = static_cast<int>(h.size()) - 1;
      EXPECT_LT(h[k].response_change, 1e-5);
      if (mu == 0.0) {
        // the step before last was small, the last one much smaller
        EXPECT_LT(h[k].response_change,
                  10 * h[k - 1].response_change * h[k - 1].response_change + 1e-9);
      } else {
        EXPECT_LT(h[k].response_change, 0.2 * h[k - 1].response_change) << name << " mu " << mu;
      }
      EXPECT_EQ(r.tip.psi_deg.size(), 73u);
      for (const auto& m : r.modes) EXPECT_FALSE(m.label.empty());
    }
  }
}

TEST(AnalysisTest, NoAirIsAClearInputError) {
  Case c = Baseline("stiff-inplane");
  c.rotor.lock_number = 0.0;
  Structure s = BuildStructure(c);
  EXPECT_THROW(Analyze(c, s, 0.3), InputError);
}

}  // namespace
}  // namespace rotoraero
