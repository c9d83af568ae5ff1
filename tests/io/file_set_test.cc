// A set of output files is written all or none, with temporaries unique to the writer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/error.h"
#include "io/table_writer.h"
#include "support/test_support.h"

namespace rotoraero {
namespace {

namespace fs = std::filesystem;
using testing_support::TempDir;

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FileSetTest, CommitWritesEveryFile) {
  TempDir t;
  {
    FileSet set;
    WriteFileAtomic(t.path() / "a.csv", "a");
    WriteFileAtomic(t.path() / "b.json", "b");
    EXPECT_FALSE(fs::exists(t.path() / "a.csv"));  // staged only
    set.Commit();
  }
  EXPECT_THAT(Entries(t.path()), ::testing::ElementsAre("a.csv", "b.json"));
}

TEST(FileSetTest, AFailureLeavesNoneOfTheSetAndTheOldFiles) {
  TempDir t;
  WriteFileAtomic(t.path() / "a.csv", "old");
  WriteFileAtomic(t.path() / "file", "x");
  try {
    FileSet set;
    WriteFileAtomic(t.path() / "a.csv", "new");
    WriteFileAtomic(t.path() / "file" / "b.csv", "b");  // below a regular file: fails
    set.Commit();
    FAIL() << "no FileError";
  } catch (const FileError&) {
  }
  EXPECT_THAT(Entries(t.path()), ::testing::ElementsAre("a.csv", "file"));
  std::ifstream in(t.path() / "a.csv");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "old");
}

TEST(FileSetTest, AnExceptionBeforeCommitLeavesNothing) {
  TempDir t;
  try {
    FileSet set;
    WriteFileAtomic(t.path() / "a.csv", "a");
    throw std::runtime_error("the computation failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(fs::is_empty(t.path()));
}

TEST(FileSetTest, ConcurrentWritersOfOnePathDoNotShareATemporary) {
  TempDir t;
  std::vector<std::thread> threads;
  std::atomic<int> errors{0};
  for (int i = 0; i < 8; ++i)
    threads.emplace_back([&, i] {
      for (int k = 0; k < 20; ++k) {
        try {
          WriteFileAtomic(t.path() / "same.csv", std::string(1000, char('a' + i)));
        } catch (const FileError&) {
          ++errors;
        }
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(errors.load(), 0);
  EXPECT_THAT(Entries(t.path()), ::testing::ElementsAre("same.csv"));
}

TEST(CheckOutputDirectoryTest, CreatesItOrSaysWhyNot) {
  TempDir t;
  CheckOutputDirectory(t.path() / "new" / "dir", "--output");
  EXPECT_TRUE(fs::is_directory(t.path() / "new" / "dir"));
  EXPECT_TRUE(fs::is_empty(t.path() / "new" / "dir"));
  WriteFileAtomic(t.path() / "file", "x");
  try {
    CheckOutputDirectory(t.path() / "file", "--output");
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith("--output '" + (t.path() / "file").string() +
                                                "': not a directory"));
  }
  EXPECT_THROW(CheckOutputDirectory(t.path() / "file" / "sub", "-o"), FileError);
}

}  // namespace
}  // namespace rotoraero
