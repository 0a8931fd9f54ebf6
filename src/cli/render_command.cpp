// The render subcommand (see render_command.h). Everything is validated (scene, models, view, size,
// output) before the models run or any file is written.
#include "cli/render_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/output_request.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/output_file.h"
#include "core/output_folder.h"
#include "core/scenario_loader.h"
#include "models/model_run.h"
#include "render/camera.h"
#include "render/frame_renderer.h"
#include "render/png_frame_writer.h"
#include "render/png_io.h"
#include "render/run_media.h"
#include "render/snapshot_builder.h"
#include "render/video_writer.h"

namespace sideswipe::cli {
namespace {

namespace fs = std::filesystem;

void CheckView(const std::string& view) {
  if (view != "auto" && view != "presentation" && view != "overhead" && view != "perspective" &&
      view != "both") {
    throw core::InputError("--view", "\"" + view + "\"",
                           "auto, presentation, overhead, perspective or both");
  }
}

/// A folder output: ends with a separator, is an existing folder, or has no extension.
bool IsFolderOutput(const fs::path& out) {
  const std::string text = out.string();
  if (!text.empty() && (text.back() == '/' || text.back() == fs::path::preferred_separator)) {
    return true;
  }
  std::error_code ec;
  return fs::is_directory(out, ec) || !out.has_extension();
}

void CheckOutput(const fs::path& out, bool still = false) {
  if (still) {
    if (out.extension() != ".png") {
      throw core::InputError("--out", "\"" + out.string() + "\"", "a .png file with --still-s");
    }
    return;
  }
  if (!IsFolderOutput(out)) render::VideoFormatOf(out);
}

/// "auto": the presentation view for a video, the overhead view (the digitiser's) for PNG frames.
std::string ResolveView(const std::string& view, const fs::path& out) {
  if (view != "auto") return view;
  return IsFolderOutput(out) ? "overhead" : "presentation";
}

/// Panels of one frame at `t_s`: runs left to right, views top to bottom (a single run shows two
/// views side by side).
class FrameComposer {
 public:
  FrameComposer(const RenderJob& job, const std::string& view) : job_(job) {
    for (const SceneRun* run : job.runs) {
      builders_.push_back(
          std::make_unique<render::SnapshotBuilder>(run->scenario, run->trajectory));
    }
    if (view == "overhead" || view == "both") views_.push_back(render::ViewKind::kOverhead);
    if (view == "perspective" || view == "both") views_.push_back(render::ViewKind::kPerspective);
    if (view == "presentation") views_.push_back(render::ViewKind::kPresentation);
    const int runs = static_cast<int>(job.runs.size());
    const int views = static_cast<int>(views_.size());
    columns_ = runs == 1 ? views : runs;
    rows_ = runs == 1 ? 1 : views;
    rects_ = render::GridLayout(job.width_px, job.height_px, columns_, rows_);
    // One ground box over every run and time, so all panels share a camera.
    for (const auto& b : builders_) {
      end_s_ = std::max(end_s_, b->EndTime_s());
      start_s_ = std::min(start_s_, b->StartTime_s());
    }
    if (job.end_s > 0.0) end_s_ = std::min(end_s_, job.end_s);
    for (const auto& b : builders_) {
      const render::GroundBox run_box = render::RunGroundBox(*b, end_s_);
      box_.Add(run_box.min_x_m, run_box.min_y_m);
      box_.Add(run_box.max_x_m, run_box.max_y_m);
      follow_.push_back(std::make_unique<render::FollowCamera>(*b, end_s_));
    }
    side_y_sign_ = job.runs[0]->scenario.impact.struck_side == core::StruckSide::kLeft ? -1 : 1;
  }

  double end_s() const { return end_s_; }
  /// First drawn time [s]: 0, or the earliest start of an approach before first contact.
  double start_s() const { return start_s_; }
  double peak_t_s() const { return builders_[0]->PeakContactForceTime_s(end_s_); }

  /// Camera of a panel `rect` showing `view` of run `run` at `t_s`.
  render::Camera CameraFor(render::ViewKind view, const render::PanelRect& rect,
                           std::size_t run = 0, double t_s = 0.0) const {
    if (view == render::ViewKind::kPresentation) {
      return follow_[run]->At(t_s, rect.width_px, rect.height_px);
    }
    if (view == render::ViewKind::kPerspective) {
      return render::FitPerspectiveCamera(box_, side_y_sign_, rect.width_px, rect.height_px);
    }
    if (job_.scale_mm_per_px > 0.0) {
      return render::OverheadCamera(0.5 * (box_.min_x_m + box_.max_x_m),
                                    0.5 * (box_.min_y_m + box_.max_y_m),
                                    job_.scale_mm_per_px / 1000.0, rect.width_px, rect.height_px);
    }
    return render::FitOverheadCamera(box_, rect.width_px, rect.height_px);
  }

