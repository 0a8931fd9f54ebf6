// The 3-D vehicle: see vehicle_body.h for the model and its sources.
#include "scenes/vehicle_body.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/body_velocity.h"
#include "core/errors.h"
#include "core/units.h"
#include "scenes/lateral_tire_solver.h"

namespace sideswipe::scenes {
namespace {

/// The suspension may extend or compress by this fraction of its rest length [-].
constexpr double kTravelFraction = 0.9;
/// Cap on a wheel's suspension force, in multiples of its static load (Bullet's default cap of
/// 6000 N would cut the load of a loaded wheel) [-].
constexpr double kMaxLoadFactor = 20.0;

void Check(bool ok, const core::VehicleParams& p, const std::string& what) {
  if (!ok) throw core::InputError(p.source_file + ": " + what);
}

}  // namespace

void* GroundOnlyRaycaster::castRay(const btVector3& from, const btVector3& to,
                                   btVehicleRaycasterResult& result) {
  // The ground is a btStaticPlaneShape: the ray meets the plane n.x = c (world) analytically,
  // which is what rayTestSingle would compute, without its triangle walk.
  const auto* plane = static_cast<const btStaticPlaneShape*>(ground_.getCollisionShape());
  const btTransform& tf = ground_.getWorldTransform();
  const btVector3 normal = tf.getBasis() * plane->getPlaneNormal();
  const double constant = plane->getPlaneConstant() + normal.dot(tf.getOrigin());
  const double from_height = normal.dot(from) - constant;
  const double to_height = normal.dot(to) - constant;
  if (!(from_height >= 0.0 && to_height < 0.0)) return nullptr;
  const double fraction = from_height / (from_height - to_height);
  result.m_hitPointInWorld = from + (to - from) * fraction;
  result.m_hitNormalInWorld = normal;
  result.m_distFraction = fraction;
  return const_cast<btCollisionObject*>(&ground_);
}

SceneVehicle::SceneVehicle(PhysicsWorld& world, const core::VehicleParams& p,
                           const SuspensionTuning& suspension, double mu_tire,
                           const analytic::PlanarBodyState& start,
                           const std::optional<ExtendedCorner>& corner, double rolling_c_rr)
    : world_(world), params_(p) {
  Check(suspension.frequency_hz > 0.0, p, "suspension frequency must be positive");
  Check(p.wheel_radius_m < p.cg_height_m, p, "wheel_radius_m must be below cg_height_m");
  const double g = -world.world().getGravity().y();
  const double a = p.cg_to_front_axle_m, b = p.CgToRearAxle_m(), L = p.wheelbase_m;

  // Chassis: the box spans [RearX, FrontX] x [-w/2, w/2] x [clearance, clearance + body height]
  // (grown out to an extended corner); its centre relative to the CG (chassis local X forward,
  // Y up, Z right).
  double front_x = p.FrontX_m(), rear_x = p.RearX_m();
  double right_y = 0.5 * p.width_m, left_y = -0.5 * p.width_m;
  if (corner) {
    front_x = std::max(front_x, corner->corner_x_m);
    rear_x = std::min(rear_x, corner->corner_x_m);
    right_y = std::max(right_y, corner->corner_y_m);
    left_y = std::min(left_y, corner->corner_y_m);
  }
  const double half_length = 0.5 * (front_x - rear_x), half_width = 0.5 * (right_y - left_y);
  const double half_height = 0.5 * p.body_height_m;
  const double box_x = 0.5 * (front_x + rear_x), box_z = 0.5 * (right_y + left_y);
  const double box_y = p.ground_clearance_m + half_height - p.cg_height_m;
  box_ = std::make_unique<btBoxShape>(btVector3(half_length, half_height, half_width));
  chassis_ = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false, 1);
  chassis_->addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(box_x, box_y, box_z)),
                          box_.get());
  const btVector3 inertia(p.roll_inertia_kgm2, p.yaw_inertia_kgm2, p.pitch_inertia_kgm2);
  btRigidBody::btRigidBodyConstructionInfo info(p.mass_kg, nullptr, chassis_.get(), inertia);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  info.m_friction = 0.0;
  body_ = std::make_unique<btRigidBody>(info);
  body_->setWorldTransform(btTransform(HeadingToBullet(start.psi_rad),
                                       RigToBullet(start.x_m, start.y_m, -p.cg_height_m)));
  const core::PlanarVector v0 = core::BodyToInertial(start.psi_rad, start.u_mps, start.v_mps);
  body_->setLinearVelocity(RigToBullet(v0.x, v0.y, 0.0));
  body_->setAngularVelocity(RigToBullet(0.0, 0.0, start.r_radps));
  world.AddBody(*body_);

  // Raycast suspension: hard points at CG height above each wheel; at rest the spring is
  // compressed by g / omega^2, the wheel centre is one radius above the ground.
  raycaster_ = std::make_unique<GroundOnlyRaycaster>(world.ground());
  btRaycastVehicle::btVehicleTuning tuning;
  auto vehicle = std::make_unique<CoulombGripVehicle>(tuning, body_.get(), raycaster_.get());
  vehicle->set_rolling_resistance(rolling_c_rr);
  vehicle->set_roll_centres(suspension.roll_centre_front_m, suspension.roll_centre_rear_m);
  vehicle_ = std::move(vehicle);
  // Right index 0 picks the axle column of the wheel basis; up index 1 is the chassis' Y (up).
  // The forward index only orients the cosmetic wheel spin and the speed read-out (unused).
  vehicle_->setCoordinateSystem(0, 1, 2);
  const double omega = 2.0 * std::numbers::pi * suspension.frequency_hz;
  const double static_deflection_m = g / (omega * omega);
  const double rest_length_m = p.cg_height_m - p.wheel_radius_m + static_deflection_m;
  const btVector3 down(0.0, -1.0, 0.0), axle(0.0, 0.0, 1.0);
  for (int i = 0; i < 4; ++i) {
    const bool front = i < 2;
    const double side = (i % 2 == 0) ? -1.0 : 1.0;  // left, right
    const double track = front ? p.track_front_m : p.track_rear_m;
    const double x = front ? a : -b;
    static_load_N_[i] = 0.5 * p.mass_kg * g * (front ? b : a) / L;
    const double corner_mass_kg = static_load_N_[i] / g;
    btWheelInfo& w = vehicle_->addWheel(btVector3(x, 0.0, side * 0.5 * track), down, axle,
                                        rest_length_m, p.wheel_radius_m, tuning, front);
    w.m_suspensionStiffness = corner_mass_kg * omega * omega / p.mass_kg;
    const double damping = 2.0 * suspension.damping_ratio * omega * corner_mass_kg / p.mass_kg;
    w.m_wheelsDampingCompression = damping;
    w.m_wheelsDampingRelaxation = damping;
    w.m_frictionSlip = mu_tire;
    w.m_rollInfluence = 1.0;
    w.m_maxSuspensionTravelCm = 100.0 * kTravelFraction * rest_length_m;
    w.m_maxSuspensionForce = kMaxLoadFactor * static_load_N_[i];
    w.m_raycastInfo.m_suspensionLength = rest_length_m - static_deflection_m;
  }
  world.world().addAction(vehicle_.get());
}

