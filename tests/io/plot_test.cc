#include "io/plot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/format.h"
#include "io/table_writer.h"
#include "support/test_support.h"

namespace rotoraero {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing_support::ReadFile;
using testing_support::TempDir;

// Width and height from the IHDR chunk of a PNG file; {0, 0} if it is not a PNG.
std::pair<uint32_t, uint32_t> PngSize(const fs::path& p) {
  const std::string s = ReadFile(p);
  if (s.size() < 24 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || s.compare(12, 4, "IHDR")) {
    return {0, 0};
  }
  auto be32 = [&s](size_t i) {
    return (uint32_t(uint8_t(s[i])) << 24) | (uint32_t(uint8_t(s[i + 1])) << 16) |
           (uint32_t(uint8_t(s[i + 2])) << 8) | uint32_t(uint8_t(s[i + 3]));
  };
  return {be32(16), be32(20)};
}

double Damping(double mu, double x_i) {
  return -0.02 + 0.09 * mu * mu * (1 + 10 * x_i) + 0.2 * x_i * mu;
}

// Damping of the lag mode against mu for three x_I, in long format: with `mu_outer` the
// rows of the three series are interleaved, otherwise each series is contiguous.
CsvTable DampingTable(bool mu_outer) {
  CsvTable t({"mu", "x_I", "mode", "damping"});
  const double x_is[] = {-0.05, 0.0, 0.05};
  for (int outer = 0; outer < (mu_outer ? 11 : 3); ++outer) {
    for (int inner = 0; inner < (mu_outer ? 3 : 11); ++inner) {
      const double mu = 0.05 * (mu_outer ? outer : inner);
      const double x_i = x_is[mu_outer ? inner : outer];
      t.AddRow({mu, x_i, std::string("lag1"), Damping(mu, x_i)});
    }
  }
  return t;
}

PlotSpec DampingSpec() {
  PlotSpec spec;
  spec.title = "Lag damping, soft in-plane blade";
  spec.x = "mu";
  spec.x_axis = {"advance ratio μ", "-"};
  spec.y_axis = {"damping Re(η)", "1/rev"};
  for (double x_i : {-0.05, 0.0, 0.05}) {
    spec.series.push_back({"damping",
                           {{"x_I", FormatDouble(x_i)}, {"mode", "lag1"}},
                           "x_I = " + FormatDouble(x_i) + " chord",
                           SeriesStyle::kLinesPoints});
  }
  spec.zero_line = true;
  spec.shade_unstable = true;
  return spec;
}

TEST(GnuplotScriptTest, DescribesThePlot) {
  const std::string s =
      GnuplotScript(DampingSpec(), "damping.csv", {"mu", "x_I", "mode", "damping"}, "damping");
  EXPECT_THAT(s, HasSubstr("# Columns of the data: 1=mu 2=x_I 3=mode 4=damping\n"));
  EXPECT_THAT(s, HasSubstr("set datafile separator comma\n"));
  EXPECT_THAT(s, HasSubstr("data = 'damping.csv'\n"));
  EXPECT_THAT(s, HasSubstr("set title 'Lag damping, soft in-plane blade' font ',15'\n"));
  EXPECT_THAT(s, HasSubstr("set xlabel 'advance ratio μ [-]'\n"));
  EXPECT_THAT(s, HasSubstr("set ylabel 'damping Re(η) [1/rev]'\n"));
  EXPECT_THAT(s, HasSubstr("set grid"));
  EXPECT_THAT(s, HasSubstr("set key outside"));
  EXPECT_THAT(s, HasSubstr("set terminal pngcairo size 900,600"));
  EXPECT_THAT(s, HasSubstr("set output 'damping.png'\n"));
  EXPECT_THAT(s, HasSubstr("set terminal svg size 900,600"));
  EXPECT_THAT(s, HasSubstr("set output 'damping.svg'\n"));
  EXPECT_THAT(s, HasSubstr("plot 0 with lines lc rgb '#404040' lw 1.5 dt 2 notitle, \\\n"));
  EXPECT_THAT(s, HasSubstr("set object 1 rectangle from graph 0, first 0 to graph 1, graph 1"));
  EXPECT_THAT(s, HasSubstr("keyentry with boxes"));
  EXPECT_THAT(s, HasSubstr("title 'unstable'"));
  // Three distinct line styles of width 2, and the series filtered by text.
  EXPECT_THAT(s, HasSubstr("set style line 1 lc rgb '#0072B2' lw 2 pt 7"));
  EXPECT_THAT(s, HasSubstr("set style line 2 lc rgb '#D55E00' lw 2 pt 5"));
  EXPECT_THAT(s, HasSubstr("set style line 3 lc rgb '#009E73' lw 2 pt 9"));
  EXPECT_THAT(s, HasSubstr("data skip 1 using (column(1)):(strcol(2) eq '-0.05' && strcol(3) "
                           "eq 'lag1' ? column(4) : NaN) with linespoints ls 1 title "
                           "'x_I = -0.05 chord'"));
}

TEST(GnuplotScriptTest, QuotesAndOptionalParts) {
  PlotSpec spec;
  spec.title = "Blade's \"lag\"\nmode";
  spec.x = "mu";
  spec.x_axis = {"μ", ""};
  spec.y_axis = {"ω", "1/rev"};
  spec.series = {{"freq", {}, "", SeriesStyle::kDashed}, {"freq2", {}, "b", SeriesStyle::kPoints}};
  const std::string s = GnuplotScript(spec, "it's.csv", {"mu", "freq", "freq2"}, "f");
  EXPECT_THAT(s, HasSubstr("set title 'Blade''s \"lag\" mode' font ',15'\n"));
  EXPECT_THAT(s, HasSubstr("data = 'it''s.csv'\n"));
  EXPECT_THAT(s, HasSubstr("set xlabel 'μ'\n"));
  EXPECT_THAT(s, HasSubstr("using (column(1)):(column(2)) with lines ls 1 dt 2 notitle"));
  EXPECT_THAT(s, HasSubstr("using (column(1)):(column(3)) with points ls 2 title 'b'"));
  EXPECT_THAT(s, Not(HasSubstr("keyentry")));
  EXPECT_THAT(s, Not(HasSubstr("set object")));
  EXPECT_THAT(s, Not(HasSubstr("plot 0 with")));
}

TEST(WritePlotTest, WithoutGnuplotTheScriptIsStillWritten) {
  TempDir tmp;
  const fs::path data = tmp.path() / "damping.csv";
  WriteCsv(data, DampingTable(false));
  const PlotResult r = WritePlot(data, DampingSpec(), "", std::nullopt);
  EXPECT_EQ(r.status, PlotStatus::kNoGnuplot);
  EXPECT_THAT(r.message, HasSubstr("gnuplot not found"));
  EXPECT_EQ(r.message.find('\n'), std::string::npos);
  EXPECT_EQ(r.script, tmp.path() / "damping.gp");
  EXPECT_THAT(ReadFile(r.script), HasSubstr("data = 'damping.csv'"));
  EXPECT_FALSE(fs::exists(r.png));
  EXPECT_FALSE(fs::exists(r.svg));
}

TEST(WritePlotTest, BadSpecOrDataIsReportedNotThrown) {
  TempDir tmp;
  const fs::path data = tmp.path() / "damping.csv";
  PlotResult r = WritePlot(data, DampingSpec(), "", std::nullopt);
  EXPECT_EQ(r.status, PlotStatus::kFailed);
  EXPECT_THAT(r.message, HasSubstr("cannot read"));

  WriteCsv(data, DampingTable(false));
  PlotSpec spec = DampingSpec();
  spec.series[1].where[0].column = "x_A";
  r = WritePlot(data, spec, "", std::nullopt);
  EXPECT_EQ(r.status, PlotStatus::kFailed);
  EXPECT_THAT(r.message, HasSubstr("no column 'x_A'"));
  EXPECT_FALSE(fs::exists(r.script));
}

TEST(WritePlotTest, FailingGnuplotIsReported) {
  TempDir tmp;
  const fs::path data = tmp.path() / "damping.csv";
  WriteCsv(data, DampingTable(false));
  PlotResult r = WritePlot(data, DampingSpec(), "d", fs::path("/bin/false"));
  EXPECT_EQ(r.status, PlotStatus::kFailed);
  EXPECT_THAT(r.message, HasSubstr("gnuplot failed on " + (tmp.path() / "d.gp").string()));
  EXPECT_THAT(r.message, HasSubstr("exit status 1"));
  EXPECT_TRUE(fs::exists(tmp.path() / "d.gp"));

  r = WritePlot(data, DampingSpec(), "d", fs::path("/nonexistent/gnuplot"));
  EXPECT_EQ(r.status, PlotStatus::kFailed);
  EXPECT_THAT(r.message, HasSubstr("No such file"));
}

class GnuplotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!FindGnuplot()) GTEST_SKIP() << "gnuplot is not on PATH";
  }
};

