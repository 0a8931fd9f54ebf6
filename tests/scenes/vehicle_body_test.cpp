// Verifies the 3-D vehicle (scenes/vehicle_body.h, lateral_tire_solver.h): the chassis box sits
// where the vehicle file puts it relative to the CG (0.44 m behind it on the Taurus), the body
// rides level at its CG height, a free-rolling vehicle keeps its speed on flat ground, a steady
// lateral force of half mu_tire*W at the CG moves it sideways less than 2 cm in 1 s and one of
// 1.2 times mu_tire*W makes it slide, and the wheel rays ignore bodies other than the ground.
#include "scenes/vehicle_body.h"

#include <gtest/gtest.h>

#include <string>

#include "core/scenario_loader.h"
#include "core/units.h"

namespace sideswipe::scenes {
namespace {

const std::string kTaurus =
    std::string(SIDESWIPE_SOURCE_DIR) + "/data/vehicles/ford_taurus_1996.toml";
const std::string kSkylark =
    std::string(SIDESWIPE_SOURCE_DIR) + "/data/vehicles/buick_skylark_1996.toml";
constexpr double kStep_s = 0.0005;
const SuspensionTuning kRigid{15.0, 0.7};
/// Steady lateral force test: largest sideways creep of a gripping vehicle in 1 s [m] (issue 5).
constexpr double kGripCreep_m = 0.02;
/// A sliding vehicle under 1.2 mu W moves at least this far in 1 s (0.5*0.2*mu*g*t^2 = 0.59 m
/// at mu = 0.6; the margin covers the load transfer) [m].
constexpr double kSlideDistance_m = 0.3;

/// Pushes `vehicle` along its body's right (+y) with `force_N` at the CG, every step.
void PushSideways(PhysicsWorld& world, SceneVehicle& vehicle, double force_N) {
  world.AddPreTickHook([&vehicle, force_N](double) {
    const btVector3 right = vehicle.body().getCenterOfMassTransform().getBasis().getColumn(2);
    vehicle.body().applyCentralForce(right * force_N);
  });
}

double LateralOffsetAfter(double force_factor, double seconds) {
  const core::VehicleParams p = core::LoadVehicle(kSkylark);
  PhysicsWorld world(kStep_s, core::units::kG_mps2);
  SceneVehicle vehicle(world, p, kRigid, 0.6, analytic::PlanarBodyState{});
  PushSideways(world, vehicle, force_factor * 0.6 * p.mass_kg * core::units::kG_mps2);
  for (int i = 0; i < static_cast<int>(seconds / kStep_s); ++i) world.Step();
  return vehicle.State().planar.y_m;
}

TEST(VehicleBodyTest, ChassisBoxIsOffsetFromTheCg) {
  const core::VehicleParams p = core::LoadVehicle(kTaurus);
  PhysicsWorld world(kStep_s, core::units::kG_mps2);
  SceneVehicle vehicle(world, p, kRigid, 0.6, analytic::PlanarBodyState{});
  const auto* compound = static_cast<const btCompoundShape*>(vehicle.body().getCollisionShape());
  ASSERT_EQ(compound->getNumChildShapes(), 1);
  const btVector3 centre = compound->getChildTransform(0).getOrigin();
  EXPECT_NEAR(centre.x(), 0.5 * (p.FrontX_m() + p.RearX_m()), 1e-12);
  EXPECT_NEAR(centre.x(), -0.441, 0.001);  // issue 5: about 0.44 m behind the CG
  EXPECT_NEAR(vehicle.body().getInvMass(), 1.0 / p.mass_kg, 1e-15);
  const btVector3 inverse_inertia = vehicle.body().getInvInertiaDiagLocal();
  EXPECT_NEAR(1.0 / inverse_inertia.x(), p.roll_inertia_kgm2, 1e-9);
  EXPECT_NEAR(1.0 / inverse_inertia.y(), p.yaw_inertia_kgm2, 1e-9);
  EXPECT_NEAR(1.0 / inverse_inertia.z(), p.pitch_inertia_kgm2, 1e-9);
}

TEST(VehicleBodyTest, RidesLevelAtItsCgHeightAndCarriesItsWeight) {
  const core::VehicleParams p = core::LoadVehicle(kTaurus);
  for (const SuspensionTuning& tuning : {kRigid, SuspensionTuning{1.5, 0.3}}) {
    PhysicsWorld world(kStep_s, core::units::kG_mps2);
    SceneVehicle vehicle(world, p, tuning, 0.6, analytic::PlanarBodyState{});
    for (int i = 0; i < 2000; ++i) world.Step();
    const RigVehicleState s = vehicle.State();
    EXPECT_NEAR(s.heave_m, 0.0, 0.002) << tuning.frequency_hz << " Hz";
    EXPECT_NEAR(s.attitude.pitch_rad, 0.0, 1e-3);
    EXPECT_NEAR(s.attitude.roll_rad, 0.0, 1e-6);
    EXPECT_NEAR(vehicle.TotalWheelLoad_N(), p.mass_kg * core::units::kG_mps2,
                0.01 * p.mass_kg * core::units::kG_mps2);
  }
}

TEST(VehicleBodyTest, FreeRollingVehicleKeepsItsSpeed) {
  const core::VehicleParams p = core::LoadVehicle(kTaurus);
  PhysicsWorld world(kStep_s, core::units::kG_mps2);
  analytic::PlanarBodyState start;
  start.psi_rad = 0.3;
  start.u_mps = 10.0;
  SceneVehicle vehicle(world, p, SuspensionTuning{1.5, 0.3}, 0.6, start);
  for (int i = 0; i < 4000; ++i) world.Step();
  const RigVehicleState s = vehicle.State();
  EXPECT_NEAR(s.planar.u_mps, 10.0, 1e-6);  // no rolling resistance, no brake
  EXPECT_NEAR(s.planar.v_mps, 0.0, 1e-6);
  EXPECT_NEAR(s.planar.psi_rad, 0.3, 1e-9);
  EXPECT_NEAR(s.planar.x_m, 2.0 * 10.0 * std::cos(0.3), 1e-4);
}

TEST(VehicleBodyTest, HalfTheTireLimitDoesNotMoveItSideways) {
  EXPECT_LT(std::abs(LateralOffsetAfter(0.5, 1.0)), kGripCreep_m);
}

TEST(VehicleBodyTest, MoreThanTheTireLimitMakesItSlide) {
  EXPECT_GT(LateralOffsetAfter(1.2, 1.0), kSlideDistance_m);
}

TEST(VehicleBodyTest, WheelRaysSeeOnlyTheGround) {
  // A second body right under the chassis is not ground: the wheels ignore it.
  const core::VehicleParams p = core::LoadVehicle(kTaurus);
  PhysicsWorld world(kStep_s, core::units::kG_mps2);
  SceneVehicle vehicle(world, p, kRigid, 0.6, analytic::PlanarBodyState{});
  btBoxShape slab(btVector3(3.0, 0.05, 2.0));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, &slab);
  btRigidBody obstacle(info);
  obstacle.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0.1, 0)));
  world.world().addRigidBody(&obstacle);
  for (int i = 0; i < 1000; ++i) world.Step();
  EXPECT_NEAR(vehicle.State().heave_m, 0.0, 0.002);
  world.world().removeRigidBody(&obstacle);
}

}  // namespace
}  // namespace sideswipe::scenes
