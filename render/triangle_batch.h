// A list of coloured triangles, the one thing the drawing code hands to GL: positions as floats
// (inertial metres for the scene, pixels for the HUD) and 8-bit RGBA colours per vertex. Building
// geometry needs no GL, so it can be tested and timed alone.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "render/frame_snapshot.h"

namespace sideswipe::render {

/// One vertex: position and colour (16 bytes, the layout glVertexPointer/glColorPointer read).
struct Vertex {
  float x, y, z;
  std::uint8_t r, g, b, a;
};

class TriangleBatch {
 public:
  /// Appends triangle (p0, p1, p2) in `color` with opacity `alpha` (255 opaque).
  void AddTriangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                   Rgb8 color, std::uint8_t alpha = 255) {
    for (const Eigen::Vector3d* p : {&p0, &p1, &p2}) {
      vertices_.push_back({static_cast<float>(p->x()), static_cast<float>(p->y()),
                           static_cast<float>(p->z()), color.r, color.g, color.b, alpha});
    }
  }
  /// Appends triangle (p0, p1, p2) with a colour per vertex (GL interpolates between them).
  void AddShadedTriangle(const Eigen::Vector3d& p0, Rgb8 c0, const Eigen::Vector3d& p1, Rgb8 c1,
                         const Eigen::Vector3d& p2, Rgb8 c2, std::uint8_t alpha = 255) {
    const std::pair<const Eigen::Vector3d*, Rgb8> corners[3] = {{&p0, c0}, {&p1, c1}, {&p2, c2}};
    for (const auto& corner : corners) {
      const Eigen::Vector3d& p = *corner.first;
      const Rgb8 c = corner.second;
      vertices_.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                           static_cast<float>(p.z()), c.r, c.g, c.b, alpha});
    }
  }
  /// Appends the quad p0-p1-p2-p3 (convex, in order) as two triangles.
  void AddQuad(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
               const Eigen::Vector3d& p3, Rgb8 color, std::uint8_t alpha = 255) {
    AddTriangle(p0, p1, p2, color, alpha);
    AddTriangle(p0, p2, p3, color, alpha);
  }
  const std::vector<Vertex>& vertices() const { return vertices_; }
  bool empty() const { return vertices_.empty(); }
  void clear() { vertices_.clear(); }
  void reserve(std::size_t n) { vertices_.reserve(n); }

 private:
  std::vector<Vertex> vertices_;
};

}  // namespace sideswipe::render
