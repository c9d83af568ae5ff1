// The case schema (io/case_schema.h): each row binds its own Case member, the ranges
// read as the messages say them, and docs/case-file.md carries the generated key
// reference (ROTORAERO_UPDATE_CASE_DOC=1 rewrites it: scripts/update-case-doc.sh).
#include "io/case_schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "core/error.h"
#include "io/case_reader.h"

namespace rotoraero {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kDocPath = std::string(ROTORAERO_SOURCE_DIR) + "/docs/case-file.md";

std::string ReadDoc() {
  std::ifstream in(kDocPath, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Same(const std::optional<CaseValue>& a, const std::optional<CaseValue>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  if (a->index() != b->index()) return false;
  return std::visit(
      [&](const auto& x) {
        const auto& y = std::get<std::decay_t<decltype(x)>>(*b);
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, Distribution>)
          return x.x() == y.x() && x.f() == y.f();
        else
          return x == y;
      },
      *a);
}

// A value of the key's type that differs from its default.
CaseValue OtherValue(const CaseKey& k) {
  switch (k.member.type) {
    case KeyType::kString:
      return std::string("other");
    case KeyType::kEnum: {
      const std::string current = std::get<std::string>(*k.member.get(Case{}));
      for (const std::string& c : k.member.choices)
        if (c != current) return c;
      return current;
    }
    case KeyType::kBoolean:
      return !std::get<bool>(*k.member.get(Case{}));
    case KeyType::kInteger:
      return 7;
    case KeyType::kNumber:
      return 0.0123;
    case KeyType::kDistribution:
      return Distribution({0.0, 1.0}, {0.0123, 0.0321});
    case KeyType::kNumberArray:
      return std::vector<double>{0.0, 0.5, 1.0};
  }
  return 0;
}

TEST(CaseSchemaTest, EachKeySetsItsOwnMember) {
  const Case defaults;
  for (const CaseKey& k : CaseKeys()) {
    SCOPED_TRACE(k.key);
    if (k.member.type == KeyType::kEnum && k.member.choices.size() == 1) {
      // One choice: nothing else to set; it must be the default.
      EXPECT_TRUE(Same(k.member.get(defaults), CaseValue(k.member.choices.front())));
      continue;
    }
    Case c;
    const CaseValue v = OtherValue(k);
    ASSERT_FALSE(Same(k.member.get(c), v));
    k.member.set(c, v);
    EXPECT_TRUE(Same(k.member.get(c), v));
    for (const CaseKey& other : CaseKeys()) {
      if (&other == &k) continue;
      EXPECT_TRUE(Same(other.member.get(c), other.member.get(defaults))) << other.key;
    }
  }
}

TEST(CaseSchemaTest, KeysAreUniqueAndSectionsFollowTheStructs) {
  std::vector<std::string> keys;
  for (const CaseKey& k : CaseKeys()) {
    EXPECT_EQ(FindCaseKey(k.key), &k) << k.key;
    EXPECT_FALSE(k.doc.empty()) << k.key;
    keys.push_back(k.key);
  }
  EXPECT_EQ(keys.size(), 64u);
  EXPECT_THAT(CaseSections(),
              ElementsAre("case", "model", "blade", "blade.targets", "rotor", "flight", "aero",
                          "solution", "trim", "controls", "inflow"));
  EXPECT_EQ(FindCaseKey("blade"), nullptr);
  EXPECT_TRUE(IsCaseSection("blade.targets"));
}

TEST(CaseSchemaTest, RangesReadAsTheMessagesSayThem) {
  EXPECT_EQ(Closed(-0.5, 0.5).Text(), "in [-0.5, 0.5]");
  EXPECT_EQ(LeftOpen(0, 100).Text(), "in (0, 100]");
  EXPECT_EQ(RightOpen(0, 0.5).Interval(), "[0, 0.5)");
  EXPECT_EQ(AtLeast(1).Text(), ">= 1");
  EXPECT_EQ(Above(0).Text(), "> 0");
  const Range samples = OrValue(0, Closed(8, 4096));
  EXPECT_EQ(samples.Text(), "0 or in [8, 4096]");
  EXPECT_EQ(samples.Interval(), "0 or [8, 4096]");
  EXPECT_TRUE(samples.Contains(0));
  EXPECT_FALSE(samples.Contains(7));
  EXPECT_FALSE(Closed(0, 1).Contains(std::nan("")));

  const CaseKey* mu = FindCaseKey("flight.mu");
  ASSERT_NE(mu, nullptr);
  Case c;
  EXPECT_EQ(mu->RangeFor(c)->hi, 1.0);
  c.trim.type = TrimType::kFixed;
  EXPECT_EQ(mu->RangeFor(c)->hi, 3.0);
}

TEST(CaseSchemaTest, KeyReferenceShowsTheStructDefaults) {
  std::ostringstream out;
  WriteCaseKeyReference(out, "solution");
  const std::string table = out.str();
  EXPECT_THAT(table, HasSubstr("| `tolerance` |"));
  EXPECT_THAT(table, HasSubstr("| " + FormatDouble(SolutionOptions{}.tolerance) + " |"));
  EXPECT_THAT(table, HasSubstr("| `samples` | "));
  EXPECT_THAT(table, HasSubstr("| integer | - | 64 | 0 or [8, 4096] |"));
  EXPECT_THAT(table, HasSubstr("`\"coupled\"`, `\"uncoupled\"`"));
  std::ostringstream controls;
  WriteCaseKeyReference(controls, "controls");
  EXPECT_THAT(controls.str(),
              HasSubstr("| number, optional | deg | none | [-45, 45]; required by"));
}

TEST(CaseSchemaTest, UpdateRefusesAMissingOrUnknownSection) {
  EXPECT_THROW(UpdateCaseKeyReference("no blocks"), std::runtime_error);
  std::string doc;
  for (const std::string& s : CaseSections())
    if (s != "blade") doc += "<!-- keys:begin " + s + " -->\n<!-- keys:end -->\n";
  EXPECT_THROW(UpdateCaseKeyReference(doc), std::runtime_error);  // [blade] has no block
  EXPECT_NO_THROW(UpdateCaseKeyReference(doc + "<!-- keys:begin blade -->\n<!-- keys:end -->\n"));
  EXPECT_THROW(UpdateCaseKeyReference(doc + "<!-- keys:begin rotors -->\n<!-- keys:end -->\n"),
               std::runtime_error);
}

TEST(CaseSchemaTest, DocKeyReferenceIsTheTable) {
  const std::string doc = ReadDoc();
  ASSERT_FALSE(doc.empty()) << kDocPath;
  const std::string updated = UpdateCaseKeyReference(doc);
  if (std::getenv("ROTORAERO_UPDATE_CASE_DOC")) {
    std::ofstream(kDocPath, std::ios::binary) << updated;
    std::cout << "rewrote " << kDocPath << "\n";
    return;
  }
  EXPECT_TRUE(doc == updated) << "docs/case-file.md's key reference differs from the case schema "
                                 "(src/io/case_schema.cc): run scripts/update-case-doc.sh";
}

TEST(CaseSchemaTest, DocExampleSetsEveryKeyButTheControls) {
  const std::string doc = ReadDoc();
  const size_t begin = doc.find("```toml\n");
  ASSERT_NE(begin, std::string::npos);
  const size_t end = doc.find("```", begin + 8);
  const toml::table example = toml::parse(doc.substr(begin + 8, end - begin - 8));
  for (const CaseKey& k : CaseKeys()) {
    if (k.key.rfind("controls.", 0) == 0) continue;
    EXPECT_TRUE(toml::at_path(example, k.key)) << k.key << " is not in the complete example";
  }
}

// The value as an override writes it (strings and enums unquoted).
std::string OverrideText(const CaseValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::string>)
          return x;
        else if constexpr (std::is_same_v<T, bool>)
          return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double>)
          return FormatDouble(x);
        else if constexpr (std::is_same_v<T, Distribution>)
          return "{x = " + KeyNumberList(x.x()) + ", value = " + KeyNumberList(x.f()) + "}";
        else
          return KeyNumberList(x);
      },
      v);
}

TEST(CaseSchemaTest, EveryKeyCanBeOverridden) {
  // Through --set, each key reaches its member, or its own validation refuses the value.
  const std::string targets = "[blade.targets]\nflap1 = 1.125\nlag1 = 1.42\ntorsion1 = 3.17\n";
  int set = 0;
  for (const CaseKey& k : CaseKeys()) {
    SCOPED_TRACE(k.key);
    const CaseValue v = OtherValue(k);
    try {
      const Case c = ParseCase(targets, "x.toml", {k.key + "=" + OverrideText(v)});
      EXPECT_TRUE(Same(k.member.get(c), v));
      ++set;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "--set");
      EXPECT_EQ(e.key(), k.key);
      EXPECT_THAT(e.message(), ::testing::Not(HasSubstr("unknown key")));
    }
  }
  EXPECT_GE(set, 45);
}

}  // namespace
}  // namespace rotoraero
