// The Bullet world of the 3-D scene: double-precision btDiscreteDynamicsWorld with gravity along
// -Y, a static ground plane at Y = 0, a fixed step, pre-tick hooks and a dispatcher that keeps the
// contact manifolds of one pair of bodies but turns off Bullet's rigid response between them
// (docs/toolchain.md: CF_NO_CONTACT_RESPONSE would also turn off their ground contacts).
// Forces applied in a pre-tick hook act during that step: stepSimulation applies gravity once
// before its substeps and clears forces once after, so a post-tick force could be wiped unused.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <functional>
#include <memory>
#include <vector>

namespace sideswipe::scenes {

/// Collision dispatcher that reports contacts of one pair but gives them no rigid response. The
/// pair's narrowphase runs only when its owner asks (ProcessPair, from a pre-tick hook at the
/// step's start poses): the world's own collision pass, after the velocities are predicted,
/// would build a manifold that nothing reads and the next step's hook throws away.
class PairResponseDispatcher : public btCollisionDispatcher {
 public:
  explicit PairResponseDispatcher(btCollisionConfiguration* config)
      : btCollisionDispatcher(config) {}
  /// The pair whose manifolds the solver must ignore (the two vehicles).
  void SetNoResponsePair(const btCollisionObject* a, const btCollisionObject* b) {
    a_ = a;
    b_ = b;
  }
  bool needsResponse(const btCollisionObject* body0, const btCollisionObject* body1) override;
  /// False for the no-response pair outside ProcessPair.
  bool needsCollision(const btCollisionObject* body0, const btCollisionObject* body1) override;
  /// Runs the narrowphase of the no-response pair in `world` at the bodies' current transforms,
  /// on the pair its broadphase holds (found from the boxes of the last collision pass, grown by
  /// the contact threshold and spanning the predicted motion, so it holds whenever the bodies
  /// can touch); nothing when it holds none.
  void ProcessPair(btCollisionWorld& world);

 private:
  bool IsPair(const btCollisionObject* body0, const btCollisionObject* body1) const {
    return (body0 == a_ && body1 == b_) || (body0 == b_ && body1 == a_);
  }
  const btCollisionObject* a_ = nullptr;
  const btCollisionObject* b_ = nullptr;
  bool processing_pair_ = false;
};

class PhysicsWorld {
 public:
  /// A world stepping at `time_step_s` [s] under gravity `gravity_mps2` [m/s^2] (along -Y).
  PhysicsWorld(double time_step_s, double gravity_mps2);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  btDiscreteDynamicsWorld& world() { return *world_; }
  PairResponseDispatcher& dispatcher() { return *dispatcher_; }
  /// The ground plane Y = 0 (static).
  const btCollisionObject& ground() const { return *ground_; }

  /// Adds `body` to the world; the world does not own it. Deactivation (sleeping) is turned off.
  void AddBody(btRigidBody& body);
  /// Called at the start of every step with the step [s], before gravity and the applied forces
  /// are integrated; hooks run in the order they were added.
  void AddPreTickHook(std::function<void(double)> hook) { hooks_.push_back(std::move(hook)); }

  /// Advances the world by one fixed step.
  void Step();
  double time_step_s() const { return time_step_s_; }
  /// Simulated time since construction [s].
  double time_s() const { return static_cast<double>(steps_) * time_step_s_; }
  long steps() const { return steps_; }

 private:
  static void PreTick(btDynamicsWorld* world, btScalar time_step_s);

  double time_step_s_;
  long steps_ = 0;
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<PairResponseDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::unique_ptr<btStaticPlaneShape> ground_shape_;
  std::unique_ptr<btRigidBody> ground_;
  std::vector<std::function<void(double)>> hooks_;
};

}  // namespace sideswipe::scenes
