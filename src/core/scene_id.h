// The id of a scene or case (its top-level `id` key, `case new --id`): a name, not a path. The
// commands write their outputs under out/<id>/, so an id is one folder name: 1 to 100 letters,
// digits, '-', '_' and '.', and not "." or "..". Anything else ("../x", "/abs", "a/b", a space, a
// newline) is an InputError naming where it came from, the value and this rule.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sideswipe::core {

/// Longest id [characters].
inline constexpr std::size_t kMaxIdLength = 100;

/// Whether `id` is a valid scene id (see above).
bool IsValidSceneId(std::string_view id);

/// Throws InputError at `where` ("file: id", "--id") when `id` is not a valid scene id.
void RequireSceneId(const std::string& where, const std::string& id);

}  // namespace sideswipe::core
