// Lambert + ambient face shading (see lit_mesh.h).
#include "render/lit_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sideswipe::render {

Rgb8 LitColor(Rgb8 albedo, const Eigen::Vector3d& normal_inertial, const Lighting& lighting) {
  const double k = lighting.ambient +
                   lighting.diffuse * std::max(0.0, normal_inertial.dot(lighting.to_sun_inertial));
  auto channel = [k](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * k), 0L, 255L));
  };
  return {channel(albedo.r), channel(albedo.g), channel(albedo.b)};
}

void LitMesh::Polygon(const std::vector<Eigen::Vector3d>& corners, Rgb8 albedo,
                      const Eigen::Vector3d& outward) {
  if (corners.size() < 3) return;
  // Newell's normal: robust for any planar polygon, whichever corners are close together.
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < corners.size(); ++i) {
    n += corners[i].cross(corners[(i + 1) % corners.size()]);
  }
  const double length = n.norm();
  if (!(length > 1e-12)) return;
  n /= length;
  if (n.dot(outward) < 0.0) n = -n;
  const Rgb8 c = LitColor(albedo, n, lighting_);
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
    out_.AddTriangle(corners[0], corners[i], corners[i + 1], c);
  }
}

void LitMesh::Quad(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                   const Eigen::Vector3d& p3, Rgb8 albedo, const Eigen::Vector3d& outward) {
  Polygon({p0, p1, p2, p3}, albedo, outward);
}

}  // namespace sideswipe::render
