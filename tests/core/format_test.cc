#include "core/format.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace rotoraero {
namespace {

TEST(FormatTest, FixedScientificAndPercent) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Fixed(-0.013761, 5), "-0.01376");
  EXPECT_EQ(Fixed(0.5, 5, true), "+0.50000");
  EXPECT_EQ(Fixed(nan, 4), "-");
  EXPECT_EQ(Fixed(std::numeric_limits<double>::infinity(), 4), "-");
  EXPECT_EQ(Scientific(0.1134, 1), "1.1e-01");
  EXPECT_EQ(Scientific(nan, 1), "-");
  EXPECT_EQ(SignedPercent(0.1249), "+12 %");
  EXPECT_EQ(SignedPercent(-0.05), "-5 %");
  EXPECT_EQ(SignedPercent(nan), "-");
  EXPECT_EQ(Num(1.0 / 3.0), "0.333333");
}

TEST(FormatTest, CompactExponents) {
  EXPECT_EQ(FormatDouble(1e-5), "1e-05");
  EXPECT_EQ(FormatCompact(1e-5), "1e-5");
  EXPECT_EQ(FormatCompact(1e-10), "1e-10");
  EXPECT_EQ(FormatCompact(0.001), "0.001");
  EXPECT_EQ(FormatCompact(2.5e-7), "2.5e-7");
  EXPECT_EQ(FormatCompact(std::nan("")), "nan");
}

}  // namespace
}  // namespace rotoraero
