// Lateral tire forces of the 3-D vehicles (paper eq. 4 and Table 1, per wheel): every wheel on the
// ground grips sideways (its contact point gets no lateral velocity) as long as the lateral force
// it needs stays within mu_tire times its current load (btRaycastVehicle's friction slip times
// its suspension force); beyond that it slides at that limit. No engine or brake. Rolling
// resistance (the scene's effect rolling_resistance_c_rr, docs/measured-data.md "The effects") is
// a longitudinal Coulomb force at each wheel's contact point, c_rr times the wheel's current load:
// it holds a wheel whose contact point would roll slower than the limit allows (static, the planar
// model's rest mode) and opposes the rolling at that limit otherwise. Without it (c_rr = 0) no
// longitudinal tire force acts at all.
// Why not btRaycastVehicle's own updateFriction: it removes only 20 % of each wheel's lateral
// velocity per step (contactDamping 0.2 in resolveSingleBilateral), wheel by wheel, so a gripping
// car creeps sideways and yaws under a steady push at a rate proportional to the step; in the O3
// cross-validation that lowered the peak target a_x by 4.9 % at a 1 ms step, 2.6 % at 0.5 ms and
// 1.4 % at 0.25 ms. Here the four lateral impulses are solved together by projected Gauss-Seidel
// (each wheel's accumulated impulse clamped to its friction limit), which converges to the
// rigid-grip Coulomb solution. The longitudinal impulses join the same sweeps.
// Driver inputs (docs/driver-inputs.md) enter here too, since Bullet's setBrake and
// applyEngineForce act only through the friction update this class replaces: a braked wheel's
// longitudinal impulse holds its contact point up to the wheel's share of the brake force (static
// at rest, at that force while rolling); a drive force is a fixed forward impulse at the driven
// wheels; each wheel's lateral limit is what its friction circle mu*N leaves beside the
// longitudinal force; a wheel whose brake force would exceed mu*N is locked, and its two
// impulses together are kept inside the circle, which makes it slide at mu*N against its sliding
// velocity.
//
// Roll centres ([suspension], docs/body-roll.md): a wheel's lateral impulse acts (and its grip
// holds the velocity) at the point its axle's roll-centre height above the contact point, where the
// suspension's lateral links reach the body; 0 keeps it at the ground contact.
#pragma once

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>

#include "core/driver_inputs.h"
#include "core/vehicle.h"

namespace sideswipe::scenes {

class CoulombGripVehicle : public btRaycastVehicle {
 public:
  using btRaycastVehicle::btRaycastVehicle;
  /// One step `time_step_s` [s] of the wheels: btRaycastVehicle's ray casts, suspension forces
  /// and their impulses, then updateFriction; without the base class's wheel transforms and wheel
  /// spin, which only place the wheels for drawing (nothing here reads them).
  void updateVehicle(btScalar time_step_s) override;
  /// Applies the tire impulses (lateral, and rolling resistance) of one step `time_step_s` [s].
  void updateFriction(btScalar time_step_s) override;
  /// Rolling-resistance coefficient c_rr [-], >= 0 (0: free rolling).
  void set_rolling_resistance(double c_rr) { rolling_c_rr_ = c_rr; }
  /// The driver inputs of this vehicle, with the vehicle (for the brake shares from the axle
  /// loads); wheels 0, 1 are the front axle, 2, 3 the rear.
  void set_driver(const core::DriverInputs& driver, const core::VehicleParams& vehicle) {
    driver_ = driver;
    vehicle_ = vehicle;
  }
  /// Roll-centre heights of the front and rear axle above the ground [m], >= 0.
  void set_roll_centres(double front_m, double rear_m) {
    roll_centre_m_[0] = front_m;
    roll_centre_m_[1] = rear_m;
  }

 private:
  double rolling_c_rr_ = 0.0;
  core::DriverInputs driver_;
  core::VehicleParams vehicle_;
  double time_s_ = 0.0;  ///< Start of the step being solved (the driver inputs vary in time).
  double roll_centre_m_[2] = {0.0, 0.0};
};

}  // namespace sideswipe::scenes
