// Every study of `reproduce` into one value (see reproduction_results.h).
#include <algorithm>
#include <exception>
#include <filesystem>

#include "core/errors.h"
#include "core/scenario_loader.h"
#include "studies/reproduction_results.h"

namespace sideswipe::studies {
namespace {

void Progress(const ReproductionOptions& options, const std::string& stage, int done, int total) {
  if (options.studies.progress) options.studies.progress(stage, done, total);
}

/// The report-sized calibration of the posterior reconstruction: calibrated, then a hidden braked
/// target and the 3-D scene in suspension mode as truths (studies/calibration.h).
void RunReportCalibration(const std::vector<core::Scenario>& ran,
                          const ReproductionOptions& options, ReproductionResults& results) {
  if (options.calibration_cases < 1) return;
  const auto test = std::find_if(ran.begin(), ran.end(), [&](const core::Scenario& s) {
    return s.id == options.calibration_test;
  });
  if (test == ran.end()) {
    results.calibration_error = "no test " + options.calibration_test + " ran";
    return;
  }
  for (CalibrationTruth truth :
       {CalibrationTruth::kSameModel, CalibrationTruth::kHiddenBrakedTarget,
        CalibrationTruth::kScene3dSuspension}) {
    CalibrationOptions c;
    c.cases = options.calibration_cases;
    c.samples_per_case = options.calibration_samples;
    c.truth = truth;
    c.progress = [&options, truth](int done, int total) {
      Progress(options, "calibration (" + CalibrationTruthName(truth) + ")", done, total);
    };
    try {
      results.calibration.push_back(RunCalibration(*test, c));
    } catch (const std::exception& e) {
      results.calibration.clear();
      results.calibration_error = e.what();
      return;
    }
  }
}

}  // namespace

ReproductionResults RunReproductionStudies(const std::vector<core::Scenario>& scenarios,
                                           const ReproductionOptions& options) {
  ReproductionResults results;
  results.version = options.version;
  results.data_dir = options.data_dir;
  results.paper = core::LoadPaperReference(options.data_dir + "/reference/paper_results.toml");
  const int n = static_cast<int>(scenarios.size());
  for (int i = 0; i < n; ++i) {
    const core::Scenario& scenario = scenarios[static_cast<std::size_t>(i)];
    Progress(options, "spring " + scenario.id, i, n);
    try {
      results.runs.push_back(RunScene(scenario, models::ModelKind::kSpring));
    } catch (const core::ModelError& e) {
      results.failures.push_back({scenario.id, e.what()});
    }
  }
  results.reproduction = RunPaperReproduction(scenarios, options.studies);

  std::vector<core::Scenario> ran;
  for (const SceneRun& run : results.runs) ran.push_back(run.scenario);
  for (std::size_t i = 0; i < ran.size(); ++i) {
    Progress(options, "crush model " + ran[i].id, static_cast<int>(i),
             static_cast<int>(ran.size()));
    CrushRun crush;
    crush.id = ran[i].id;
    try {
      crush.run = RunScene(ran[i], models::ModelKind::kSmac);
    } catch (const core::InputError& e) {
      crush.error = e.what();
      crush.refused = true;
    } catch (const core::ModelError& e) {
      crush.error = e.what();
    }
    results.crush.push_back(std::move(crush));
  }
  Progress(options, "impulse model", 0, 1);
  try {
    results.impulse = CompareImpulseModel(ran);
  } catch (const std::exception& e) {
    results.impulse_error = e.what();
  }
  Progress(options, "braking study", 0, 1);
  try {
    results.braking = RunBrakingStudy(ran);
  } catch (const std::exception& e) {
    results.braking_error = e.what();
  }
  Progress(options, "how the contact ends", 0, 1);
  try {
    results.contact_end = RunContactEndStudy(ran);
  } catch (const std::exception& e) {
    results.contact_end_error = e.what();
  }
  Progress(options, "3-D scene cross-validation", 0, 1);
  // The body-roll check's own scenes outside the staged tests (docs/body-roll.md).
  std::vector<std::string> roll_files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(options.data_dir + "/roll", ec)) {
    if (entry.path().extension() == ".toml") roll_files.push_back(entry.path().string());
  }
  std::sort(roll_files.begin(), roll_files.end());
  std::vector<core::Scenario> roll_scenes;
  for (const std::string& file : roll_files) roll_scenes.push_back(core::LoadScenario(file, {}));
  results.scene3d = RunScene3dCrossValidation(ran, {"O3", "O6"}, roll_scenes);
  RunReportCalibration(ran, options, results);
  return results;
}

}  // namespace sideswipe::studies
