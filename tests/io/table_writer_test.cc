#include "io/table_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/format.h"
#include "support/test_support.h"

namespace rotoraero {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing_support::ReadFile;
using testing_support::TempDir;

std::vector<std::string> DirectoryEntries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FormatDoubleTest, ShortestRoundTripNeverTruncated) {
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(-2.0), "-2");
  EXPECT_EQ(FormatDouble(0.0), "0");
  EXPECT_EQ(FormatDouble(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(FormatDouble(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatDouble(1.2345678901234567e20), "1.2345678901234567e+20");
  EXPECT_EQ(FormatDouble(5e-324), "5e-324");
  EXPECT_EQ(FormatDouble(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatDouble(-std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatDouble(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatDouble(-std::numeric_limits<double>::infinity()), "-inf");
  // Random bit patterns: every finite double reads back exactly.
  std::mt19937_64 rng(42);
  int checked = 0;
  while (checked < 20000) {
    const uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    ++checked;
    const std::string text = FormatDouble(v);
    ASSERT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    ASSERT_LE(text.size(), 24u) << text;
  }
}

TEST(CsvFieldTest, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(CsvField("lag1"), "lag1");
  EXPECT_EQ(CsvField(""), "");
  EXPECT_EQ(CsvField("with space"), "with space");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvField("cr\r"), "\"cr\r\"");
}

TEST(CsvTableTest, HeaderAndRowsAtFullPrecision) {
  CsvTable t({"mu", "mode", "index", "damping, 1/rev"});
  t.AddRow({0.1, std::string("lag1"), std::int64_t{1}, -0.012345678901234567});
  t.AddRow({0.30000000000000004, std::string("flap \"1\""), std::int64_t{-2},
            std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(t.num_rows(), 2);
  EXPECT_EQ(t.ToString(),
            "mu,mode,index,\"damping, 1/rev\"\n"
            "0.1,lag1,1,-0.012345678901234567\n"
            "0.30000000000000004,\"flap \"\"1\"\"\",-2,nan\n");
}

TEST(CsvTableTest, RowOfWrongSizeIsAProgrammingError) {
  CsvTable t({"a", "b"});
  EXPECT_DEATH(t.AddRow({1.0}), "row.size\\(\\) == columns_.size\\(\\)");
}

TEST(WriteFileAtomicTest, CreatesDirectoriesAndLeavesNoTemporary) {
  TempDir tmp;
  const fs::path out = tmp.path() / "a" / "b" / "sweep.csv";
  CsvTable t({"x", "y"});
  t.AddRow({1.0, 2.5});
  WriteCsv(out, t);
  EXPECT_EQ(ReadFile(out), "x,y\n1,2.5\n");
  EXPECT_THAT(DirectoryEntries(out.parent_path()), ::testing::ElementsAre("sweep.csv"));
}

TEST(WriteFileAtomicTest, ReplacesAnExistingFileWhole) {
  TempDir tmp;
  const fs::path out = tmp.path() / "x.txt";
  WriteFileAtomic(out, std::string(10000, 'a'));
  WriteFileAtomic(out, "short\n");
  EXPECT_EQ(ReadFile(out), "short\n");
  EXPECT_THAT(DirectoryEntries(tmp.path()), ::testing::ElementsAre("x.txt"));
}

TEST(WriteFileAtomicTest, RelativePathWithoutDirectory) {
  TempDir tmp;
  const fs::path cwd = fs::current_path();
  fs::current_path(tmp.path());
  WriteFileAtomic("plain.txt", "x");
  fs::current_path(cwd);
  EXPECT_EQ(ReadFile(tmp.path() / "plain.txt"), "x");
}

TEST(WriteFileAtomicTest, UncreatableDirectoryIsAFileErrorNamingThePath) {
  TempDir tmp;
  const fs::path file = tmp.path() / "file";
  WriteFileAtomic(file, "x");
  const fs::path out = file / "sub" / "out.csv";  // a directory below a regular file
  try {
    WriteFileAtomic(out, "data");
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_EQ(e.where(), out.string());
    EXPECT_THAT(e.what(), StartsWith(out.string() + ": cannot create directory '" +
                                     (file / "sub").string() + "': "));
  }
  EXPECT_EQ(ReadFile(file), "x");
}

TEST(WriteFileAtomicTest, FailedRenameLeavesNothingHalfWritten) {
  TempDir tmp;
  const fs::path out = tmp.path() / "result.json";
  fs::create_directories(out / "occupied");  // rename onto a non-empty directory fails
  try {
    WriteJson(out, nlohmann::json{{"a", 1}});
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), StartsWith(out.string() + ": cannot write: "));
  }
  EXPECT_THAT(DirectoryEntries(tmp.path()), ::testing::ElementsAre("result.json"));
  EXPECT_TRUE(fs::is_directory(out / "occupied"));
}

TEST(WriteFileAtomicTest, UnwritableDirectoryIsAFileError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
  TempDir tmp;
  const fs::path dir = tmp.path() / "ro";
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  try {
    WriteFileAtomic(dir / "x.csv", "x");
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir / "x.csv").string()));
    EXPECT_THAT(e.what(), HasSubstr("Permission denied"));
  }
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WriteJsonTest, FullPrecisionAndValidJson) {
  TempDir tmp;
  const fs::path out = tmp.path() / "r.json";
  nlohmann::json doc = {{"eta", 0.1 + 0.2},
                        {"tiny", 1.2345678901234567e-300},
                        {"bad", std::numeric_limits<double>::quiet_NaN()},
                        {"label", "x\xff"}};
  WriteJson(out, doc);
  const std::string text = ReadFile(out);
  EXPECT_THAT(text, HasSubstr("0.30000000000000004"));
  EXPECT_EQ(text.back(), '\n');
  const nlohmann::json back = nlohmann::json::parse(text);
  EXPECT_EQ(back["eta"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(back["tiny"].get<double>(), 1.2345678901234567e-300);
  EXPECT_TRUE(back["bad"].is_null());
  EXPECT_EQ(back["label"].get<std::string>(), "x\xef\xbf\xbd");
}

}  // namespace
}  // namespace rotoraero
