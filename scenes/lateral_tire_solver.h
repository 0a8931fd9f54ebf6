// Lateral tire forces of the 3-D vehicles (paper eq. 4 and Table 1, per wheel): every wheel on the
// ground grips sideways (its contact point gets no lateral velocity) as long as the lateral force
// it needs stays within mu_tire times its current load (btRaycastVehicle's friction slip times
// its suspension force); beyond that it slides at that limit. Free rolling: no longitudinal tire
// force at all (no engine, brake or rolling resistance).
// Why not btRaycastVehicle's own updateFriction: it removes only 20 % of each wheel's lateral
// velocity per step (contactDamping 0.2 in resolveSingleBilateral), wheel by wheel, so a gripping
// car creeps sideways and yaws under a steady push at a rate proportional to the step; in the O3
// cross-validation that lowered the peak target a_x by 4.9 % at a 1 ms step, 2.6 % at 0.5 ms and
// 1.4 % at 0.25 ms. Here the four lateral impulses are solved together by projected Gauss-Seidel
// (each wheel's accumulated impulse clamped to its friction limit), which converges to the
// rigid-grip Coulomb solution.
#pragma once

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>

namespace sideswipe::scenes {

class CoulombGripVehicle : public btRaycastVehicle {
 public:
  using btRaycastVehicle::btRaycastVehicle;
  /// Applies the lateral tire impulses of one step `time_step_s` [s] to the chassis.
  void updateFriction(btScalar time_step_s) override;
};

}  // namespace sideswipe::scenes
