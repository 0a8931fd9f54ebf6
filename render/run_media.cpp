// Stills and clips of a run (see run_media.h).
#include "render/run_media.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "render/video_writer.h"

namespace sideswipe::render {
namespace {

/// Draws frames of one run with one camera rule.
class RunFrames {
 public:
  RunFrames(const core::Scenario& scenario, const core::Trajectory& trajectory, double end_s,
            const StillOptions& options)
      : options_(options),
        builder_(scenario, trajectory, options.snapshot),
        end_s_(end_s > 0.0 ? std::min(end_s, builder_.EndTime_s()) : builder_.EndTime_s()),
        follow_(builder_, end_s_, options.camera),
        box_(RunGroundBox(builder_, end_s_)),
        side_y_sign_(scenario.impact.struck_side == core::StruckSide::kLeft ? -1.0 : 1.0),
        renderer_(options.width_px, options.height_px, options.renderer) {}

  double end_s() const { return end_s_; }
  double start_s() const { return builder_.StartTime_s(); }

  void Draw(double t_s, Image& out) {
    Panel panel;
    const int w = options_.width_px, h = options_.height_px;
    switch (options_.view) {
      case ViewKind::kPresentation:
        panel.camera = follow_.At(t_s, w, h);
        break;
      case ViewKind::kPerspective:
        panel.camera = FitPerspectiveCamera(box_, side_y_sign_, w, h);
        break;
      case ViewKind::kOverhead:
        panel.camera = FitOverheadCamera(box_, w, h);
        break;
    }
    panel.frame = builder_.At(t_s);
    panel.hud = options_.caption;
    renderer_.Render({panel}, out);
  }

 private:
  StillOptions options_;
  SnapshotBuilder builder_;
  double end_s_;
  FollowCamera follow_;
  GroundBox box_;
  double side_y_sign_;
  FrameRenderer renderer_;
};

}  // namespace

GroundBox RunGroundBox(const SnapshotBuilder& builder, double end_s) {
  GroundBox box;
  constexpr int kInstants = 200;
  const double start_s = builder.StartTime_s();
  for (int i = 0; i <= kInstants; ++i) {
    box.AddFootprints(builder.At(start_s + (end_s - start_s) * i / kInstants));
  }
  return box;
}

double PosterTime_s(const core::Scenario& scenario, const core::Trajectory& trajectory) {
  return SnapshotBuilder(scenario, trajectory).PeakContactForceTime_s();
}

Image RenderStill(const core::Scenario& scenario, const core::Trajectory& trajectory, double t_s,
                  const StillOptions& options) {
  RunFrames frames(scenario, trajectory, 0.0, options);
  Image image;
  frames.Draw(std::clamp(t_s, frames.start_s(), frames.end_s()), image);
  return image;
}

int RenderClip(const core::Scenario& scenario, const core::Trajectory& trajectory,
               const std::filesystem::path& path, const ClipOptions& options) {
  if (!(options.fps > 0.0) || options.fps > 1000.0) {
    throw core::InputError("clip fps", std::to_string(options.fps), "a frame rate in (0, 1000]");
  }
  VideoFormatOf(path);  // refuses a bad extension before anything is drawn
  RunFrames frames(scenario, trajectory, options.end_s, options.still);
  const double start_s = frames.start_s();
  const int count =
      static_cast<int>(std::floor((frames.end_s() - start_s) * options.fps + 1e-9)) + 1;
  VideoWriter video(path, options.still.width_px, options.still.height_px, options.fps);
  Image image;
  for (int k = 0; k < count; ++k) {
    frames.Draw(start_s + k / options.fps, image);
    video.Write(image);
  }
  video.Finish();
  return count;
}

}  // namespace sideswipe::render
