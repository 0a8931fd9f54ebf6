// Test helper: the digitising round trip of the renderer tests. Renders overhead frames of a run,
// finds the roof markers from the pixels alone, recovers poses and velocities, compares them with
// the run's own kinematics and checks the bounds (250 fps, about 6 mm a pixel).
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <vector>

#include "core/trajectory.h"
#include "render/digitize_kinematics.h"
#include "render/frame_renderer.h"
#include "render/marker_finder.h"
#include "render/snapshot_builder.h"

namespace sideswipe::testing {

/// The digitising bounds.
constexpr double kPositionRmsBound_px = 1.0;
constexpr double kHeadingRmsBound_deg = 0.3;
constexpr double kForwardSpeedRmsBound_kph = 0.1;

/// Renders `frames` frames at `options.fps` through `panel`'s camera, digitises them, checks
/// every frame was found and the bounds hold for both vehicles, and returns the comparison.
inline render::DigitizeComparison DigitizeAndCheck(const render::SnapshotBuilder& builder,
                                                   render::FrameRenderer& renderer,
                                                   render::Panel panel, int frames,
                                                   const render::DigitizeOptions& options,
                                                   const core::Trajectory& truth) {
  std::vector<std::array<render::MarkerObservation, 4>> markers;
  render::Image image;
  for (int k = 0; k < frames; ++k) {
    panel.frame = builder.At(k / options.fps);
    renderer.Render({panel}, image);
    markers.push_back(render::FindMarkers(image, render::RendererMarkerColors()));
  }
  const render::DigitizeComparison c =
      render::CompareWithTrajectory(render::DigitizeMarkers(markers, options), truth, options);
  for (const render::TrackErrors* e : {&c.bullet, &c.target}) {
    EXPECT_EQ(e->frames, frames);
    EXPECT_LE(e->position_rms_px, kPositionRmsBound_px);
    EXPECT_LE(e->heading_rms_deg, kHeadingRmsBound_deg);
    EXPECT_LE(e->forward_speed_rms_kph, kForwardSpeedRmsBound_kph);
    std::printf(
        "  %d frames: position RMS %.3f px (max %.3f), heading RMS %.4f deg, "
        "u RMS %.4f km/h\n",
        e->frames, e->position_rms_px, e->max_position_px, e->heading_rms_deg,
        e->forward_speed_rms_kph);
  }
  return c;
}

}  // namespace sideswipe::testing
