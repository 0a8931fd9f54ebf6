// Camera matrices (see camera.h): gluLookAt / glOrtho / gluPerspective conventions, column vectors.
#include "render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"

namespace sideswipe::render {
namespace {

/// Height of the overhead camera above the ground [m]; only sets the depth range.
constexpr double kOverheadEyeHeight_m = 50.0;

void CheckSize(double scale, int width_px, int height_px) {
  if (!(scale > 0.0) || width_px <= 0 || height_px <= 0) {
    throw core::InputError("camera",
                           std::to_string(width_px) + "x" + std::to_string(height_px) + " px at " +
                               std::to_string(scale),
                           "a positive size and scale");
  }
}

}  // namespace

Eigen::Vector2d Camera::ProjectToPixel(const Eigen::Vector3d& p_inertial_m) const {
  const Eigen::Vector4d clip = projection * view * p_inertial_m.homogeneous();
  const double x_ndc = clip.x() / clip.w();
  const double y_ndc = clip.y() / clip.w();
  return {0.5 * (x_ndc + 1.0) * width_px, 0.5 * (1.0 - y_ndc) * height_px};
}

void GroundBox::Add(double x_m, double y_m) {
  if (empty) {
    min_x_m = max_x_m = x_m;
    min_y_m = max_y_m = y_m;
    empty = false;
    return;
  }
  min_x_m = std::min(min_x_m, x_m);
  max_x_m = std::max(max_x_m, x_m);
  min_y_m = std::min(min_y_m, y_m);
  max_y_m = std::max(max_y_m, y_m);
}

void GroundBox::AddFootprints(const FrameSnapshot& frame) {
  for (const VehicleSnapshot* v : {&frame.bullet, &frame.target}) {
    const double c = std::cos(v->psi_rad);
    const double s = std::sin(v->psi_rad);
    for (double bx : {v->front_x_m, v->rear_x_m}) {
      for (double by : {-0.5 * v->width_m, 0.5 * v->width_m}) {
        Add(v->x_m + c * bx - s * by, v->y_m + s * bx + c * by);
      }
    }
  }
}

Camera OverheadCamera(double center_x_m, double center_y_m, double scale_m_per_px, int width_px,
                      int height_px) {
  CheckSize(scale_m_per_px, width_px, height_px);
  Camera camera;
  camera.kind = ViewKind::kOverhead;
  camera.width_px = width_px;
  camera.height_px = height_px;
  camera.scale_m_per_px = scale_m_per_px;
  // Eye x along inertial x, eye y along inertial -y (screen up), eye z up (-z inertial).
  camera.view << 1, 0, 0, -center_x_m,  //
      0, -1, 0, center_y_m,             //
      0, 0, -1, -kOverheadEyeHeight_m,  //
      0, 0, 0, 1;
  const double half_w_m = 0.5 * width_px * scale_m_per_px;
  const double half_h_m = 0.5 * height_px * scale_m_per_px;
  const double near_m = 1.0;
  const double far_m = 2.0 * kOverheadEyeHeight_m;
  camera.projection << 1.0 / half_w_m, 0, 0, 0,                             //
      0, 1.0 / half_h_m, 0, 0,                                              //
      0, 0, -2.0 / (far_m - near_m), -(far_m + near_m) / (far_m - near_m),  //
      0, 0, 0, 1;
  return camera;
}

Camera FitOverheadCamera(const GroundBox& box, int width_px, int height_px,
                         double margin_fraction) {
  CheckSize(1.0, width_px, height_px);
  const double span_x_m = std::max(box.max_x_m - box.min_x_m, 1.0);
  const double span_y_m = std::max(box.max_y_m - box.min_y_m, 1.0);
  const double usable = std::max(1.0 - 2.0 * margin_fraction, 0.1);
  const double scale = std::max(span_x_m / (usable * width_px), span_y_m / (usable * height_px));
  return OverheadCamera(0.5 * (box.min_x_m + box.max_x_m), 0.5 * (box.min_y_m + box.max_y_m), scale,
                        width_px, height_px);
}

Camera PerspectiveCamera(const Eigen::Vector3d& eye_inertial_m,
                         const Eigen::Vector3d& look_at_inertial_m, double fov_y_rad, int width_px,
                         int height_px) {
  CheckSize(fov_y_rad, width_px, height_px);
  Camera camera;
  camera.kind = ViewKind::kPerspective;
  camera.width_px = width_px;
  camera.height_px = height_px;
  const Eigen::Vector3d up(0.0, 0.0, -1.0);
  const Eigen::Vector3d f = (look_at_inertial_m - eye_inertial_m).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  camera.view.setIdentity();
  camera.view.block<1, 3>(0, 0) = s.transpose();
  camera.view.block<1, 3>(1, 0) = u.transpose();
  camera.view.block<1, 3>(2, 0) = -f.transpose();
  camera.view(0, 3) = -s.dot(eye_inertial_m);
  camera.view(1, 3) = -u.dot(eye_inertial_m);
  camera.view(2, 3) = f.dot(eye_inertial_m);
  const double aspect = static_cast<double>(width_px) / height_px;
  const double g = 1.0 / std::tan(0.5 * fov_y_rad);
  const double near_m = 0.5;
  const double far_m = 300.0;
  camera.projection.setZero();
  camera.projection(0, 0) = g / aspect;
  camera.projection(1, 1) = g;
  camera.projection(2, 2) = (far_m + near_m) / (near_m - far_m);
  camera.projection(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  camera.projection(3, 2) = -1.0;
  return camera;
}

Camera FitPerspectiveCamera(const GroundBox& box, double side_y_sign, int width_px, int height_px) {
  const double fov_y_rad = 40.0 * M_PI / 180.0;
  const Eigen::Vector3d center(0.5 * (box.min_x_m + box.max_x_m), 0.5 * (box.min_y_m + box.max_y_m),
                               -0.5);
  const double span_m = std::max({box.max_x_m - box.min_x_m, box.max_y_m - box.min_y_m, 3.0});
  const double aspect = std::max(static_cast<double>(width_px) / height_px, 0.5);
  const double distance_m = 0.5 * span_m / std::tan(0.5 * fov_y_rad) / std::min(aspect, 1.0);
  // Behind the target's rear, out on the chosen side, looking down at about 35 degrees.
  const Eigen::Vector3d direction =
      Eigen::Vector3d(-0.8, 0.45 * (side_y_sign < 0 ? -1.0 : 1.0), -0.6).normalized();
  return PerspectiveCamera(center + distance_m * direction, center, fov_y_rad, width_px, height_px);
}

}  // namespace sideswipe::render
