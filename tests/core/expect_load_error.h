// Shared helper of the loader tests (scenario_loader_test, driver_section_test): loading a scene
// must throw an InputError whose message holds every one of the given parts (file, key, value,
// what was expected).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/errors.h"
#include "core/scenario_loader.h"

namespace sideswipe::testing {

/// Loads `path` with `overrides` and expects an InputError containing every one of `parts`.
inline void ExpectLoadError(const std::string& path, const std::vector<std::string>& parts,
                            const std::vector<std::string>& overrides = {}) {
  try {
    core::LoadScenario(path, overrides);
    ADD_FAILURE() << "expected an InputError containing " << parts.front();
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos)
          << "message: " << message << "\nmissing: " << part;
    }
  }
}

}  // namespace sideswipe::testing
