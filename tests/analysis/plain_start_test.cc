// The plain-table start on the stiff baseline at mu = 0.5, default basis: the same
// labelled exponents as the paper's rigid start within issue 11's 1e-6 per rev, from
// fewer iterations on the full table (docs/solvers.md "Plain-table start").
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "analysis/analysis.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

int FullIterations(const QuasilinearizationReport& r) {
  int full = 0;
  for (const QuasilinearizationIteration& it : r.history) full += it.plain_start ? 0 : 1;
  return full;
}

TEST(PlainStartTest, SameExponentsAsTheRigidStartFromFewerFullIterations) {
  Case c = LoadCase(std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml", {});
  ASSERT_EQ(c.solution.start, ResponseStart::kAuto);
  const Structure s = BuildStructure(c);
  const AnalysisResult plain = Analyze(c, s, 0.5);
  c.solution.start = ResponseStart::kRigid;
  const AnalysisResult rigid = Analyze(c, s, 0.5);
  ASSERT_TRUE(plain.ok() && rigid.ok()) << plain.failure << rigid.failure;
  ASSERT_TRUE(plain.response.history.front().plain_start);
  for (const QuasilinearizationIteration& it : rigid.response.history) EXPECT_FALSE(it.plain_start);
  // Measured: 3 plain-table and 3 full iterations against 6 full.
  EXPECT_LT(FullIterations(plain.response), FullIterations(rigid.response));
  EXPECT_LT(plain.response.model_evaluations(), rigid.response.model_evaluations());

  std::map<std::string, const IdentifiedMode*> reference;
  for (const IdentifiedMode& m : rigid.modes) reference[m.label] = &m;
  ASSERT_EQ(plain.modes.size(), rigid.modes.size());
  for (const IdentifiedMode& m : plain.modes) {
    ASSERT_TRUE(reference.count(m.label)) << m.label;
    // Measured: within 9.5e-8 (real) and 2.9e-7 (imaginary).
    EXPECT_NEAR(m.zeta, reference[m.label]->zeta, 1e-6) << m.label;
    EXPECT_NEAR(m.omega, reference[m.label]->omega, 1e-6) << m.label;
  }
}

}  // namespace
}  // namespace rotoraero
