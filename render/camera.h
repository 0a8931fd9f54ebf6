// Cameras of the renderer, as plain matrices (no GL): an overhead orthographic camera like the
// staged tests' overhead video (image columns along inertial +x, rows along inertial +y, so a
// clockwise heading turns clockwise on screen; a fixed scale in metres per pixel) and a perspective
// camera. World points are inertial (x forward, y right, z down, docs/model.md); a height h above
// the ground is z = -h. Pixel coordinates: column from the left edge, row from the top edge, pixel
// (i, j) covering [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5).
#pragma once

#include <Eigen/Core>

#include "render/frame_snapshot.h"

namespace sideswipe::render {

/// kOverhead: the digitising view (roof markers, 1 m grid); kPerspective: the same scene from an
/// oblique camera; kPresentation: shaded vehicles on a road with a caption
/// (presentation_geometry.h).
enum class ViewKind { kOverhead, kPerspective, kPresentation };

struct Camera {
  ViewKind kind = ViewKind::kOverhead;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        ///< Inertial [m] to eye [m].
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  ///< Eye to clip coordinates.
  int width_px = 0;                                          ///< Viewport width [px].
  int height_px = 0;                                         ///< Viewport height [px].
  /// Ground size of one pixel [m/px] (overhead camera; 0 for perspective).
  double scale_m_per_px = 0.0;

  /// Pixel coordinates (column, row) of inertial point `p_inertial_m` in this viewport.
  Eigen::Vector2d ProjectToPixel(const Eigen::Vector3d& p_inertial_m) const;
};

/// A box on the ground plane [m].
struct GroundBox {
  double min_x_m = 0.0, max_x_m = 0.0, min_y_m = 0.0, max_y_m = 0.0;
  bool empty = true;
  /// Grows the box to hold (x_m, y_m).
  void Add(double x_m, double y_m);
  /// Grows the box to hold both vehicles' footprints of `frame`.
  void AddFootprints(const FrameSnapshot& frame);
};

/// Overhead camera centred on (center_x_m, center_y_m) at `scale_m_per_px`, looking straight down.
/// Throws core::InputError unless the scale and size are positive.
Camera OverheadCamera(double center_x_m, double center_y_m, double scale_m_per_px, int width_px,
                      int height_px);

/// Overhead camera that shows `box` whole with `margin_fraction` of the view spare on each side.
Camera FitOverheadCamera(const GroundBox& box, int width_px, int height_px,
                         double margin_fraction = 0.08);

/// Perspective camera at `eye_inertial_m` looking at `look_at_inertial_m`, vertical field of view
/// `fov_y_rad`, ground normal (up) at the top of the picture.
Camera PerspectiveCamera(const Eigen::Vector3d& eye_inertial_m,
                         const Eigen::Vector3d& look_at_inertial_m, double fov_y_rad, int width_px,
                         int height_px);

/// Perspective camera above and behind the event, on the `side_y_sign` side (-1: the target's left,
/// +1: its right), that shows `box` whole.
Camera FitPerspectiveCamera(const GroundBox& box, double side_y_sign, int width_px, int height_px);

}  // namespace sideswipe::render
