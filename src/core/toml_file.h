// The one way src/core reads a TOML file (scenes, their [uncertainty] defaults, the evidence): a
// missing file and a syntax error become InputError naming the file, line and column. Private to
// sideswipe_core, which alone links toml++ (docs/architecture.md).
#pragma once

#include <toml++/toml.h>

#include <string>

namespace sideswipe::core {

/// Parses `path`. Throws InputError when it is not a regular file or not valid TOML.
toml::table ParseTomlFile(const std::string& path);

}  // namespace sideswipe::core
