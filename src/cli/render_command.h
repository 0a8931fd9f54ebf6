// `sideswipe render SCENE [--model spring|smac|scene3d] [--view auto|presentation|overhead|
// perspective|both] [--compare MODEL] [--fps N] [--size WxH] [--scale-mm-per-px S] [--end-s T]
// [--still-s T] [--out FILE|DIR/]`: renders a run offscreen (OSMesa) to an MP4 or GIF (raw frames
// piped to ffmpeg) or to a folder of PNG frames (the presentation view by default for a video, the
// overhead view for frames; docs/rendering.md), or with --still-s one PNG frame, plus a poster PNG
// at the moment of peak contact force beside it under the same name (DIR/poster.png for a folder).
// --compare draws a second model's run of the same scene beside the first. The overhead camera's
// scale is printed (and written to DIR/render_info.txt) for `sideswipe digitize`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/scene_run.h"

namespace sideswipe::cli {

struct RenderOptions {
  std::string scene;              ///< Scene TOML file.
  std::vector<std::string> sets;  ///< "section.key=value" overrides.
  std::string model = "spring";   ///< Model of the (left) run.
  std::string compare;            ///< Model drawn beside it; empty: none.
  /// auto (presentation for a video, overhead for PNG frames), presentation, overhead,
  /// perspective or both.
  std::string view = "auto";
  double fps = 30.0;               ///< Frames per second of simulated time [1/s].
  std::string size = "1920x1080";  ///< Frame size WxH [px].
  double scale_mm_per_px = 0.0;    ///< Overhead scale [mm/px]; 0: fit the event to the frame.
  double end_s = 0.0;              ///< Last rendered time [s]; 0: the whole run.
  /// Set: only the frame at this time [s] (negative: in the approach), to --out FILE.png.
  std::optional<double> still_s;
  int samples = 4;     ///< Antialiasing samples per pixel: 1, 2 or 4 (docs/rendering.md "Speed").
  std::string out;     ///< FILE.mp4, FILE.gif or DIR/; empty: out/<id>/<id>_<model>.mp4.
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
};

/// What to draw, for callers that already have runs (the reproduce report).
struct RenderJob {
  std::vector<const SceneRun*> runs;  ///< One or two runs, drawn left to right.
  std::string view = "overhead";      ///< As RenderOptions::view.
  double fps = 30.0;                  ///< [1/s]
  int width_px = 1280;
  int height_px = 720;
  double scale_mm_per_px = 0.0;  ///< 0: fit.
  double end_s = 0.0;            ///< 0: the longest run's end.
  std::optional<double> still_s;  ///< Set: only the frame at this time, to `out` (.png).
  int samples = 4;               ///< As RenderOptions::samples.
  std::filesystem::path out;     ///< .mp4, .gif, or a folder for PNG frames.
  bool progress = true;          ///< Progress line on stderr.
};

/// What a render wrote.
struct RenderResult {
  std::filesystem::path video;   ///< Video file or frame folder.
  std::filesystem::path poster;  ///< Poster PNG.
  int frames = 0;
  double scale_mm_per_px = 0.0;  ///< Overhead camera scale [mm/px] (0 without an overhead view).
  double poster_t_s = 0.0;       ///< Time of the poster frame [s].
};

/// "WxH" of --size in pixels; throws InputError naming --size when malformed or out of range.
std::pair<int, int> ParseSize(const std::string& size);

/// Renders `job`. Throws core::InputError for a bad view, size or output, core::ModelError when
/// OSMesa or ffmpeg fail.
RenderResult RenderRuns(const RenderJob& job);

/// Runs the subcommand; returns the exit code. Throws InputError / ModelError.
int RunRender(const RenderOptions& options);

}  // namespace sideswipe::cli
