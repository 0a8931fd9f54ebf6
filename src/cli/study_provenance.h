// Provenance of a study's outputs (docs/architecture.md: every output records the version, the
// resolved scene and the seed): `<dir>/provenance.json`, written atomically beside the study's
// tables.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario.h"

namespace sideswipe::cli {

/// Writes `<dir>/provenance.json`: {"command", "version", "settings": {name: value, ...},
/// "scene": resolved scenario}. `settings` values are JSON literals (numbers, quoted strings).
void WriteStudyProvenance(const std::filesystem::path& dir, const std::string& command,
                          const core::Scenario& scenario,
                          const std::vector<std::pair<std::string, std::string>>& settings);

/// `text` as a JSON string literal.
std::string JsonString(const std::string& text);

}  // namespace sideswipe::cli