TEST_F(GnuplotTest, FindsGnuplotOnPath) {
  EXPECT_TRUE(FindGnuplot()->is_absolute());
  EXPECT_EQ(FindGnuplot()->filename(), "gnuplot");
  EXPECT_EQ(&FindGnuplot(), &FindGnuplot());  // looked up once
}

TEST_F(GnuplotTest, MakesPngAndSvg) {
  for (bool mu_outer : {false, true}) {
    TempDir tmp;
    const fs::path data = tmp.path() / "out" / "damping.csv";
    WriteCsv(data, DampingTable(mu_outer));
    const PlotResult r = WritePlot(data, DampingSpec());
    ASSERT_EQ(r.status, PlotStatus::kOk) << r.message;
    EXPECT_EQ(r.message, "");
    EXPECT_TRUE(fs::exists(r.script));
    EXPECT_EQ(r.png, tmp.path() / "out" / "damping.png");
    EXPECT_EQ(PngSize(r.png), std::make_pair(900u, 600u));
    EXPECT_GT(fs::file_size(r.png), 10000u);
    const std::string svg = ReadFile(r.svg);
    EXPECT_THAT(svg, HasSubstr("<svg"));
    EXPECT_THAT(svg, HasSubstr("x_I = -0.05 chord"));
    EXPECT_THAT(svg, HasSubstr("unstable"));
    // Each series is drawn as a line through its 11 points, whatever the row order.
    for (const char* colour : {"rgb(  0, 114, 178)", "rgb(213,  94,   0)", "rgb(  0, 158, 115)"}) {
      const size_t at = svg.find(std::string("<path stroke='") + colour + "'");
      ASSERT_NE(at, std::string::npos) << colour;
      const std::string path = svg.substr(at, svg.find("/>", at) - at);
      size_t segments = 0;
      for (char c : path) segments += c == 'L';
      EXPECT_EQ(segments, 1u + 10u) << colour << " (the legend sample and 10 segments)";
    }
  }
}

