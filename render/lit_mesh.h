// Flat-shaded triangles for the presentation view: each face's colour is its paint lit by one
// distant sun, Lambert's cosine law plus an ambient share, c = albedo * (ambient + diffuse *
// max(0, n . l)) (docs/rendering.md "Lighting"). The shading is computed here, per face, when the
// geometry is built, so the GL path stays the unlit vertex-colour one. Normals come from the
// triangle's corners; a hint says which way is outside, so winding does not matter.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/frame_snapshot.h"
#include "render/triangle_batch.h"

namespace sideswipe::render {

struct Lighting {
  /// Unit vector toward the sun, inertial (x forward, y right, z down): high, behind and left.
  Eigen::Vector3d to_sun_inertial = Eigen::Vector3d(-0.35, -0.40, -0.85).normalized();
  double ambient = 0.45;  ///< Share of the paint seen in shadow [-].
  double diffuse = 0.60;  ///< Share added by the sun on a face turned straight to it [-].
};

/// `albedo` lit on a face with outward unit normal `normal_inertial`.
Rgb8 LitColor(Rgb8 albedo, const Eigen::Vector3d& normal_inertial, const Lighting& lighting);

/// Appends lit faces to a batch.
class LitMesh {
 public:
  LitMesh(TriangleBatch& out, const Lighting& lighting) : out_(out), lighting_(lighting) {}

  /// A flat convex polygon (corners in order), lit with its normal turned toward `outward`.
  void Polygon(const std::vector<Eigen::Vector3d>& corners, Rgb8 albedo,
               const Eigen::Vector3d& outward);
  void Quad(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
            const Eigen::Vector3d& p3, Rgb8 albedo, const Eigen::Vector3d& outward);
  /// An unlit quad (lamps, markings): its own colour whatever the light.
  void Emissive(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                const Eigen::Vector3d& p3, Rgb8 color) {
    out_.AddQuad(p0, p1, p2, p3, color);
  }
  TriangleBatch& batch() { return out_; }
  const Lighting& lighting() const { return lighting_; }

 private:
  TriangleBatch& out_;
  const Lighting& lighting_;
};

}  // namespace sideswipe::render
