// The sensitivity subcommand (see sensitivity_command.h).
#include "cli/sensitivity_command.h"

#include <filesystem>
#include <iostream>

#include "cli/study_provenance.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/scenario_loader.h"
#include "report/study_plots.h"
#include "studies/sensitivity.h"
#include "studies/study_run.h"

namespace sideswipe::cli {

int RunSensitivity(const SensitivityCommandOptions& options) {
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  studies::MeasuredSlidingDistance_m(scenario);  // InputError before any output
  studies::RequireTunableLaw(scenario, "sensitivity");
  const std::filesystem::path dir = options.out_dir.empty()
                                        ? std::filesystem::path("out") / scenario.id / "sensitivity"
                                        : std::filesystem::path(options.out_dir);
  const studies::SensitivityStudy study = studies::RunSensitivity(scenario);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir.string() + ": cannot create folder (" + ec.message() + ")");
  const std::string markdown = studies::SensitivityMarkdown(study);
  core::WriteFileAtomically(dir / "sensitivity.md",
                            "# Sensitivity of " + scenario.id + "\n\n" + markdown);
  core::WriteFileAtomically(dir / "sensitivity.csv", studies::SensitivityCsv(study));
  WriteStudyProvenance(dir, "sensitivity", scenario, {});
  const auto plot_error = report::PlotTornado(dir, "tornado", study);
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
