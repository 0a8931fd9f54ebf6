// The report's animation section (see report_animation.h).
#include "cli/report_animation.h"

#include <filesystem>
#include <memory>

#include "cli/render_command.h"
#include "core/errors.h"
#include "models/model_run.h"

namespace sideswipe::cli {

namespace {

constexpr const char* kTestId = "O3";
constexpr int kWidth_px = 640;
constexpr int kHeight_px = 360;
constexpr double kFps = 15.0;
constexpr double kEnd_s = 2.0;

}  // namespace

void AppendAnimationSection(const ReproduceResults& results, std::string& markdown) {
  markdown += "## Animation of O3\n\n";
  const SceneRun* spring = nullptr;
  for (const SceneRun& run : results.runs) {
    if (run.scenario.id == kTestId) spring = &run;
  }
  if (!spring) {
    markdown += "O3 did not run, so there is no animation.\n\n";
    return;
  }
  // The crush model beside the spring model when this build has it.
  std::unique_ptr<SceneRun> crush;
  try {
    crush = std::make_unique<SceneRun>(RunScene(spring->scenario, models::ModelKind::kSmac));
  } catch (const core::InputError&) {
  } catch (const core::ModelError& e) {
    markdown += "(The crush model failed on O3: " + std::string(e.what()) + ".)\n\n";
  }
  RenderJob job;
  job.runs = {spring};
  if (crush) job.runs.push_back(crush.get());
  job.fps = kFps;
  job.width_px = kWidth_px;
  job.height_px = kHeight_px;
  job.end_s = kEnd_s;
  job.out = std::filesystem::path(results.out_dir) / "O3_animation.gif";
  job.progress = false;
  try {
    const RenderResult r = RenderRuns(job);
    markdown += Format(
        "Overhead view of the first %.1f s of O3 (%s), %d frames at %.0f frames/s, rendered "
        "offscreen by `sideswipe render`: bullet blue, target red, each with its two roof markers "
        "(the digitising targets); the white dot is the contact point on the target's undeformed "
        "side, the dark band the damage trace so far, the orange arrow the contact force on the "
        "target (1 m per 5 kN), grid 1 m.\n\n",
        kEnd_s, crush ? "spring model left, crush model right" : "spring model", r.frames, kFps);
    markdown += "![O3 animation](O3_animation.gif)\n\n";
    markdown += Format("Poster at the peak contact force (t = %.3f s):\n\n", r.poster_t_s);
    markdown += "![O3 at peak contact force](O3_animation.png)\n\n";
  } catch (const std::exception& e) {
    markdown += "The animation could not be rendered: " + std::string(e.what()) + "\n\n";
  }
}

}  // namespace sideswipe::cli
