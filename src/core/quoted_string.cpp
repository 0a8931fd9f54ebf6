// Quoted, escaped strings (see quoted_string.h).
#include "core/quoted_string.h"

#include <cstdio>

namespace sideswipe::core {
namespace {

/// Appends `c` to `out`, escaping a control character, and a quote or backslash when `quotes`.
void AppendEscaped(std::string& out, char c, bool quotes) {
  const auto byte = static_cast<unsigned char>(c);
  switch (c) {
    case '\b':
      out += "\\b";
      return;
    case '\t':
      out += "\\t";
      return;
    case '\n':
      out += "\\n";
      return;
    case '\f':
      out += "\\f";
      return;
    case '\r':
      out += "\\r";
      return;
    default:
      break;
  }
  if (byte < 0x20 || byte == 0x7f) {
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\u%04x", byte);
    out += escaped;
  } else if (quotes && (c == '"' || c == '\\')) {
    out += '\\';
    out += c;
  } else {
    out += c;
  }
}

}  // namespace

std::string QuotedString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) AppendEscaped(out, c, true);
  return out + "\"";
}

std::string CommentText(const std::string& text) {
  std::string out;
  for (const char c : text) AppendEscaped(out, c, false);
  return out;
}

bool IsValidUtf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    int extra = 0;
    char32_t code = 0;
    if (lead < 0x80) {
      ++i;
      continue;
    } else if (lead >= 0xc2 && lead <= 0xdf) {
      extra = 1;
      code = lead & 0x1f;
    } else if (lead >= 0xe0 && lead <= 0xef) {
      extra = 2;
      code = lead & 0x0f;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
      extra = 3;
      code = lead & 0x07;
    } else {
      return false;
    }
    if (i + static_cast<std::size_t>(extra) >= text.size()) return false;  // cut short
    for (int k = 1; k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((next & 0xc0) != 0x80) return false;
      code = (code << 6) | (next & 0x3f);
    }
    const char32_t smallest = extra == 1 ? 0x80 : extra == 2 ? 0x800 : 0x10000;
    if (code < smallest || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return false;
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

}  // namespace sideswipe::core
