// One vehicle of the 3-D scene: a chassis box of the vehicle's length and width and a body height,
// placed so that the rigid body's origin is the CG of the vehicle file (a compound shape offsets
// the box: on the Taurus its centre is 0.44 m behind the CG), with its mass and a diagonal inertia
// tensor (roll, yaw, pitch inertia of the vehicle file), riding on a btRaycastVehicle: four wheels
// at the real track and wheelbase, no engine force or brake, lateral tire force limited by mu_tire
// times the wheel's current load (Bullet's friction slip), rolling resistance c_rr times that load
// when the scene asks for it (lateral_tire_solver.h), the tire forces applied at the ground (roll
// influence 1).
// Suspension: each wheel's spring carries its static share of the weight (front W*b/(2L), rear
// W*a/(2L)) at natural frequency f, so k_i = m_i (2 pi f)^2 with m_i = load_i / g and every wheel
// (the lateral tire forces reach the body at each axle's roll-centre height, SuspensionTuning)
// deflects g / (2 pi f)^2 at rest (the body rides level); damping c_i = 2 zeta (2 pi f) m_i.
// btRaycastVehicle takes both per unit chassis mass. The wheel rays see only the ground plane.
// Frames: bullet_frames.h (chassis local X forward, Y up, Z right).
#pragma once

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <optional>

#include "analytic/contact_geometry.h"
#include "core/vehicle.h"
#include "scenes/bullet_frames.h"
#include "scenes/physics_world.h"

namespace sideswipe::scenes {

/// Wheel rays that hit only the ground plane, never the other car (docs/toolchain.md).
class GroundOnlyRaycaster : public btVehicleRaycaster {
 public:
  explicit GroundOnlyRaycaster(const btCollisionObject& ground) : ground_(ground) {}
  void* castRay(const btVector3& from, const btVector3& to,
                btVehicleRaycasterResult& result) override;

 private:
  const btCollisionObject& ground_;
};

/// Suspension of one vehicle.
struct SuspensionTuning {
  double frequency_hz = 1.5;   ///< Heave natural frequency of each corner [Hz], > 0.
  double damping_ratio = 0.3;  ///< Damping ratio [-], >= 0.
  /// Height above ground at which each axle's lateral tire force reaches the body: its roll
  /// centre (lateral_tire_solver.h) [m]; 0: at the wheels' ground contact.
  double roll_centre_front_m = 0.0;
  double roll_centre_rear_m = 0.0;
};

/// The vehicle's state in the rig's frames.
struct RigVehicleState {
  analytic::PlanarBodyState planar;  ///< x, y, psi, u, v, r (rig inertial / body frames).
  RigAttitude attitude;              ///< psi, pitch, roll.
  double heave_m = 0.0;              ///< CG rise above its static height [m].
  double inertial_vx_mps = 0.0;      ///< Rig inertial x velocity of the CG [m/s].
  double inertial_vy_mps = 0.0;      ///< Rig inertial y velocity of the CG [m/s].
  bool front_axle_slips = false;     ///< A front wheel is at its friction limit.
  bool rear_axle_slips = false;      ///< A rear wheel is at its friction limit.
};

/// A striking corner that sticks out of the body (the M-series corner, extended 0.20 m forward
/// and outboard): the chassis box is grown at that end and on that side until its corner is the
/// extended corner. Only the corner region ever touches the target (the box's other edges stay
/// far behind the struck side at a 15 degree approach), so this is the planar model's one corner.
struct ExtendedCorner {
  double corner_x_m = 0.0;  ///< Body-frame x of the extended corner [m].
  double corner_y_m = 0.0;  ///< Body-frame y of the extended corner (right +) [m].
};

class SceneVehicle {
 public:
  /// Builds the vehicle at rest height, level, at planar pose and velocity `start` (rig frames),
  /// and adds it to `world`. `mu_tire` is the tire-ground friction coefficient [-]. With
  /// `corner`, the chassis box reaches out to that extended corner. `rolling_c_rr` is the
  /// rolling-resistance coefficient [-] (0: free rolling).
  SceneVehicle(PhysicsWorld& world, const core::VehicleParams& params,
               const SuspensionTuning& suspension, double mu_tire,
               const analytic::PlanarBodyState& start,
               const std::optional<ExtendedCorner>& corner = std::nullopt,
               double rolling_c_rr = 0.0);
  ~SceneVehicle();
  SceneVehicle(const SceneVehicle&) = delete;
  SceneVehicle& operator=(const SceneVehicle&) = delete;

  btRigidBody& body() { return *body_; }
  const btRigidBody& body() const { return *body_; }
  btRaycastVehicle& raycast_vehicle() { return *vehicle_; }
  const core::VehicleParams& params() const { return params_; }

  /// Current state in the rig's frames.
  RigVehicleState State() const;
  /// True while the rigid body's pose and velocities are finite numbers (what State() is made
  /// of), without State()'s angles.
  bool StateFinite() const;
  /// Sum of the wheels' suspension forces [N].
  double TotalWheelLoad_N() const;
  /// Static load of wheel `index` (0, 1 front left/right; 2, 3 rear left/right) [N].
  double StaticWheelLoad_N(int index) const { return static_load_N_[index]; }

 private:
  PhysicsWorld& world_;
  core::VehicleParams params_;
  double static_load_N_[4] = {0, 0, 0, 0};
  std::unique_ptr<btBoxShape> box_;
  std::unique_ptr<btCompoundShape> chassis_;
  std::unique_ptr<btRigidBody> body_;
  std::unique_ptr<GroundOnlyRaycaster> raycaster_;
  std::unique_ptr<btRaycastVehicle> vehicle_;
};

}  // namespace sideswipe::scenes
