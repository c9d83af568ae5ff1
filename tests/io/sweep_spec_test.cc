#include "io/sweep_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/case_reader.h"
#include "support/test_support.h"

namespace rotoraero {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing_support::MessageOf;

std::string MuError(const std::string& text) {
  return MessageOf<InputError>([&] { ParseSweepValues("--mu", text); });
}

TEST(SweepValuesTest, RangeIncludesStopAndHitsDecimalsExactly) {
  const std::vector<double> v = ParseSweepValues("--mu", "0:0.5:0.05");
  ASSERT_EQ(v.size(), 11u);
  // Exact equality: each value is the double nearest the decimal, not i * 0.05.
  const std::vector<double> expected = {0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5};
  EXPECT_EQ(v, expected);
  EXPECT_THAT(ParseSweepValues("--mu", "0:0.3:0.1"), ElementsAre(0, 0.1, 0.2, 0.3));
  EXPECT_NE(3 * 0.1, 0.3);  // what the snapping avoids
}

TEST(SweepValuesTest, RangeForms) {
  EXPECT_THAT(ParseSweepValues("--mu", "0:0.5:0.2"), ElementsAre(0, 0.2, 0.4));
  EXPECT_THAT(ParseSweepValues("--mu", "0.3:0.3:0.1"), ElementsAre(0.3));
  EXPECT_THAT(ParseSweepValues("--mu", " 0 : 0.2 : 0.1 "), ElementsAre(0, 0.1, 0.2));
  EXPECT_THAT(ParseSweepValues("--x", "1e-3:3e-3:1e-3"), ElementsAre(0.001, 0.002, 0.003));
  EXPECT_THAT(ParseSweepValues("--x", "1:3:1"), ElementsAre(1, 2, 3));
  EXPECT_THAT(ParseSweepValues("--x", "0.05:0.3:0.1"), ElementsAre(0.05, 0.15, 0.25));
  const std::vector<double> v = ParseSweepValues("--x", "-0.05:0.05:0.05");
  ASSERT_THAT(v, ElementsAre(-0.05, 0, 0.05));
  EXPECT_EQ(FormatOverrideValue(v[1]), "0");  // not "-0" or "6.9e-18"
}

TEST(SweepValuesTest, RangeOfAtMostTenThousandValues) {
  EXPECT_EQ(ParseSweepValues("--mu", "0:9999:1").size(), 10000u);
  EXPECT_EQ(ParseSweepValues("--mu", "0:0.9999:0.0001").size(), 10000u);
  EXPECT_THAT(MuError("0:10000:1"), HasSubstr("more than 10000 values"));
  EXPECT_THAT(MuError("0:1:1e-300"), HasSubstr("more than 10000 values"));
}

TEST(SweepValuesTest, ListsAndSingleValues) {
  EXPECT_THAT(ParseSweepValues("--mu", "0,0.1,0.3"), ElementsAre(0, 0.1, 0.3));
  EXPECT_THAT(ParseSweepValues("--mu", "0.3, 0, +0.1"), ElementsAre(0.3, 0, 0.1));
  EXPECT_THAT(ParseSweepValues("--mu", "0.35"), ElementsAre(0.35));
  EXPECT_THAT(ParseSweepValues("--x", "-1e-2"), ElementsAre(-0.01));
  EXPECT_EQ(FormatOverrideValue(ParseSweepValues("--x", "-0")[0]), "0");
}

TEST(SweepValuesTest, ErrorsNameTheOptionAndWhatIsWrong) {
  EXPECT_EQ(MuError("0:0.5"), "--mu '0:0.5': expected start:stop:step or a comma-separated list");
  EXPECT_EQ(MuError("0:0.5:0.1:1"),
            "--mu '0:0.5:0.1:1': expected start:stop:step or a comma-separated list");
  EXPECT_EQ(MuError("0:1:0.1,0.2"),
            "--mu '0:1:0.1,0.2': expected start:stop:step or a comma-separated list");
  EXPECT_EQ(MuError("0:0.5:0"), "--mu '0:0.5:0': step must be > 0, got 0");
  EXPECT_EQ(MuError("0:0.5:-0.1"), "--mu '0:0.5:-0.1': step must be > 0, got -0.1");
  EXPECT_EQ(MuError("0.5:0:0.1"), "--mu '0.5:0:0.1': stop 0 is less than start 0.5");
  EXPECT_EQ(MuError("0:x:0.1"), "--mu '0:x:0.1': 'x' is not a number");
  EXPECT_EQ(MuError("0.1.2"), "--mu '0.1.2': '0.1.2' is not a number");
  EXPECT_EQ(MuError("0.3abc"), "--mu '0.3abc': '0.3abc' is not a number");
  EXPECT_EQ(MuError("+-0.3"), "--mu '+-0.3': '+-0.3' is not a number");
  EXPECT_EQ(MuError("0x10"), "--mu '0x10': '0x10' is not a number");
  EXPECT_THAT(MuError(""), HasSubstr("--mu '': expected a value"));
  EXPECT_EQ(MuError("0,,1"), "--mu '0,,1': empty value in the list");
  EXPECT_EQ(MuError("0,1,"), "--mu '0,1,': empty value in the list");
  EXPECT_EQ(MuError("0,0.1,0.10"), "--mu '0,0.1,0.10': value 0.1 is given twice");
  EXPECT_EQ(MuError("inf"), "--mu 'inf': values must be finite, got 'inf'");
  EXPECT_EQ(MuError("0:nan:0.1"), "--mu '0:nan:0.1': values must be finite, got 'nan'");
}

TEST(FormatOverrideValueTest, ShortestRoundTrip) {
  EXPECT_EQ(FormatOverrideValue(0.3), "0.3");
  EXPECT_EQ(FormatOverrideValue(-0.05), "-0.05");
  EXPECT_EQ(FormatOverrideValue(2.0), "2");
  EXPECT_EQ(FormatOverrideValue(1e-8), "1e-08");
  EXPECT_EQ(FormatOverrideValue(0.1 + 0.2), "0.30000000000000004");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-30, 30);
  for (int i = 0; i < 2000; ++i) {
    const double v = std::pow(10.0, exponent(rng)) * (i % 2 ? -1 : 1);
    const std::string text = FormatOverrideValue(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    EXPECT_LE(text.size(), 24u) << text;
  }
}

TEST(VaryOptionTest, KeyAndValues) {
  const SweepAxis a = ParseVaryOption("blade.x_I=-0.05,0,0.05");
  EXPECT_EQ(a.key, "blade.x_I");
  EXPECT_THAT(a.values, ElementsAre(-0.05, 0, 0.05));
  const SweepAxis b = ParseVaryOption("blade.targets.lag1=0.6:0.8:0.1");
  EXPECT_EQ(b.key, "blade.targets.lag1");
  EXPECT_THAT(b.values, ElementsAre(0.6, 0.7, 0.8));
}

TEST(VaryOptionTest, Errors) {
  auto vary_error = [](const std::string& text) {
    return MessageOf<InputError>([&] { ParseVaryOption(text); });
  };
  EXPECT_EQ(vary_error("blade.x_I"),
            "--vary 'blade.x_I': expected key=values, e.g. blade.x_I=-0.05,0,0.05");
  EXPECT_EQ(vary_error("x_I=0,1"),
            "--vary 'x_I=0,1': 'x_I' is not a dotted case key such as blade.x_I");
  EXPECT_THAT(vary_error("=0,1"), HasSubstr("'' is not a dotted case key"));
  EXPECT_THAT(vary_error("blade x_I=0"), HasSubstr("is not a dotted case key"));
  EXPECT_EQ(vary_error("blade.x_I=0:0.1"),
            "--vary 'blade.x_I=0:0.1': expected start:stop:step or a comma-separated list");
  EXPECT_THAT(vary_error("blade.x_I="), HasSubstr("--vary 'blade.x_I=': expected a value"));
  EXPECT_EQ(vary_error("solution.basis=coupled,uncoupled"),
            "--vary 'solution.basis=coupled,uncoupled': 'coupled' is not a number");
  EXPECT_EQ(vary_error("flight.mu=0,0.1"),
            "--vary 'flight.mu=0,0.1': use --mu to vary the advance ratio");
}

TEST(SweepSpecTest, CartesianProductWithMuInnermost) {
  const SweepSpec spec =
      ParseSweepSpec("0:0.2:0.1", {"blade.x_I=-0.05,0.05", "blade.targets.lag1=0.7,1.4"});
  ASSERT_EQ(spec.NumPoints(), 12u);
  const std::vector<SweepPoint> points = spec.Points();
  ASSERT_EQ(points.size(), 12u);
  std::vector<std::string> labels;
  for (const SweepPoint& p : points) labels.push_back(p.Label());
  EXPECT_THAT(labels, ElementsAre("mu=0 x_I=-0.05 lag1=0.7", "mu=0.1 x_I=-0.05 lag1=0.7",
                                  "mu=0.2 x_I=-0.05 lag1=0.7", "mu=0 x_I=-0.05 lag1=1.4",
                                  "mu=0.1 x_I=-0.05 lag1=1.4", "mu=0.2 x_I=-0.05 lag1=1.4",
                                  "mu=0 x_I=0.05 lag1=0.7", "mu=0.1 x_I=0.05 lag1=0.7",
                                  "mu=0.2 x_I=0.05 lag1=0.7", "mu=0 x_I=0.05 lag1=1.4",
                                  "mu=0.1 x_I=0.05 lag1=1.4", "mu=0.2 x_I=0.05 lag1=1.4"));
  const SweepPoint& p = points[10];
  EXPECT_EQ(p.index, 10);
  ASSERT_TRUE(p.mu.has_value());
  EXPECT_EQ(p.mu->key, "flight.mu");
  EXPECT_EQ(p.mu->value, 0.1);
  EXPECT_EQ(p.mu->index, 1);
  ASSERT_EQ(p.values.size(), 2u);
  EXPECT_EQ(p.values[0].key, "blade.x_I");
  EXPECT_EQ(p.values[0].text, "0.05");
  EXPECT_EQ(p.values[0].value, 0.05);
  EXPECT_EQ(p.values[0].index, 1);
  EXPECT_EQ(p.values[1].value, 1.4);
  EXPECT_THAT(p.Overrides(),
              ElementsAre("flight.mu=0.1", "blade.x_I=0.05", "blade.targets.lag1=1.4"));
}

TEST(SweepSpecTest, WithoutMuOrVary) {
  const SweepSpec only_vary = ParseSweepSpec(std::nullopt, {"blade.x_I=0,0.05"});
  const auto points = only_vary.Points();
  ASSERT_EQ(points.size(), 2u);
  EXPECT_FALSE(points[1].mu.has_value());
  EXPECT_THAT(points[1].Overrides(), ElementsAre("blade.x_I=0.05"));
  EXPECT_EQ(points[1].Label(), "x_I=0.05");

  const SweepSpec nothing = ParseSweepSpec(std::nullopt, {});
  ASSERT_EQ(nothing.NumPoints(), 1u);
  EXPECT_TRUE(nothing.Points()[0].Overrides().empty());
}

TEST(SweepSpecTest, Errors) {
  EXPECT_EQ(MessageOf<InputError>([] { ParseSweepSpec("0:0.5", {}); }),
            "--mu '0:0.5': expected start:stop:step or a comma-separated list");
  EXPECT_EQ(MessageOf<InputError>([] {
              ParseSweepSpec(std::nullopt, {"blade.x_I=0,1", "blade.x_I=2"});
            }),
            "--vary 'blade.x_I=2': blade.x_I is already varied");
  EXPECT_EQ(MessageOf<InputError>([] {
              ParseSweepSpec("0:0.99:0.01", {"blade.x_I=0:0.99:0.01", "a.b=1,2"});
            }),
            "--vary 'a.b=1,2': the sweep would have 20000 points, more than 10000");
  EXPECT_EQ(ParseSweepSpec("0:0.99:0.01", {"blade.x_I=0:0.99:0.01"}).NumPoints(), 10000u);
}

// The overrides of a point are read by the case layer as the values swept.
TEST(SweepSpecTest, OverridesAreAcceptedByTheCaseFile) {
  const SweepSpec spec =
      ParseSweepSpec("0:0.3:0.1", {"blade.x_I=-0.05", "solution.tolerance=1e-8,1e-10"});
  const std::string path = std::string(ROTORAERO_SOURCE_DIR) + "/cases/stiff-inplane.toml";
  for (const SweepPoint& p : spec.Points()) {
    const Case c = LoadCase(path, p.Overrides());
    EXPECT_EQ(c.flight.mu, p.mu->value) << p.Label();
    EXPECT_EQ(c.blade.x_I(0.5), -0.05) << p.Label();
    EXPECT_EQ(c.solution.tolerance, p.values[1].value) << p.Label();
  }
}

}  // namespace
}  // namespace rotoraero
