// Command-line overrides of a case file, "section.key=value" (docs/case-file.md,
// "Overrides"), applied to the parsed TOML before it is read into a Case.
#pragma once

#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace rotoraero {

// The source name of override values: errors in them are reported at "--set".
inline constexpr const char* kOverrideSource = "--set";

// Where a node of the case file `source` (or of an override) is: "file:line", "--set",
// or `source` for a node without a position.
std::string NodeWhere(const toml::node& n, const std::string& source);

// Valid UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF): what a
// text value of a case file or an override must be.
bool IsUtf8(std::string_view s);

// A node for messages: "integer 3", "string \"x\"", "an array", ...
std::string DescribeNode(const toml::node& n);

// Sets the leaf key of `text` = "section.key=value" in `root` (the file `source`),
// creating missing tables; the value is TOML, or the plain text of a string or enum key.
// Throws InputError at "--set" naming the override for a malformed one, an unknown key
// (with the suggestion of io/case_schema.h) or a value that is not TOML.
void ApplyOverride(toml::table& root, const std::string& text, const std::string& source);

}  // namespace rotoraero
