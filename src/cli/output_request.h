// What each writing command tells the output rule (core/output_place.h, docs/outputs.md): its
// name, the tool's version, the files it reads and --force.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/output_place.h"
#include "core/scenario.h"

namespace sideswipe::cli {

/// The files a loaded scene was read from: the scene, both vehicle files, the uncertainty
/// defaults file it names.
std::vector<std::filesystem::path> ScenarioInputs(const core::Scenario& scenario);

/// The request of `command` reading `inputs`.
core::OutputRequest OutputRequestFor(const std::string& command, bool force,
                                     std::vector<std::filesystem::path> inputs);

}  // namespace sideswipe::cli
