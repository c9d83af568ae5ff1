// Reading TOML case files into a Case (format: docs/case-file.md): the keys of the case
// schema (io/case_schema.h), the overrides of io/case_overrides.h, the validation of
// io/case_validation.h.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/case.h"

namespace rotoraero {

// A check of a validated case beyond its ranges, by a later layer (e.g. that its
// frequency targets can be reached, study/case_check.h): it throws InputError with an
// empty `where` and the dotted key to blame, and LoadCase reports it at that key's file
// and line (or --set), as its own errors.
using CaseCheck = std::function<void(const Case&)>;

// Reads the TOML case file at `path`, applies `overrides` ("section.key=value", the
// value in TOML syntax; enum and string values may be unquoted), validates the result
// and runs `check` if given. Throws InputError ("file:line" or "--set", dotted key,
// message) on any problem. A name taken from the file's stem has its invalid UTF-8 and
// control characters replaced by '?'; a name given in [case] must have none.
Case LoadCase(const std::string& path, const std::vector<std::string>& overrides = {},
              const CaseCheck& check = nullptr);

// As LoadCase, from text; `source_name` names the text in messages and gives the
// default case name (its stem).
Case ParseCase(std::string_view toml_text, const std::string& source_name,
               const std::vector<std::string>& overrides = {}, const CaseCheck& check = nullptr);

}  // namespace rotoraero
