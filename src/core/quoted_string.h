// A string in double quotes with its quotes, backslashes and control characters escaped (\uXXXX):
// the spelling JSON strings and TOML basic strings share, for the writers of study provenance and
// the Python module's --set texts.
#pragma once

#include <string>

namespace sideswipe::core {

/// `text` as a quoted, escaped JSON (and TOML basic) string.
std::string QuotedString(const std::string& text);

}  // namespace sideswipe::core
