// Validation of a Case (docs/case-file.md): every key against its range in the case
// schema (io/case_schema.h), and the rules between keys.
#pragma once

#include <functional>
#include <string>

#include "analysis/case.h"

namespace rotoraero {

// Where an error at a dotted key is reported: "file:line", "--set" or a file name.
using KeyLocator = std::function<std::string(const std::string& key)>;

// Checks ranges and consistency of a Case; throws InputError at where(key). It cannot
// tell a stiffness left at its default from one given as 0, so the "given or targeted"
// rule of the case file is checked by the reader only (io/case_reader.h).
void ValidateCase(const Case& c, const KeyLocator& where);

// As above, every error reported at c.source.
void ValidateCase(const Case& c);

}  // namespace rotoraero
