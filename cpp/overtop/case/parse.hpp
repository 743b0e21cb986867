// The one case-file parser and validator.
//
// TOML text (or a toml::table built by the Python binding from a dict) becomes a `Case`. Every
// problem is a CaseError with the full dotted key path (`numerics.cfl`, `wall[2].points[3]`,
// `fluid.region[0].level`) and the reason: unknown keys, wrong types, missing required keys,
// values out of range, NaN/inf, and impossible scenes (fluid outside the domain, a polyline that
// crosses itself, a solitary wave above the limiting height, ...). Nothing is silently ignored.
// Bounds, choices and defaults come from the parameter registry (case/parameters.hpp).
// The schema is documented in docs/case_reference.md.
#pragma once

#include <toml++/toml.h>

#include <string>

#include "overtop/case/case.hpp"

namespace overtop {

/// Parses and validates TOML text. A TOML syntax error is CaseError("<toml>", "line L col C: ...").
/// `origin` names the text in syntax errors (a file name).
Case parse_case_text(const std::string& toml_text, const std::string& origin = "<string>");

/// Reads and parses a case file; a file that cannot be read is CaseError("<file>", ...).
Case parse_case_file(const std::string& path);

/// Validates an already parsed table (the Python binding converts a dict to one);
/// `source_text` is stored as Case::source_text.
Case parse_case_table(const toml::table& t, const std::string& source_text);

}  // namespace overtop
