// Verifies the Bullet world wrapper: Bullet is the double-precision build (a precision mismatch
// between headers and library links and then computes nonsense, docs/toolchain.md), and a box dropped
// on the ground comes to rest at its half height; pre-tick hooks run once per step.
#include "scenes/physics_world.h"

#include <gtest/gtest.h>

#include "core/units.h"

namespace sideswipe::scenes {
namespace {

/// Resting height error allowed: Bullet's contact slop lets a resting box sink a few mm [m].
constexpr double kRestTolerance_m = 0.005;

TEST(PhysicsWorldTest, BulletIsDoublePrecision) {
  static_assert(sizeof(btScalar) == sizeof(double), "Bullet headers are not double precision");
  // A value a float cannot hold survives a round trip through Bullet's vector math.
  const btVector3 v(1.0 + 1e-12, 0.0, 0.0);
  EXPECT_NE((v * 2.0).x() - 2.0, 0.0);
}

TEST(PhysicsWorldTest, DroppedBoxRestsAtItsHalfHeight) {
  PhysicsWorld world(0.001, core::units::kG_mps2);
  const double half_height_m = 0.25;
  btBoxShape shape(btVector3(0.5, half_height_m, 0.4));
  btVector3 inertia;
  shape.calculateLocalInertia(10.0, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(10.0, nullptr, &shape, inertia);
  btRigidBody box(info);
  box.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0.0, 1.0, 0.0)));
  world.AddBody(box);
  for (int i = 0; i < 3000; ++i) world.Step();
  EXPECT_NEAR(box.getCenterOfMassPosition().y(), half_height_m, kRestTolerance_m);
  EXPECT_LT(box.getLinearVelocity().length(), 1e-3);
  EXPECT_NEAR(world.time_s(), 3.0, 1e-12);
  world.world().removeRigidBody(&box);
}

TEST(PhysicsWorldTest, PreTickHooksRunOncePerStep) {
  PhysicsWorld world(0.0005, core::units::kG_mps2);
  int calls = 0;
  double seen_step_s = 0.0;
  world.AddPreTickHook([&](double dt) {
    ++calls;
    seen_step_s = dt;
  });
  for (int i = 0; i < 10; ++i) world.Step();
  EXPECT_EQ(calls, 10);
  EXPECT_DOUBLE_EQ(seen_step_s, 0.0005);
}

}  // namespace
}  // namespace sideswipe::scenes
