// Stills and clips of one run for callers outside the CLI (the case report, the reproduce report):
// everything from a scenario and its trajectory, in one call each (docs/rendering.md "Stills and
// clips from code"). The presentation view follows the contact (follow_camera.h); the overhead
// view frames the whole run at a fixed scale. Both throw core::ModelError when the renderer
// module or OSMesa cannot be loaded, core::InputError for a bad size or output path.
#pragma once

#include <filesystem>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "render/camera.h"
#include "render/follow_camera.h"
#include "render/frame_renderer.h"
#include "render/image.h"
#include "render/snapshot_builder.h"

namespace sideswipe::render {

struct StillOptions {
  int width_px = 1920;
  int height_px = 1080;
  ViewKind view = ViewKind::kPresentation;  ///< kPresentation or kOverhead (kPerspective too).
  RendererOptions renderer;                 ///< Antialiasing and colours.
  SnapshotOptions snapshot;                 ///< Paint and title.
  FollowCameraOptions camera;               ///< The presentation camera.
  bool caption = true;                      ///< Caption (HUD in the overhead view).
};

/// Overhead footprints of both vehicles from the run's start (its approach, if any) to end_s
/// (201 instants).
GroundBox RunGroundBox(const SnapshotBuilder& builder, double end_s);

/// The time of the run's largest contact force [s] (0 without contact): the usual poster frame.
double PosterTime_s(const core::Scenario& scenario, const core::Trajectory& trajectory);

/// One frame of the run at `t_s` [s] (clamped to the run).
Image RenderStill(const core::Scenario& scenario, const core::Trajectory& trajectory, double t_s,
                  const StillOptions& options = {});

struct ClipOptions {
  StillOptions still;
  double fps = 30.0;   ///< Frames per second of simulated time [1/s].
  double end_s = 0.0;  ///< Last drawn time [s]; 0: the whole run.
};

/// Writes the run from its start (the approach before first contact, if any; else t = 0) to
/// `path` (.mp4 or .gif, through ffmpeg: video_writer.h); returns the
/// number of frames.
int RenderClip(const core::Scenario& scenario, const core::Trajectory& trajectory,
               const std::filesystem::path& path, const ClipOptions& options = {});

}  // namespace sideswipe::render
