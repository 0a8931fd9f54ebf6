// The reproduce subcommand (see reproduce_command.h): loads and validates every input first (a bad
// file stops the command before any output is written), then computes, renders and reports.
#include "cli/reproduce_command.h"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cli/output_request.h"
#include "cli/progress_bar.h"
#include "cli/render_command.h"
#include "cli/scene_run.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "core/scenario_loader.h"
#include "diagnose/reproduction.h"
#include "report/animation_section.h"
#include "report/report.h"

namespace sideswipe::cli {
namespace {

namespace fs = std::filesystem;

/// Reconstruction samples of `reproduce --quick` (the full report draws 2000).
constexpr int kQuickReconstructionSamples = 200;

std::vector<core::Scenario> LoadTests(const ReproduceOptions& options) {
  const fs::path tests_dir = fs::path(options.data_dir) / "tests";
  std::error_code ec;
  if (!fs::is_directory(tests_dir, ec)) {
    throw core::InputError("--data " + options.data_dir, "\"" + options.data_dir + "\"",
                           "a data folder with a tests/ folder of scene files");
  }
  std::vector<fs::path> scene_files;
  for (const fs::directory_entry& entry : fs::directory_iterator(tests_dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".toml") {
      scene_files.push_back(entry.path());
    }
  }
  std::sort(scene_files.begin(), scene_files.end());
  if (scene_files.empty()) {
    throw core::InputError(tests_dir.string() + ": no scene files (*.toml)");
  }
  std::vector<core::Scenario> scenarios;
  for (const fs::path& file : scene_files) {
    scenarios.push_back(core::LoadScenario(file.string(), options.sets));
  }
  return scenarios;
}

/// What one render of the report's animation gave: its frames and poster time, or why not.
struct RenderOutcome {
  int frames = 0;
  double poster_t_s = 0.0;  ///< [s]
  std::string error;        ///< "" when it rendered.
};

/// Renders `runs` in `view` at the given rate, size and end time into `file` (its folder made
/// first), without a progress line; a failure becomes the outcome's message.
RenderOutcome RenderInto(std::vector<const SceneRun*> runs, const std::string& view, double fps,
                         int width_px, int height_px, double end_s, const fs::path& file) {
  RenderJob job;
  job.runs = std::move(runs);
  job.view = view;
  job.fps = fps;
  job.width_px = width_px;
  job.height_px = height_px;
  job.end_s = end_s;
  job.out = file;
  job.progress = false;
  RenderOutcome outcome;
  try {
    fs::create_directories(file.parent_path());
    const RenderResult rendered = RenderRuns(job);
    outcome.frames = rendered.frames;
    outcome.poster_t_s = rendered.poster_t_s;
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  return outcome;
}

/// Draws the report's animation from the results' runs (report/animation_section.h): the overhead
/// view of the spring model's run (and the crush model's beside it), and the presentation view of
/// the spring model's; nullopt when its test did not run.
std::optional<report::RenderedAnimation> RenderAnimation(const studies::ReproductionResults& r,
                                                         const fs::path& out) {
  const report::AnimationSettings& a = report::kAnimation;
  const SceneRun* spring = r.Run(a.test_id);
  if (!spring) return std::nullopt;
  const studies::CrushRun* crush = r.Crush(a.test_id);
  std::vector<const SceneRun*> overhead = {spring};
  if (crush && crush->run) overhead.push_back(&*crush->run);
  report::RenderedAnimation outcome;
  outcome.with_crush = overhead.size() > 1;
  const RenderOutcome drawn = RenderInto(std::move(overhead), RenderJob{}.view, a.fps, a.width_px,
                                         a.height_px, a.end_s, out / a.file);
  outcome.frames = drawn.frames;
  outcome.poster_t_s = drawn.poster_t_s;
  outcome.error = drawn.error;
  const RenderOutcome presented =
      RenderInto({spring}, "presentation", a.presentation_fps, a.presentation_width_px,
                 a.presentation_height_px, a.presentation_end_s, out / a.presentation_file);
  outcome.presentation_frames = presented.frames;
  outcome.presentation_error = presented.error;
  return outcome;
}

/// The benchmark folder's place inside the output folder, when it lies there (scripts/run writes
/// results/bench before the report): kept in the new folder as it is.
std::vector<fs::path> KeptBenchmarks(const std::string& benchmarks, const fs::path& out) {
  if (benchmarks.empty()) return {};
  const fs::path inside =
      core::NormalOutputPath(benchmarks).lexically_relative(core::NormalOutputPath(out));
  if (inside.empty() || inside == "." || *inside.begin() == "..") return {};
  return {inside};
}

/// Every file the tests were read from.
std::vector<fs::path> TestInputs(const std::vector<core::Scenario>& scenarios) {
  std::vector<fs::path> inputs;
  for (const core::Scenario& s : scenarios) {
    for (const fs::path& p : ScenarioInputs(s)) inputs.push_back(p);
  }
  return inputs;
}

}  // namespace

int RunReproduce(const ReproduceOptions& options) {
  if (options.series_stability_runs < 0 ||
      options.series_stability_runs > diagnose::kSeriesStabilityRuns) {
    throw core::InputError("--series-stability-runs", std::to_string(options.series_stability_runs),
                           "0 to " + std::to_string(diagnose::kSeriesStabilityRuns));
  }
  const std::vector<core::Scenario> scenarios = LoadTests(options);
  // The report folder is written whole into a staging folder and swapped in at the end
  // (core/output_folder.h): killed at any moment, `out` is the old report or the new one. Its
  // checks come before the three minutes of work.
  const fs::path out(options.out_dir);
  core::OutputFolder folder(out,
                            OutputRequestFor("reproduce", options.force, TestInputs(scenarios)),
                            KeptBenchmarks(options.benchmarks, out));
  report::ReportInput input;
  if (!options.benchmarks.empty()) {
    input.benchmarks = report::LoadBenchmarkResults(options.benchmarks);
  }

  studies::ReproductionOptions run;
  run.version = Version();
  run.data_dir = options.data_dir;
  run.series_stability_runs = options.series_stability_runs;
  if (options.quick) {
    run.diagnoses = false;
    run.calibration_cases = 0;
    run.studies.edsmac_speed = false;
    run.studies.reconstruction.samples = kQuickReconstructionSamples;
  }
  std::string stage_shown;
  ProgressBar bar("studies");
  run.studies.progress = [&](const std::string& stage, int done, int total) {
    if (stage.rfind("reconstruct", 0) == 0) {
      if (stage_shown != stage) std::cerr << "  " << stage << "\n";
      stage_shown = stage;
      bar.Update(done, total);
      return;
    }
    if (done < total && stage != stage_shown) std::cerr << "  " << stage << "\n";
    stage_shown = stage;
  };
  std::cerr << "studies: " << scenarios.size()
            << " tests; tuning, families, sensitivity, reconstruction, crush model, 3-D scene, "
               "diagnosis\n";
  const diagnose::Reproduction results = diagnose::RunReproduction(scenarios, run);
  bar.Finish();
  for (const studies::FailedRun& f : results.studies.failures) {
    std::cerr << "  " << f.id << " failed: " << f.message << "\n";
  }

  std::cerr << "rendering the animation\n";
  input.animation = RenderAnimation(results.studies, folder.staging());
  input.results = &results;
  std::cerr << "writing the report\n";
  report::WriteReport(folder.staging(), std::move(input));
  folder.Commit();
  std::cerr << "wrote " << (out / "REPORT.md").string() << ", "
            << (out / "summary_table.csv").string() << "\n";
  return results.studies.failures.empty() ? 0 : 3;
}

}  // namespace sideswipe::cli
