// The status a data file gives each value in the comment after it (docs/case.md "Status of each
// value"): `mass_kg = 1270.0  # spec: curb weight 2,800 lb (maker's sheet)`. The first word of
// the comment is the status (paper, spec, measured, estimate, assumed), the rest its source or
// rule. The case report lists every input with its status; a value without one is "assumed".
#pragma once

#include <string>
#include <vector>

namespace sideswipe::core {

/// One `key = value  # status: note` line of a TOML data file.
struct ValueStatus {
  std::string key;     ///< "section.key" ("key" at the top level), as written.
  std::string value;   ///< The value's text, as written.
  std::string status;  ///< The comment's first word, lower case ("" without a comment).
  std::string note;    ///< The rest of the comment.
};

/// Every single-line `key = value` of the TOML file `path`, in file order. Throws InputError
/// when the file cannot be read.
std::vector<ValueStatus> ReadValueStatuses(const std::string& path);

/// The report's three classes: "measured" (paper, spec, measured), "estimate" (estimate) and
/// "assumed" (assumed, anything else, or no status).
std::string StatusClass(const std::string& status);

}  // namespace sideswipe::core
