// Frames of the scene3d model (the Bullet engine's axes) and their conversion to the rig's frames
// (docs/model.md "Frames and signs"). Bullet works y-up; the rig is x forward, y right, z down (SAE).
// The mapping used everywhere in scenes/, for the inertial frame and for each chassis' body frame
// alike:
//   Bullet (X, Y, Z) = rig (x, -z, y),   rig (x, y, z) = Bullet (X, Z, -Y).
// It is right-handed (x cross -z = y), so a rig heading psi (clockwise from above, x toward y) is a
// Bullet rotation of -psi about +Y. A chassis' local axes are X forward, Y up, Z right.
// The rig's inertial origin is the target's initial CG projected on the ground: Bullet's origin is
// on the ground plane (Y = 0) below it.
#pragma once

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

#include <cmath>

namespace sideswipe::scenes {

/// Bullet vector of a rig vector (x forward, y right, z down).
inline btVector3 RigToBullet(double x, double y, double z) { return btVector3(x, -z, y); }

/// Bullet orientation of a level body at rig heading `psi_rad`.
inline btQuaternion HeadingToBullet(double psi_rad) {
  return btQuaternion(btVector3(0.0, 1.0, 0.0), -psi_rad);
}

/// Euler angles of a body in the rig's convention (SAE z-y-x: yaw, pitch, roll).
struct RigAttitude {
  double psi_rad = 0.0;    ///< Heading, clockwise from above positive [rad].
  double pitch_rad = 0.0;  ///< Nose up positive [rad].
  double roll_rad = 0.0;   ///< Right side down positive [rad].
};

/// Attitude of a chassis whose local-to-world rotation is `basis`.
inline RigAttitude AttitudeOf(const btMatrix3x3& basis) {
  const btVector3 forward = basis.getColumn(0);
  const btVector3 up = basis.getColumn(1);
  const btVector3 right = basis.getColumn(2);
  RigAttitude a;
  a.psi_rad = std::atan2(forward.z(), forward.x());
  a.pitch_rad = std::asin(std::fmax(-1.0, std::fmin(1.0, forward.y())));
  a.roll_rad = std::atan2(-right.y(), up.y());
  return a;
}

}  // namespace sideswipe::scenes