  double OverheadScale_mm_per_px() const {
    for (std::size_t i = 0; i < rects_.size(); ++i) {
      if (ViewOf(i) == render::ViewKind::kOverhead) {
        return 1000.0 * CameraFor(render::ViewKind::kOverhead, rects_[i]).scale_m_per_px;
      }
    }
    return 0.0;
  }

  std::vector<render::Panel> PanelsAt(double t_s) const {
    std::vector<render::Panel> panels;
    for (std::size_t i = 0; i < rects_.size(); ++i) {
      const render::PanelRect& rect = rects_[i];
      render::Panel panel;
      panel.left_px = rect.left_px;
      panel.top_px = rect.top_px;
      panel.camera = CameraFor(ViewOf(i), rect, RunOf(i), t_s);
      panel.frame = builders_[RunOf(i)]->At(t_s);
      panels.push_back(std::move(panel));
    }
    return panels;
  }

 private:
  std::size_t RunOf(std::size_t panel) const {
    return builders_.size() == 1 ? 0 : panel % columns_;
  }
  render::ViewKind ViewOf(std::size_t panel) const {
    return builders_.size() == 1 ? views_[panel] : views_[panel / columns_];
  }

  const RenderJob& job_;
  std::vector<std::unique_ptr<render::SnapshotBuilder>> builders_;
  std::vector<std::unique_ptr<render::FollowCamera>> follow_;
  std::vector<render::ViewKind> views_;
  std::vector<render::PanelRect> rects_;
  int columns_ = 1;
  int rows_ = 1;
  double end_s_ = 0.0;
  double start_s_ = 0.0;
  render::GroundBox box_;
  double side_y_sign_ = -1.0;
};

void Progress(int done, int total, double elapsed_s) {
  std::fprintf(stderr, "\rrendering frame %d/%d (%3d %%, %.1f s)", done, total,
               total > 0 ? 100 * done / total : 100, elapsed_s);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace

std::pair<int, int> ParseSize(const std::string& size) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(size.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') ||
      w < 16 || h < 16 || w > 7680 || h > 4320) {
    throw core::InputError("--size", "\"" + size + "\"", "WxH with 16-7680 by 16-4320 pixels");
  }
  return {w, h};
}

RenderResult RenderRuns(const RenderJob& job) {
  CheckView(job.view);
  const bool still = job.still_s.has_value();
  CheckOutput(job.out, still);
  if (job.runs.empty() || job.runs.size() > 2) {
    throw core::InputError("render: one or two runs are drawn, got " +
                           std::to_string(job.runs.size()));
  }
  if (!(job.fps > 0.0) || job.fps > 1000.0) {
    throw core::InputError("--fps", Format("%g", job.fps), "a frame rate in (0, 1000]");
  }
  if (job.samples != 1 && job.samples != 2 && job.samples != 4) {
    throw core::InputError("--samples", std::to_string(job.samples), "1, 2 or 4");
  }
  const std::string view = ResolveView(job.view, job.out);
  const FrameComposer composer(job, view);
  render::RendererOptions renderer_options;
  renderer_options.samples = job.samples;
  render::FrameRenderer renderer(job.width_px, job.height_px, renderer_options);
  RenderResult result;
  if (still) {
    if (!job.out.parent_path().empty()) fs::create_directories(job.out.parent_path());
    result.poster = job.out;
    result.poster_t_s = std::clamp(*job.still_s, composer.start_s(), composer.end_s());
    render::WritePng(job.out, renderer.Render(composer.PanelsAt(result.poster_t_s)));
    return result;
  }
  result.frames =
      static_cast<int>(std::floor((composer.end_s() - composer.start_s()) * job.fps + 1e-9)) + 1;
  result.scale_mm_per_px = composer.OverheadScale_mm_per_px();
  result.poster_t_s = composer.peak_t_s();

  const bool folder = IsFolderOutput(job.out);
  std::error_code ec;
  const fs::path dir = folder ? job.out : job.out.parent_path();
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (ec) throw core::InputError(dir.string() + ": cannot create folder (" + ec.message() + ")");
  result.video = job.out;
  result.poster = folder ? job.out / "poster.png" : fs::path(job.out).replace_extension(".png");

  std::unique_ptr<render::VideoWriter> video;
  if (!folder) {
    video = std::make_unique<render::VideoWriter>(job.out, job.width_px, job.height_px, job.fps);
  }
  // PNG frames are compressed on two threads while the next frame is drawn (zlib level 1).
  std::unique_ptr<render::PngFrameWriter> frames;
  if (folder) frames = std::make_unique<render::PngFrameWriter>(2, 1);
  const auto start = std::chrono::steady_clock::now();
  render::Image image;
  for (int k = 0; k < result.frames; ++k) {
    renderer.Render(composer.PanelsAt(composer.start_s() + k / job.fps), image);
    if (video) {
      video->Write(image);
    } else {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", k);
      frames->Write(job.out / name, image);
    }
    if (job.progress && (k % 5 == 4 || k + 1 == result.frames)) {
      Progress(k + 1, result.frames,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }
  if (video) video->Finish();
  if (frames) frames->Finish();
  render::WritePng(result.poster, renderer.Render(composer.PanelsAt(result.poster_t_s)));
  if (folder) {
    core::WriteFileAtomically(
        job.out / "render_info.txt",
        Format("# sideswipe render %s\nframes %d\nfps %.10g\nsize %dx%d\nscale_mm_per_px %.10g\n"
               "view %s\n",
               Version().c_str(), result.frames, job.fps, job.width_px, job.height_px,
               result.scale_mm_per_px, view.c_str()));
  }
  return result;
}

int RunRender(const RenderOptions& options) {
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  const models::ModelKind model = models::ParseModelKind(options.model, "--model");
  std::optional<models::ModelKind> second;
  if (!options.compare.empty()) second = models::ParseModelKind(options.compare, "--compare");
  CheckView(options.view);
  const bool still = options.still_s.has_value();
  const auto [width_px, height_px] = ParseSize(options.size);
  if (options.scale_mm_per_px < 0.0) {
    throw core::InputError("--scale-mm-per-px", Format("%g", options.scale_mm_per_px),
                           "a positive scale (or 0 to fit)");
  }
  // The default is a folder of its own (out/<id>/render_<model>/), replaced by the next render;
  // a file named with --out is never replaced without --force (core/output_file.h).
  const fs::path file_name = scenario.id + "_" + options.model + ".mp4";
  const fs::path out = options.out.empty()
                           ? fs::path("out") / scenario.id / ("render_" + options.model) / file_name
                           : fs::path(options.out);
  CheckOutput(out, still);
  const core::OutputRequest request =
      OutputRequestFor("render", options.force, ScenarioInputs(scenario));
  std::optional<core::OutputFolder> folder;
  std::optional<core::OutputFile> file, poster;
  fs::path job_out;
  if (options.out.empty() || (!still && IsFolderOutput(out))) {
    folder.emplace(options.out.empty() ? out.parent_path() : out, request);
    job_out = options.out.empty() ? folder->staging() / file_name : folder->staging();
  } else {
    file.emplace(out, request);
    if (!still) poster.emplace(fs::path(out).replace_extension(".png"), request);
    job_out = file->partial();
  }

  std::vector<SceneRun> runs;
  runs.push_back(RunScene(scenario, model));
  if (second) runs.push_back(RunScene(scenario, *second));
  RenderJob job;
  for (const SceneRun& run : runs) job.runs.push_back(&run);
  job.view = options.view;
  job.fps = options.fps;
  job.width_px = width_px;
  job.height_px = height_px;
  job.scale_mm_per_px = options.scale_mm_per_px;
  job.end_s = options.end_s;
  job.still_s = options.still_s;
  job.samples = options.samples;
  job.out = job_out;
  RenderResult result = RenderRuns(job);
  if (folder) {
    folder->Commit();
    const auto moved = [&folder](const fs::path& p) {
      const fs::path rel = p.lexically_relative(folder->staging());
      return rel == "." ? folder->destination() : folder->destination() / rel;
    };
    result.video = moved(result.video);
    result.poster = moved(result.poster);
  } else {
    if (poster) {
      std::error_code ec;
      fs::rename(result.poster, poster->partial(), ec);
      if (ec) throw core::InputError(poster->destination().string() + ": " + ec.message());
      poster->Commit();
    }
    file->Commit();
    result.video = file->destination();
    result.poster = poster ? poster->destination() : file->destination();
  }
  if (still) {
    std::cout << "wrote " << result.poster.string()
              << Format(" (t = %.3f s, %dx%d)\n", result.poster_t_s, width_px, height_px);
    return 0;
  }
  std::cout << "wrote " << result.video.string() << " (" << result.frames << " frames at "
            << Format("%g", options.fps) << " fps, " << width_px << "x" << height_px << ")\n";
  std::cout << "wrote " << result.poster.string()
            << Format(" (peak contact force at %.3f s)\n", result.poster_t_s);
  if (result.scale_mm_per_px > 0.0) {
    std::cout << Format("overhead scale %.6f mm/px\n", result.scale_mm_per_px);
  }
  return 0;
}

}  // namespace sideswipe::cli
