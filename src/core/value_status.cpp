// Status comments of a data file (see value_status.h).
#include "core/value_status.h"

#include <cctype>
#include <fstream>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

/// Position of the '#' that starts the comment, outside quoted strings; npos when none.
std::size_t CommentStart(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == '\\' && quote == '"') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return i;
    }
  }
  return std::string::npos;
}

}  // namespace

std::vector<ValueStatus> ReadValueStatuses(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  std::vector<ValueStatus> out;
  std::string section;
  std::string line;
  while (std::getline(in, line)) {
    const std::string text = Trim(line);
    if (text.empty() || text[0] == '#') continue;
    if (text[0] == '[') {
      const auto close = text.find(']');
      section = close == std::string::npos ? "" : Trim(text.substr(1, close - 1));
      continue;
    }
    const std::size_t hash = CommentStart(text);
    const std::string body = Trim(text.substr(0, hash));
    const auto eq = body.find('=');
    if (eq == std::string::npos) continue;
    ValueStatus v;
    const std::string key = Trim(body.substr(0, eq));
    v.key = section.empty() ? key : section + "." + key;
    v.value = Trim(body.substr(eq + 1));
    if (hash != std::string::npos) {
      const std::string comment = Trim(text.substr(hash + 1));
      std::size_t end = 0;
      while (end < comment.size() && std::isalpha(static_cast<unsigned char>(comment[end]))) {
        ++end;
      }
      for (std::size_t i = 0; i < end; ++i) {
        v.status += static_cast<char>(std::tolower(static_cast<unsigned char>(comment[i])));
      }
      std::string rest = comment.substr(end);
      if (!rest.empty() && rest[0] == ':') rest = rest.substr(1);
      v.note = Trim(rest);
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::string StatusClass(const std::string& status) {
  if (status == "paper" || status == "spec" || status == "measured") return "measured";
  if (status == "estimate") return "estimate";
  return "assumed";
}

}  // namespace sideswipe::core
