// Scene ids (see scene_id.h).
#include "core/scene_id.h"

#include <algorithm>

#include "core/errors.h"
#include "core/quoted_string.h"

namespace sideswipe::core {

bool IsValidSceneId(std::string_view id) {
  if (id.empty() || id.size() > kMaxIdLength || id == "." || id == "..") return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.';
  });
}

void RequireSceneId(const std::string& where, const std::string& id) {
  if (IsValidSceneId(id)) return;
  throw InputError(where, QuotedString(id),
                   "a name of 1 to " + std::to_string(kMaxIdLength) +
                       " letters, digits, '-', '_' and '.', not \".\" or \"..\" (the id names "
                       "the output folder out/<id>: a name, not a path)");
}

}  // namespace sideswipe::core
