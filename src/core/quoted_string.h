// A string in double quotes with its quotes, backslashes and control characters escaped: the
// spelling JSON strings and TOML basic strings share (\b \t \n \f \r, else \uXXXX), for the writers
// of study provenance, of generated TOML files (`vehicle new`, `case new`, the diagnosis's final
// scene) and the Python module's --set texts. Text that goes into a TOML comment keeps its quotes
// but has its control characters escaped the same way, so a newline cannot end the comment.
// TOML and JSON hold UTF-8 only: a writer checks its free text with IsValidUtf8 first.
#pragma once

#include <string>
#include <string_view>

namespace sideswipe::core {

/// `text` as a quoted, escaped JSON (and TOML basic) string.
std::string QuotedString(const std::string& text);

/// `text` with its control characters (U+0000-U+001F, U+007F) escaped as in QuotedString and
/// nothing else changed: safe to write after `#` on one line of a TOML file.
std::string CommentText(const std::string& text);

/// Whether `text` is well-formed UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
bool IsValidUtf8(std::string_view text);

}  // namespace sideswipe::core
