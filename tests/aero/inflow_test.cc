#include "aero/inflow.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/constants.h"
#include "core/error.h"

namespace rotoraero {
namespace {

TEST(GlauertInflowTest, HoverIsSqrtHalfThrust) {
  for (double ct : {0.0, 0.001, 0.005, 0.012}) {
    const InflowSolution s = SolveGlauertInflow(ct, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(s.lambda, std::sqrt(ct / 2.0));
    EXPECT_DOUBLE_EQ(s.induced, s.lambda);
    EXPECT_EQ(s.iterations, 0);
  }
  // In hover the disk angle does not matter (no freestream).
  EXPECT_DOUBLE_EQ(GlauertInflow(0.005, 0.0, -0.3), 0.05);
}

// With alpha_R = 0, lambda = C_T / (2 sqrt(mu^2 + lambda^2)) is the quadratic in
// lambda^2:  lambda^4 + mu^2 lambda^2 - C_T^2 / 4 = 0, whose positive root is
// lambda^2 = (sqrt(mu^4 + C_T^2) - mu^2) / 2 = C_T^2 / (2 (mu^2 + sqrt(mu^4 + C_T^2))).")
TEST(GlauertInflowTest, LevelDiskMatchesClosedForm) {
  for (double mu : {0.01, 0.05, 0.1, 0.2, 0.35, 0.5}) {
    for (double ct : {0.002, 0.005, 0.01}) {
      const double l2 = ct * ct / (2.0 * (mu * mu + std::sqrt(std::pow(mu, 4) + ct * ct)));
      EXPECT_NEAR(GlauertInflow(ct, mu, 0.0), std::sqrt(l2), 1e-15) << mu << " " << ct;
    }
  }
}

// Roots of the relation to 17 digits (30-digit arithmetic, by hand outside the code).
TEST(GlauertInflowTest, TiltedDiskMatchesReferenceRoots) {
  struct Case {
    double ct, mu, alpha_deg, lambda;
  };
  const Case cases[] = {
      {0.005, 0.1, 0.0, 0.024293413587832282},
      {0.005, 0.3, -5.0, 0.034525289596586816},  // nose down: more inflow
      {0.008, 0.2, 3.0, 0.0094959389724264321},  // nose up: less inflow
      {0.005, 0.5, -10.0, 0.093079041951473952},
  };
  for (const Case& c : cases) {
    const InflowSolution s = SolveGlauertInflow(c.ct, c.mu, c.alpha_deg * kDegToRad);
    EXPECT_NEAR(s.lambda, c.lambda, 1e-15) << c.mu << " " << c.alpha_deg;
    EXPECT_NEAR(s.induced, s.lambda + c.mu * std::tan(c.alpha_deg * kDegToRad), 1e-17);
    EXPECT_GT(s.iterations, 0);
    EXPECT_LT(s.iterations, 20);
    EXPECT_NEAR(GlauertResidual(s.lambda, c.ct, c.mu, c.alpha_deg * kDegToRad), 0.0, 1e-16);
  }
}

TEST(GlauertInflowTest, HighSpeedLimitIsThrustOverTwoMu) {
  // lambda_i -> C_T / (2 mu) when mu >> lambda.
  const double mu = 2.0;
  const InflowSolution s = SolveGlauertInflow(0.005, mu, 0.0);
  EXPECT_NEAR(s.induced, 0.005 / (2.0 * mu), 1e-9);
}

TEST(GlauertInflowTest, ZeroThrustIsTheFreestreamComponent) {
  EXPECT_NEAR(GlauertInflow(0.0, 0.3, -0.1), -0.3 * std::tan(-0.1), 1e-17);
}

TEST(GlauertInflowTest, RejectsImpossibleInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(GlauertInflow(-0.001, 0.1, 0.0), InputError);
  EXPECT_THROW(GlauertInflow(nan, 0.1, 0.0), InputError);
  EXPECT_THROW(GlauertInflow(0.005, -0.1, 0.0), InputError);
  EXPECT_THROW(GlauertInflow(0.005, 0.1, 0.5 * kPi), InputError);
  EXPECT_THROW(GlauertInflow(0.005, 0.1, nan), InputError);
  try {
    GlauertInflow(0.005, -0.1, 0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("advance ratio mu"), std::string::npos) << e.what();
  }
}

TEST(GlauertInflowTest, ReportsVortexRingState) {
  // Slow, steep descent: three roots of the relation.
  try {
    GlauertInflow(0.005, 0.01, 86.0 * kDegToRad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vortex-ring"), std::string::npos) << e.what();
  }
  // The same speed with the disk level has one root.
  EXPECT_NO_THROW(GlauertInflow(0.005, 0.01, 0.0));
}

// The vortex-ring verdict against the roots of lambda + m - C_T / (2 sqrt(mu^2 + lambda^2))
// counted on a grid (lambda = lambda_i - m, 0 < lambda_i <= C_T / (2 mu)); points whose
// count differs between two grids (near a double root) are skipped.
TEST(GlauertInflowTest, SeveralSolutionsWhereAGridCountsSeveralRoots) {
  auto roots = [](double ct, double mu, double m, int n) {
    auto g = [&](double l) { return l + m - ct / (2.0 * std::sqrt(mu * mu + l * l)); };
    const double lo = -m, hi = -m + ct / (2.0 * mu);
    int count = 0;
    for (int i = 0; i < n; ++i) {
      const double a = lo + (hi - lo) * i / n, b = lo + (hi - lo) * (i + 1) / n;
      if ((g(a) < 0.0) != (g(b) < 0.0)) ++count;
    }
    return count;
  };
  int several = 0, one = 0;
  for (double ct : {0.002, 0.005, 0.01})
    for (double mu = 0.002; mu <= 0.05; mu += 0.004)
      for (double deg = 50.0; deg <= 89.0; deg += 3.0) {
        const double alpha = deg * kDegToRad, m = mu * std::tan(alpha);
        const int count = roots(ct, mu, m, 20000);
        if (count != roots(ct, mu, m, 40000)) continue;
        bool vortex_ring = false;
        try {
          GlauertInflow(ct, mu, alpha);
        } catch (const InputError& e) {
          vortex_ring = std::string(e.what()).find("vortex-ring") != std::string::npos;
          EXPECT_TRUE(vortex_ring) << e.what();
        }
        EXPECT_EQ(vortex_ring, count > 1) << "C_T " << ct << ", mu " << mu << ", " << deg << " deg";
        ++(count > 1 ? several : one);
      }
  EXPECT_GT(several, 10);
  EXPECT_GT(one, 10);
}

}  // namespace
}  // namespace rotoraero
