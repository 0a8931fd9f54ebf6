// The Bullet world wrapper: see physics_world.h.
#include "scenes/physics_world.h"

namespace sideswipe::scenes {
namespace {

/// Friction of the ground against bodies that touch it (the dropped box; the vehicles touch it
/// only through their wheel rays) [-].
constexpr double kGroundFriction = 0.8;

}  // namespace

bool PairResponseDispatcher::needsResponse(const btCollisionObject* body0,
                                           const btCollisionObject* body1) {
  if (IsPair(body0, body1)) return false;
  return btCollisionDispatcher::needsResponse(body0, body1);
}

bool PairResponseDispatcher::needsCollision(const btCollisionObject* body0,
                                            const btCollisionObject* body1) {
  if (IsPair(body0, body1) && !processing_pair_) return false;
  return btCollisionDispatcher::needsCollision(body0, body1);
}

void PairResponseDispatcher::ProcessPair(btCollisionWorld& world) {
  if (!a_ || !b_ || !a_->getBroadphaseHandle() || !b_->getBroadphaseHandle()) return;
  // findPair only reads the proxies (it takes them non-const).
  btBroadphasePair* pair =
      world.getPairCache()->findPair(const_cast<btBroadphaseProxy*>(a_->getBroadphaseHandle()),
                                     const_cast<btBroadphaseProxy*>(b_->getBroadphaseHandle()));
  if (!pair) return;
  processing_pair_ = true;
  getNearCallback()(*pair, *this, world.getDispatchInfo());
  processing_pair_ = false;
}

PhysicsWorld::PhysicsWorld(double time_step_s, double gravity_mps2)
    : time_step_s_(time_step_s),
      config_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<PairResponseDispatcher>(config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                       solver_.get(), config_.get())) {
  world_->setGravity(btVector3(0.0, -gravity_mps2, 0.0));
  world_->setInternalTickCallback(&PhysicsWorld::PreTick, this, /*isPreTick=*/true);
  ground_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0.0, 1.0, 0.0), 0.0);
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, ground_shape_.get());
  info.m_friction = kGroundFriction;
  ground_ = std::make_unique<btRigidBody>(info);
  world_->addRigidBody(ground_.get());
}

PhysicsWorld::~PhysicsWorld() {
  for (int i = world_->getNumCollisionObjects() - 1; i >= 0; --i) {
    world_->removeCollisionObject(world_->getCollisionObjectArray()[i]);
  }
}

void PhysicsWorld::AddBody(btRigidBody& body) {
  body.setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(&body);
}

void PhysicsWorld::Step() {
  // maxSubSteps = 0: exactly one internal step of time_step_s_ (no accumulator round-off).
  world_->stepSimulation(time_step_s_, 0);
  ++steps_;
}

void PhysicsWorld::PreTick(btDynamicsWorld* world, btScalar time_step_s) {
  auto* self = static_cast<PhysicsWorld*>(world->getWorldUserInfo());
  for (const auto& hook : self->hooks_) hook(time_step_s);
}

}  // namespace sideswipe::scenes
