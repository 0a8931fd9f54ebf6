// The sensitivity subcommand (see sensitivity_command.h).
#include "cli/sensitivity_command.h"

#include <filesystem>
#include <iostream>

#include "cli/output_request.h"
#include "cli/scene_run.h"
#include "cli/study_provenance.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "core/scenario_loader.h"
#include "models/model_kind.h"
#include "models/model_run.h"
#include "report/sensitivity_tables.h"
#include "report/study_plots.h"
#include "studies/damage_match.h"
#include "studies/sensitivity.h"
#include "studies/study_run.h"

namespace sideswipe::cli {

int RunSensitivity(const SensitivityCommandOptions& options) {
  const models::ModelKind model = models::ParseModelKind(options.model, "--model");
  studies::RequireDamageMeasure(model, "sensitivity");
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  studies::RequireCanVary(model, "contact.stiffness", "sensitivity");  // it re-tunes k
  models::RequireCanRun(scenario, model);
  studies::MeasuredSlidingDistance_m(scenario);  // InputError before any output
  studies::RequireTunableLaw(scenario, "sensitivity");
  const std::filesystem::path dir = options.out_dir.empty()
                                        ? std::filesystem::path("out") / scenario.id / "sensitivity"
                                        : std::filesystem::path(options.out_dir);
  core::OutputFolder folder(
      dir, OutputRequestFor("sensitivity", options.force, ScenarioInputs(scenario)));
  const studies::SensitivityStudy study = studies::RunSensitivity(scenario, model);
  const std::filesystem::path& stage = folder.staging();
  const std::string markdown = report::SensitivityMarkdown(study);
  core::WriteFileAtomically(stage / "sensitivity.md",
                            "# Sensitivity of " + scenario.id + "\n\n" + markdown);
  core::WriteFileAtomically(stage / "sensitivity.csv", report::SensitivityCsv(study));
  WriteStudyProvenance(stage, "sensitivity", scenario,
                       {{"model", JsonString(models::ModelName(model))}});
  const auto plot_error = report::PlotTornado(stage, "tornado", study);
  folder.Commit();
  std::cout << markdown;
  std::cout << study.evaluations << " simulations; wrote " << (dir / "sensitivity.md").string()
            << ", " << (dir / "sensitivity.csv").string();
  if (plot_error) {
    std::cout << "\n";
    std::cerr << "sideswipe: warning: " << *plot_error << "\n";
  } else {
    std::cout << ", " << (dir / "tornado.png").string() << "\n";
  }
  return 0;
}

}  // namespace sideswipe::cli
