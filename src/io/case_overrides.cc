#include "io/case_overrides.h"

#include <fmt/format.h>

#include <utility>

#include "core/error.h"
#include "io/case_schema.h"

namespace rotoraero {
namespace {

std::string Trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return "";
  size_t e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

// A TOML basic string holding `s`.
std::string Quote(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') {
      q += '\\';
      q += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
      q += fmt::format("\\u{:04X}", static_cast<unsigned char>(ch));
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

}  // namespace

bool IsUtf8(std::string_view s) {
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int n = 0;
    unsigned lo = 0x80, hi = 0xBF;
    if (c < 0x80)
      n = 0;
    else if (c >= 0xC2 && c <= 0xDF)
      n = 1;
    else if (c == 0xE0)
      n = 2, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEF)
      n = 2, hi = c == 0xED ? 0x9F : 0xBF;
    else if (c == 0xF0)
      n = 3, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3)
      n = 3;
    else if (c == 0xF4)
      n = 3, hi = 0x8F;
    else
      return false;
    if (n > 0 && i + n >= s.size()) return false;  // truncated sequence
    for (int k = 1; k <= n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if (d < (k == 1 ? lo : 0x80) || d > (k == 1 ? hi : 0xBF)) return false;
    }
    i += n + 1;
  }
  return true;
}

std::string NodeWhere(const toml::node& n, const std::string& source) {
  const toml::source_region& r = n.source();
  if (r.path && *r.path == kOverrideSource) return kOverrideSource;
  if (r.begin.line == 0) return source;
  return source + ":" + std::to_string(r.begin.line);
}

std::string DescribeNode(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "string \"" + n.as_string()->get() + "\"";
    case toml::node_type::integer:
      return "integer " + std::to_string(n.as_integer()->get());
    case toml::node_type::floating_point:
      return "float " + FormatDouble(n.as_floating_point()->get());
    case toml::node_type::boolean:
      return std::string("boolean ") + (n.as_boolean()->get() ? "true" : "false");
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}

void ApplyOverride(toml::table& root, const std::string& text, const std::string& source) {
  size_t eq = text.find('=');
  std::string key = eq == std::string::npos ? "" : Trim(text.substr(0, eq));
  std::string value = eq == std::string::npos ? "" : Trim(text.substr(eq + 1));
  if (key.empty() || value.empty()) {
    throw InputError(kOverrideSource, key,
                     "malformed override '" + text + "': expected section.key=value");
  }
  if (IsCaseSection(key)) {
    throw InputError(kOverrideSource, key,
                     "override '" + text + "': [" + key +
                         "] is a section; set its keys one at a time (" + key + ".<key>=...)");
  }
  const CaseKey* k = FindCaseKey(key);
  if (!k) {
    throw InputError(kOverrideSource, key, "override '" + text + "': " + UnknownKeyMessage(key));
  }
  if (!IsUtf8(value)) throw InputError(kOverrideSource, key, "the value is not valid UTF-8");
  toml::table doc;
  try {
    // A TOML string starts with a quote: any other value of a string key is quoted as it
    // is, without the parse that would fail (an exception per sweep point).
    const bool bare = k->is_string() && value[0] != '"' && value[0] != '\'';
    doc = toml::parse("v = " + (bare ? Quote(value) : value), std::string_view(kOverrideSource));
    if (k->is_string() && !doc["v"].is_string()) {
      doc = toml::parse("v = " + Quote(value), std::string_view(kOverrideSource));
    }
  } catch (const toml::parse_error& e) {
    if (!k->is_string()) {
      throw InputError(kOverrideSource, key,
                       "override '" + text +
                           "': cannot parse the value as TOML: " + std::string(e.description()));
    }
    doc = toml::parse("v = " + Quote(value), std::string_view(kOverrideSource));
  }
  if (doc.size() != 1) {
    throw InputError(kOverrideSource, key,
                     "malformed override '" + text + "': the value must be a single TOML value");
  }
  toml::table* t = &root;
  std::string path;
  for (size_t begin = 0, dot; (dot = key.find('.', begin)) != std::string::npos; begin = dot + 1) {
    std::string part = key.substr(begin, dot - begin);
    path += (path.empty() ? "" : ".") + part;
    toml::node* sub = t->get(part);
    if (!sub) sub = t->insert(part, toml::table{}).first->second.as_table();
    if (!sub->is_table())
      throw InputError(NodeWhere(*sub, source), path,
                       "expected a table [" + path + "], got " + DescribeNode(*sub));
    t = sub->as_table();
  }
  std::string leaf = key.substr(key.rfind('.') + 1);
  doc.get("v")->visit([&](auto&& n) { t->insert_or_assign(leaf, std::move(n)); });
}

}  // namespace rotoraero