SceneVehicle::~SceneVehicle() {
  world_.world().removeAction(vehicle_.get());
  world_.world().removeRigidBody(body_.get());
}

RigVehicleState SceneVehicle::State() const {
  RigVehicleState s;
  const btTransform& tf = body_->getCenterOfMassTransform();
  const btVector3& o = tf.getOrigin();
  s.attitude = AttitudeOf(tf.getBasis());
  const btVector3& v = body_->getLinearVelocity();
  const btVector3& w = body_->getAngularVelocity();
  s.inertial_vx_mps = v.x();
  s.inertial_vy_mps = v.z();
  const core::PlanarVector body_v = core::InertialToBody(s.attitude.psi_rad, v.x(), v.z());
  s.planar = {o.x(), o.z(), s.attitude.psi_rad, body_v.x, body_v.y, -w.y()};
  s.heave_m = o.y() - params_.cg_height_m;
  for (int i = 0; i < vehicle_->getNumWheels(); ++i) {
    const btWheelInfo& wheel = vehicle_->getWheelInfo(i);
    if (wheel.m_raycastInfo.m_isInContact && wheel.m_skidInfo < 1.0) {
      (i < 2 ? s.front_axle_slips : s.rear_axle_slips) = true;
    }
  }
  return s;
}

bool SceneVehicle::StateFinite() const {
  const btTransform& tf = body_->getCenterOfMassTransform();
  const btVector3 forward = tf.getBasis().getColumn(0);
  const btVector3& o = tf.getOrigin();
  const btVector3& v = body_->getLinearVelocity();
  return std::isfinite(o.x()) && std::isfinite(o.y()) && std::isfinite(o.z()) &&
         std::isfinite(forward.x()) && std::isfinite(forward.z()) && std::isfinite(v.x()) &&
         std::isfinite(v.z()) && std::isfinite(body_->getAngularVelocity().y());
}

double SceneVehicle::TotalWheelLoad_N() const {
  double sum = 0.0;
  for (int i = 0; i < vehicle_->getNumWheels(); ++i) {
    sum += vehicle_->getWheelInfo(i).m_wheelsSuspensionForce;
  }
  return sum;
}

}  // namespace sideswipe::scenes
