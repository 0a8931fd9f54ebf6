// The 3-D scene of one scenario: the Bullet world, the two vehicles placed exactly as the planar
// model places them (analytic/impact_setup.h: the target's CG at the rig's origin heading +x, the
// bullet's striking corner on the target's side at the initial contact point, both at their
// starting velocities) and the contact callback between them. The [scene3d] mode picks the
// suspension: rigid (stiff, the planar model's flat-riding bodies) or suspension (car-like). The
// scene's [effects] act here: rolling resistance in the wheels' force solve, the contact-law
// effects in the contact's law; sprung-mass compliance is what the suspension itself is: the model
// layer refuses it (src/models/model_run.cpp), and so does the scene for a direct caller.
#pragma once

#include <memory>

#include "analytic/impact_setup.h"
#include "core/scenario.h"
#include "scenes/contact_callback.h"
#include "scenes/physics_world.h"
#include "scenes/vehicle_body.h"

namespace sideswipe::scenes {

/// Suspension of `vehicle` (0 bullet, 1 target) in `scenario`'s mode: rigid mode's stiff tuning, or
/// the [suspension] section's ride and roll centres (core/suspension_section.h).
SuspensionTuning SuspensionOf(const core::Scenario& scenario, int vehicle);

class Scene3d {
 public:
  /// Builds the scene. Throws core::InputError on a configuration that cannot make contact,
  /// settings the fixed step cannot resolve (stick or suspension too fast for the step) or
  /// sprung-mass compliance switched on.
  explicit Scene3d(const core::Scenario& scenario);

  PhysicsWorld& world() { return *world_; }
  SceneVehicle& bullet() { return *bullet_; }
  SceneVehicle& target() { return *target_; }
  const SceneVehicle& bullet() const { return *bullet_; }
  const SceneVehicle& target() const { return *target_; }
  VehicleContact& contact() { return *contact_; }
  const VehicleContact& contact() const { return *contact_; }
  const analytic::ImpactSetup& setup() const { return setup_; }

 private:
  analytic::ImpactSetup setup_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<SceneVehicle> bullet_;
  std::unique_ptr<SceneVehicle> target_;
  std::unique_ptr<VehicleContact> contact_;
};

}  // namespace sideswipe::scenes
