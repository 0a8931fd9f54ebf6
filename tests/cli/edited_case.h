// Shared test helper: an edited copy of a shipped case in a scratch folder, with the data folders
// it names (vehicles, smac, uncertainty) copied beside it, so its relative paths still load.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/cli/cli_test_fixture.h"

namespace sideswipe::testing {

/// Copies data/cases/`shipped` to `scratch`/cases/`name` with each line that starts with
/// `replace[i].first` replaced by `replace[i].second` ("" drops it), and `append` added at the end;
/// returns the copied file.
inline std::filesystem::path EditedCase(
    const std::filesystem::path& scratch, const std::string& shipped, const std::string& name,
    const std::vector<std::pair<std::string, std::string>>& replace,
    const std::string& append = "") {
  namespace fs = std::filesystem;
  for (const char* folder : {"vehicles", "smac", "uncertainty"}) {
    if (!fs::exists(scratch / folder)) {
      fs::copy(kSourceDir / "data" / folder, scratch / folder, fs::copy_options::recursive);
    }
  }
  fs::create_directories(scratch / "cases");
  const fs::path file = scratch / "cases" / name;
  std::ifstream in(kSourceDir / "data/cases" / shipped);
  std::ofstream out(file);
  std::string line;
  while (std::getline(in, line)) {
    for (const auto& [start, with] : replace) {
      if (line.rfind(start, 0) == 0) line = with;
    }
    out << line << "\n";
  }
  out << append;
  return file;
}

}  // namespace sideswipe::testing
