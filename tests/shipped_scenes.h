// Shared test helper: the paper's seven staged tests as shipped in data/tests, loaded from the
// source tree with optional `--set` style overrides. Used by every test folder.
#pragma once

#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/scenario_loader.h"

namespace sideswipe::testing {

/// The seven staged tests of the paper.
inline const std::vector<std::string> kStagedTests = {"M2", "M4", "M6", "O2", "O3", "O4", "O6"};

/// Loads data/tests/<id>.toml from the source tree, with optional `--set` style overrides.
inline core::Scenario LoadTest(const std::string& id, const std::vector<std::string>& set = {}) {
  return core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/" + id + ".toml", set);
}

}  // namespace sideswipe::testing
