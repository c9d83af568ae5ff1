// The shared test utilities (tests/support/test_support.h) themselves.
#include "support/test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace rotoraero::testing_support {
namespace {

using ::testing::HasSubstr;

TEST(TestSupportTest, TempDirIsFreshAndRemovedWithItsContents) {
  std::filesystem::path where;
  {
    TempDir t("rotoraero-support");
    where = t.path();
    EXPECT_TRUE(std::filesystem::is_directory(where));
    EXPECT_TRUE(std::filesystem::is_empty(where));
    std::filesystem::create_directories(t / "a");
    std::ofstream(t / "a" / "f.txt") << "x\ny";
    EXPECT_EQ(ReadFile(t / "a" / "f.txt"), "x\ny");
    std::filesystem::permissions(
        t / "a", std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    TempDir other("rotoraero-support");
    EXPECT_NE(other.path(), where);
  }
  EXPECT_FALSE(std::filesystem::exists(where));
  EXPECT_EQ(ReadFile(where / "missing"), "");
}

TEST(TestSupportTest, CliStatusAndStreams) {
  const CliResult help = RunCli("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, HasSubstr("Usage"));
  const CliResult bad = RunCli("no-such-command");
  EXPECT_NE(bad.status, 0);
  EXPECT_FALSE(bad.err.empty());
}

TEST(TestSupportTest, MatrixComparisonAndThrowMessages) {
  Eigen::Matrix2d a;
  a << 1, 2, 3, 4;
  Eigen::Matrix2d b = a;
  b(1, 0) += 1e-9;
  EXPECT_TRUE(MatricesNear(a, b, 1e-8));
  const ::testing::AssertionResult r = MatricesNear(a, b, 1e-10);
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message(), HasSubstr("at (1, 0)"));
  EXPECT_FALSE(MatricesNear(Eigen::MatrixXd(a), Eigen::MatrixXd::Zero(3, 3), 1.0));
  EXPECT_EQ(MessageOf<std::invalid_argument>([] { throw std::invalid_argument("bad key"); }),
            "bad key");
  ROTORAERO_EXPECT_THROW_WITH(throw std::runtime_error("disk full: /x"), std::runtime_error,
                              "disk full");
}

}  // namespace
}  // namespace rotoraero::testing_support
