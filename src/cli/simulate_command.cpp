// The simulate subcommand (see simulate_command.h). Everything is validated (scene, overrides,
// model name) before any output folder or file is created.
#include "cli/simulate_command.h"

#include <filesystem>
#include <iostream>

#include "cli/output_request.h"
#include "cli/scene_run.h"
#include "core/output_folder.h"
#include "core/scenario_loader.h"
#include "models/model_run.h"

namespace sideswipe::cli {

int RunSimulate(const SimulateOptions& options) {
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  const models::ModelKind model = models::ParseModelKind(options.model, "--model");
  const std::filesystem::path dir = options.out_dir.empty()
                                        ? std::filesystem::path("out") / scenario.id
                                        : std::filesystem::path(options.out_dir);
  core::OutputFolder folder(dir,
                            OutputRequestFor("simulate", options.force, ScenarioInputs(scenario)));
  const SceneRun run = RunScene(scenario, model);
  WriteRunOutputs(folder.staging(), run);
  folder.Commit();
  std::cout << HumanSummary(run);
  std::cout << "wrote " << (dir / "timeseries.csv").string() << ", "
            << (dir / "summary.json").string() << "\n";
  return 0;
}

}  // namespace sideswipe::cli
