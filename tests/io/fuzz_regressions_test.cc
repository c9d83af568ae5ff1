// The inputs of tests/fuzz/regressions (crashes and wrong answers found by hand and by
// the fuzzers) replayed in the normal suite: each must end in a Case or an InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "fuzz/case_input.h"

namespace rotoraero {
namespace {

TEST(FuzzRegressionsTest, EveryInputEndsInACaseOrAnInputError) {
  const std::filesystem::path dir =
      std::filesystem::path(ROTORAERO_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  int n = 0, refused = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    ++n;
    try {
      RunCaseInput(s.str());
    } catch (const InputError&) {
      ++refused;
    }
  }
  EXPECT_GE(n, 11);
  EXPECT_EQ(refused, n);  // every one of them is bad input
}

}  // namespace
}  // namespace rotoraero
