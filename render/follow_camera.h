// The presentation view's camera: a perspective camera that follows the contact. It looks at the
// midpoint of the two CGs (beside the contact in a sideswipe) smoothed over time by a Gaussian
// window, so it glides rather than shakes, from a fixed direction in the road's frame: behind the
// event and out on the struck side, high enough to look into the gap between the bodies where the
// contact is (docs/rendering.md "The camera").
#pragma once

#include <vector>

#include "render/camera.h"
#include "render/snapshot_builder.h"

namespace sideswipe::render {

struct FollowCameraOptions {
  double elevation_deg = 50.0;  ///< Line of sight below the horizontal [deg].
  /// Direction from the road's forward axis toward the struck side, seen from above [deg]
  /// (0: straight ahead looking back, 90: square to the side).
  double azimuth_deg = 115.0;
  double distance_m = 0.0;      ///< Eye to the focus [m]; 0: 2.8 times the longer vehicle.
  double fov_y_deg = 38.0;      ///< Vertical field of view [deg].
  double smoothing_s = 0.35;    ///< Standard deviation of the Gaussian window [s].
  double focus_height_m = 0.6;  ///< Height of the point looked at [m].
};

class FollowCamera {
 public:
  /// The camera's track over [builder.StartTime_s(), end_s] of `builder`'s run.
  FollowCamera(const SnapshotBuilder& builder, double end_s,
               const FollowCameraOptions& options = {});
  /// The camera at `t_s` for a `width_px` x `height_px` panel (kind kPresentation).
  Camera At(double t_s, int width_px, int height_px) const;

 private:
  FollowCameraOptions options_;
  double start_s_ = 0.0;  ///< Time of focus_m_[0] [s].
  double step_s_ = 0.02;
  std::vector<Eigen::Vector2d> focus_m_;  ///< Smoothed focus at t = k * step_s_ [m].
  Eigen::Vector3d offset_m_;              ///< Eye minus focus [m].
};

}  // namespace sideswipe::render
