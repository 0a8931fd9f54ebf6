// Output requests of the commands (see output_request.h).
#include "cli/output_request.h"

#include <utility>

#include "cli/scene_run.h"

namespace sideswipe::cli {

std::vector<std::filesystem::path> ScenarioInputs(const core::Scenario& scenario) {
  std::vector<std::filesystem::path> inputs = {scenario.source_file, scenario.bullet.source_file,
                                               scenario.target.source_file};
  if (!scenario.uncertainty.defaults_file.empty()) {
    inputs.push_back(std::filesystem::path(scenario.source_file).parent_path() /
                     scenario.uncertainty.defaults_file);
  }
  return inputs;
}

core::OutputRequest OutputRequestFor(const std::string& command, bool force,
                                     std::vector<std::filesystem::path> inputs) {
  core::OutputRequest request;
  request.command = command;
  request.version = Version();
  request.inputs = std::move(inputs);
  request.force = force;
  return request;
}

}  // namespace sideswipe::cli
