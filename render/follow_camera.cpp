// The follow camera (see follow_camera.h).
#include "render/follow_camera.h"

#include <algorithm>
#include <cmath>

namespace sideswipe::render {

FollowCamera::FollowCamera(const SnapshotBuilder& builder, double end_s,
                           const FollowCameraOptions& options)
    : options_(options), start_s_(builder.StartTime_s()) {
  const int n =
      std::max(1, static_cast<int>(std::ceil(std::max(end_s - start_s_, 0.0) / step_s_))) + 1;
  std::vector<Eigen::Vector2d> raw;
  raw.reserve(n);
  double longest_m = 0.0;
  RoadSnapshot road;
  for (int k = 0; k < n; ++k) {
    const FrameSnapshot f = builder.At(start_s_ + k * step_s_);
    raw.emplace_back(0.5 * (f.bullet.x_m + f.target.x_m), 0.5 * (f.bullet.y_m + f.target.y_m));
    longest_m = std::max({longest_m, f.bullet.length_m, f.target.length_m});
    road = f.road;
  }
  // Gaussian smoothing, renormalised at the ends of the run.
  const double sigma = std::max(options.smoothing_s, 1e-3) / step_s_;
  const int reach = static_cast<int>(std::ceil(3.0 * sigma));
  focus_m_.resize(n);
  for (int k = 0; k < n; ++k) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double weight = 0.0;
    for (int j = std::max(0, k - reach); j <= std::min(n - 1, k + reach); ++j) {
      const double w = std::exp(-0.5 * (j - k) * (j - k) / (sigma * sigma));
      sum += w * raw[j];
      weight += w;
    }
    focus_m_[k] = sum / weight;
  }
  const double distance_m = options.distance_m > 0.0 ? options.distance_m : 2.8 * longest_m;
  const double el = options.elevation_deg * M_PI / 180.0;
  const double az = options.azimuth_deg * M_PI / 180.0;
  const double side = road.struck_side_sign < 0 ? -1.0 : 1.0;
  const Eigen::Vector2d along(std::cos(road.heading_rad), std::sin(road.heading_rad));
  const Eigen::Vector2d right(-std::sin(road.heading_rad), std::cos(road.heading_rad));
  const Eigen::Vector2d ground =
      distance_m * std::cos(el) * (std::cos(az) * along + side * std::sin(az) * right);
  offset_m_ = Eigen::Vector3d(ground.x(), ground.y(), -distance_m * std::sin(el));
}

Camera FollowCamera::At(double t_s, int width_px, int height_px) const {
  const double u =
      std::clamp((t_s - start_s_) / step_s_, 0.0, static_cast<double>(focus_m_.size() - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(u), focus_m_.size() - 1);
  const std::size_t j = std::min(i + 1, focus_m_.size() - 1);
  const Eigen::Vector2d f = focus_m_[i] + (u - i) * (focus_m_[j] - focus_m_[i]);
  const Eigen::Vector3d focus(f.x(), f.y(), -options_.focus_height_m);
  Camera camera = PerspectiveCamera(focus + offset_m_, focus, options_.fov_y_deg * M_PI / 180.0,
                                    width_px, height_px);
  camera.kind = ViewKind::kPresentation;
  return camera;
}

}  // namespace sideswipe::render
