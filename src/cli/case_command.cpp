// The `case` subcommand (see case_command.h). Inputs are validated before any model runs; the
// output folder is built beside DIR and swapped in whole.
#include "cli/case_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/output_request.h"
#include "cli/progress_bar.h"
#include "cli/render_command.h"
#include "cli/scene_run.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "core/scenario_loader.h"
#include "core/units.h"
#include "models/model_run.h"
#include "render/png_io.h"
#include "render/run_media.h"
#include "report/case_report.h"
#include "studies/case_study.h"
#include "studies/input_draws.h"

namespace sideswipe::cli {
namespace {

namespace fs = std::filesystem;
using core::units::kG_mps2;
using core::units::kKph_mps;

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Shell word of `text` (single-quoted when it holds anything but safe characters).
std::string ShellWord(const std::string& text) {
  if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_./:=+-,") == std::string::npos) {
    return text;
  }
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string CommandLine(const CaseCommandOptions& o, const fs::path& dir) {
  std::string c = "sideswipe case " + ShellWord(o.case_file) + " --out " + ShellWord(dir.string()) +
                  " --samples " + std::to_string(o.samples) + " --seed " + std::to_string(o.seed);
  for (const std::string& s : o.sets) c += " --set " + ShellWord(s);
  if (o.no_animation) c += " --no-animation";
  return c;
}

/// Renders the median case into `dir`; an animation that cannot be made is a note, not a failure.
report::CaseAnimation Animate(const studies::SceneRun& run, const CaseCommandOptions& o, int w,
                              int h, const fs::path& dir) {
  report::CaseAnimation a;
  a.fps = o.fps;
  a.width_px = w;
  a.height_px = h;
  RenderJob job;
  job.runs = {&run};
  job.view = "presentation";
  job.fps = o.fps;
  job.width_px = w;
  job.height_px = h;
  job.out = dir / "median_case.mp4";
  try {
    const RenderResult r = RenderRuns(job);
    a.rendered = true;
    a.frames = r.frames;
    a.poster_t_s = r.poster_t_s;
    a.mp4 = ReadBytes(r.video);
    a.poster_png = ReadBytes(r.poster);
    // Two stills at the peak contact force: the presentation view and the overhead view (the
    // one to digitise), through render/run_media.h.
    const std::pair<render::ViewKind, const char*> views[] = {
        {render::ViewKind::kPresentation, "presentation view, the camera following the contact"},
        {render::ViewKind::kOverhead, "overhead view of the whole run, fixed scale"}};
    for (const auto& view : views) {
      render::StillOptions still;
      still.width_px = w;
      still.height_px = h;
      still.view = view.first;
      const fs::path png =
          dir / (view.first == render::ViewKind::kOverhead ? "still_overhead.png"
                                                           : "still_presentation.png");
      render::WritePng(png, render::RenderStill(run.scenario, run.trajectory, r.poster_t_s, still));
      a.stills.push_back({ReadBytes(png),
                          Format("t = %.3f s, peak contact force: %s", r.poster_t_s, view.second)});
    }
  } catch (const core::ModelError& e) {
    a.error = e.what();
  } catch (const core::InputError& e) {
    a.error = e.what();
  }
  return a;
}

}  // namespace

int RunCase(const CaseCommandOptions& options) {
  const core::Scenario scenario = core::LoadScenario(options.case_file, options.sets);
  const auto [width_px, height_px] = ParseSize(options.size);
  if (!(options.fps > 0.0) || options.fps > 240.0) {
    throw core::InputError("--fps", Format("%g", options.fps), "a frame rate in (0, 240]");
  }
  studies::RequireSampleCount(options.samples);
  if (options.threads < 1) {
    throw core::InputError("--threads", std::to_string(options.threads), "at least 1");
  }
  models::RequireCanRun(scenario, models::ModelKind::kSpring);
  studies::EvidenceOf(scenario);  // a case without a damage length is bad input, before any run
  const fs::path dir =
      options.out_dir.empty() ? fs::path("out") / scenario.id / "case" : fs::path(options.out_dir);
  core::OutputFolder folder(dir, OutputRequestFor("case", options.force, ScenarioInputs(scenario)));
  const fs::path& staged = folder.staging();
  std::error_code ec;
  fs::create_directories(staged / "plots", ec);
  if (ec) throw core::InputError(staged.string() + ": cannot create folder (" + ec.message() + ")");

  ProgressBar bar("case " + scenario.id + ": reconstruction");
  studies::CaseOptions co;
  co.samples = options.samples;
  co.seed = options.seed;
  co.threads = options.threads;
  co.progress = [&bar](int done, int total) { bar.Update(done, total); };
  co.step = [&bar](const std::string& what) {
    if (what.rfind("reconstruction", 0) != 0) {
      bar.Finish();
      std::cerr << "case " << what << "\n";
    }
  };
  const studies::CaseStudy study = studies::RunCaseStudy(scenario, co);
  bar.Finish();

  report::CaseReportInput input;
  input.study = &study;
  input.version = Version();
  input.case_file = options.case_file;
  input.command = CommandLine(options, dir);
  if (options.no_animation) {
    input.animation.error = "not rendered (--no-animation)";
  } else if (!study.median) {
    input.animation.error = "no median case to animate: " + study.no_solution;
  } else {
    std::cerr << "case rendering the animation\n";
    input.animation = Animate(*study.median, options, width_px, height_px, staged);
  }
  std::cerr << "case writing the report\n";
  const report::CaseReportFiles files = report::BuildCaseReport(input, staged / "plots");
  core::WriteFileAtomically(staged / "report.html", files.html);
  core::WriteFileAtomically(staged / "results.json", files.json);
  folder.Commit();

  if (!study.no_solution.empty()) {
    std::cout << "case " << scenario.id << ": " << study.no_solution << "\n";
  } else {
    const studies::PosteriorResult& r = study.reconstruction;
    std::cout << Format(
        "case %s: striking car %.1f to %.1f km/h (median %.1f), struck car %s, "
        "closing speed %.1f to %.1f km/h (median %.1f; 90 %% posterior intervals, effective "
        "sample size %.0f of %d), struck car delta-V %.1f to %.1f km/h, peak a_x %.3f to %.3f g\n",
        scenario.id.c_str(), r.bullet_speed_mps.p5 / kKph_mps, r.bullet_speed_mps.p95 / kKph_mps,
        r.bullet_speed_mps.p50 / kKph_mps,
        (!(r.target_speed_mps.p95 > 0.0) ? std::string("at rest")
         : Format("%.1f", r.target_speed_mps.p5 / kKph_mps) ==
                 Format("%.1f", r.target_speed_mps.p95 / kKph_mps)
             ? Format("%.1f km/h (as stated)", r.target_speed_mps.p50 / kKph_mps)
             : Format("%.1f to %.1f km/h", r.target_speed_mps.p5 / kKph_mps,
                      r.target_speed_mps.p95 / kKph_mps))
            .c_str(),
        r.closing_speed_mps.p5 / kKph_mps, r.closing_speed_mps.p95 / kKph_mps,
        r.closing_speed_mps.p50 / kKph_mps, r.effective_samples, r.options.samples,
        r.target_delta_v_mps.p5 / kKph_mps, r.target_delta_v_mps.p95 / kKph_mps,
        r.peak_target_ax_mps2.p5 / kG_mps2, r.peak_target_ax_mps2.p95 / kG_mps2);
    if (r.failures > 0) {
      std::cout << Format("case %s: %d of %d samples dropped after a failed run (first: %s)\n",
                          scenario.id.c_str(), r.failures, r.options.samples,
                          r.first_failure.c_str());
    }
    if (!study.few_samples.empty())
      std::cout << "case " << scenario.id << ": " << study.few_samples << "\n";
  }
  if (!study.braking.empty()) {
    std::cout << "case " << scenario.id << ": braking: "
              << (study.braking_note.empty() ? "no hypothesis reproduces the evidence"
                                             : study.braking_note)
              << "\n";
  }
  for (const std::string& w : files.warnings) std::cerr << "sideswipe: warning: " << w << "\n";
  if (!input.animation.rendered) {
    std::cerr << "sideswipe: warning: no animation: " << input.animation.error << "\n";
  }
  std::cout << "wrote " << (dir / "report.html").string() << ", " << (dir / "results.json").string()
            << "\n";
  return 0;
}

}  // namespace sideswipe::cli