TEST_F(GnuplotTest, SeriesWithoutRowsIsAWarning) {
  TempDir tmp;
  const fs::path data = tmp.path() / "damping.csv";
  WriteCsv(data, DampingTable(false));
  PlotSpec spec = DampingSpec();
  spec.series[2].where[1].value = "flap9";  // no rows
  const PlotResult r = WritePlot(data, spec);
  EXPECT_EQ(r.status, PlotStatus::kOk);
  EXPECT_THAT(r.message, HasSubstr("warning: Skipping data file with no valid points"));
  EXPECT_EQ(r.message.find('\n'), std::string::npos);
}

TEST_F(GnuplotTest, ScriptErrorIsReportedAndLeavesNoImage) {
  TempDir tmp;
  const fs::path data = tmp.path() / "damping.csv";
  WriteCsv(data, DampingTable(false));
  PlotSpec spec = DampingSpec();
  spec.zero_line = false;
  spec.shade_unstable = false;
  for (PlotSeries& s : spec.series) s.where[1].value = "flap9";  // nothing to plot at all
  const PlotResult r = WritePlot(data, spec);
  EXPECT_EQ(r.status, PlotStatus::kFailed);
  EXPECT_THAT(r.message, HasSubstr("gnuplot failed on " + r.script.string() + ": exit status"));
  EXPECT_THAT(r.message, HasSubstr("\"damping.gp\" line "));
  EXPECT_THAT(r.message, HasSubstr("range is invalid"));
  EXPECT_EQ(r.message.find('\n'), std::string::npos);
  EXPECT_TRUE(fs::exists(r.script));
  EXPECT_FALSE(fs::exists(r.png));
  EXPECT_FALSE(fs::exists(r.svg));
}

TEST_F(GnuplotTest, QuotesInTitlesDoNotBreakTheScript) {
  TempDir tmp;
  const fs::path data = tmp.path() / "f.csv";
  WriteCsv(data, DampingTable(false));
  PlotSpec spec = DampingSpec();
  spec.title = "Blade's lag mode, \"soft\" in-plane";
  spec.series[0].title = "x_I = -0.05 (it's ahead)";
  const PlotResult r = WritePlot(data, spec);
  ASSERT_EQ(r.status, PlotStatus::kOk) << r.message;
  EXPECT_THAT(ReadFile(r.svg), HasSubstr("<text>Blade's lag mode, \"soft\" in-plane</text>"));
}

}  // namespace
}  // namespace rotoraero
