// The one rotation between a vehicle's body frame and the rig's inertial frame in the plane
// (docs/model.md "Frames and signs": x forward, y right in the body; psi the heading from the
// inertial X axis): inertial = R(psi) body, body = R(psi)^T inertial. Used for velocities (u, v)
// and for any other planar vector (accelerations, forces).
#pragma once

#include <cmath>

namespace sideswipe::core {

/// A planar vector's two components in one frame.
struct PlanarVector {
  double x = 0.0;
  double y = 0.0;
};

/// R(psi) (u, v) with the heading's cosine and sine already known.
inline PlanarVector BodyToInertial(double cos_psi, double sin_psi, double u, double v) {
  return {cos_psi * u - sin_psi * v, sin_psi * u + cos_psi * v};
}
/// R(psi) (u, v): body components at heading `psi_rad` to inertial ones.
inline PlanarVector BodyToInertial(double psi_rad, double u, double v) {
  return BodyToInertial(std::cos(psi_rad), std::sin(psi_rad), u, v);
}
/// R(psi)^T (x, y): inertial components to body ones at heading `psi_rad`.
inline PlanarVector InertialToBody(double psi_rad, double x, double y) {
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  return {c * x + s * y, -s * x + c * y};
}

}  // namespace sideswipe::core
