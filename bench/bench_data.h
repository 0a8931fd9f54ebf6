// Locating the staged tests for the benchmarks: data/tests is looked for in the working folder and
// its parents (run the benchmarks from the repository or its build folder), or in
// $SIDESWIPE_DATA_DIR.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace sideswipe::bench {

/// The data folder (holding tests/ and vehicles/); throws std::runtime_error when not found.
inline std::filesystem::path DataDir() {
  if (const char* env = std::getenv("SIDESWIPE_DATA_DIR")) return env;
  for (std::filesystem::path dir = std::filesystem::current_path(); !dir.empty();
       dir = dir.parent_path()) {
    if (std::filesystem::is_directory(dir / "data" / "tests")) return dir / "data";
    if (dir == dir.parent_path()) break;
  }
  throw std::runtime_error("data/tests not found from the working folder; set SIDESWIPE_DATA_DIR");
}

/// Path of staged test `id`'s scene file.
inline std::string TestScene(const std::string& id) {
  return (DataDir() / "tests" / (id + ".toml")).string();
}

}  // namespace sideswipe::bench
