// Shared test helper: loads a shipped staged test (data/tests/<id>.toml) for the analytic tests.
#pragma once

#include <string>

#include "core/scenario.h"
#include "core/scenario_loader.h"

namespace sideswipe::testing {

/// Loads data/tests/<id>.toml from the source tree, with optional `--set` style overrides.
inline core::Scenario LoadTest(const std::string& id, const std::vector<std::string>& set = {}) {
  return core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/" + id + ".toml", set);
}

}  // namespace sideswipe::testing
