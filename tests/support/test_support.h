// Utilities shared by the tests (header-only; tests/ is on every test's include path):
// temporary directories, reading files, running the CLI binary, comparing matrices and
// checking an exception's type and message.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

namespace rotoraero::testing_support {

// A fresh directory for one test (mkdtemp under the system temp dir), removed with all
// it holds when it goes out of scope, read-only entries included.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "rotoraero-test") {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) ADD_FAILURE() << "mkdtemp failed: " << pattern;
    path_ = pattern;
  }
  ~TempDir() {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    for (auto it = fs::recursive_directory_iterator(path_, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// The whole file (binary), "" if it cannot be read.
inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One run of the `rotoraero` binary of this build.
struct CliResult {
  int status = -1;  // exit status (-1: did not exit normally)
  std::string out, err;
};

// Runs `rotoraero ARGS` through the shell (ARGS as typed on a command line), with
// standard output and error captured separately.
inline CliResult RunCli(const std::string& args) {
  CliResult r;
  TempDir dir("rotoraero-cli");
  const std::filesystem::path err = dir / "stderr";
  const std::string cmd = std::string(ROTORAERO_BINARY) + " " + args + " 2>'" + err.string() + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) {
    ADD_FAILURE() << "popen failed: " << cmd;
    return r;
  }
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe.get())) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe.release());
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = ReadFile(err);
  return r;
}

// |a - b| <= tolerance entrywise, with the sizes and the worst entry in the message.
template <class A, class B>
::testing::AssertionResult MatricesNear(const Eigen::MatrixBase<A>& a,
                                        const Eigen::MatrixBase<B>& b, double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "sizes differ: " << a.rows() << "x" << a.cols()
                                         << " and " << b.rows() << "x" << b.cols();
  Eigen::Index i = 0, j = 0;
  const double worst = (a - b).cwiseAbs().maxCoeff(&i, &j);
  if (!(worst <= tolerance))
    return ::testing::AssertionFailure()
           << "largest difference " << worst << " at (" << i << ", " << j << "): " << a(i, j)
           << " against " << b(i, j) << ", tolerance " << tolerance;
  return ::testing::AssertionSuccess();
}

// The message of the `E` thrown by `f`; "" with a test failure if `f` throws nothing or
// something else.
template <class E, class F>
std::string MessageOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "threw nothing";
  return "";
}

}  // namespace rotoraero::testing_support

// EXPECT that `statement` throws `type` whose what() contains `text`.
#define ROTORAERO_EXPECT_THROW_WITH(statement, type, text)                       \
  EXPECT_THAT(::rotoraero::testing_support::MessageOf<type>([&] { statement; }), \
              ::testing::HasSubstr(text))
