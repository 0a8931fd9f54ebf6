// Building the 3-D scene from a scenario: see scene_builder.h.
#include "scenes/scene_builder.h"

#include <numbers>
#include <sstream>

#include "core/errors.h"
#include "core/units.h"
#include "scenes/lateral_tire_solver.h"

namespace sideswipe::scenes {
namespace {

/// Largest omega*dt of the explicit springs (suspension, regularised stick) the fixed step
/// integrates accurately; stability alone would allow 2 [-].
constexpr double kMaxOmegaStep = 0.5;

void CheckResolved(const core::Scenario& s, const std::string& key, double frequency_hz) {
  const double omega_dt = 2.0 * std::numbers::pi * frequency_hz * s.scene3d.time_step_s;
  if (omega_dt > kMaxOmegaStep) {
    std::ostringstream expected;
    expected << "a frequency below "
             << kMaxOmegaStep / (2.0 * std::numbers::pi) / s.scene3d.time_step_s
             << " Hz at time step " << s.scene3d.time_step_s << " s";
    throw core::InputError(s.source_file + ": " + key, std::to_string(frequency_hz) + " Hz",
                           expected.str());
  }
}

}  // namespace

SuspensionTuning SuspensionOf(const core::Scenario& s, int vehicle) {
  if (s.scene3d.mode == core::Scene3dParams::Mode::kRigid) {
    return {s.scene3d.rigid_frequency_hz, s.scene3d.rigid_damping_ratio};
  }
  const core::SuspensionParams& q = s.suspension;
  return {q.ride[vehicle].frequency_hz, q.ride[vehicle].damping_ratio, q.roll_centre_front_m,
          q.roll_centre_rear_m};
}

Scene3d::Scene3d(const core::Scenario& s) : setup_(analytic::PlaceVehicles(s)) {
  if (s.effects.SprungOn()) {
    throw core::InputError(s.source_file + ": effects.sprung_frequency_hz",
                           std::to_string(s.effects.sprung_frequency_hz) + " Hz",
                           "0 (off) in the 3-D scene, whose bodies ride on their suspensions");
  }
  if (s.effects.BodyRollOn()) {
    throw core::InputError(s.source_file + ": effects.body_roll", "true",
                           "false in the 3-D scene, whose bodies roll on their suspensions "
                           "(scene3d.mode = \"suspension\")");
  }
  const bool rigid = s.scene3d.mode == core::Scene3dParams::Mode::kRigid;
  if (!rigid && s.suspension.anti_roll_share != 0.0) {
    throw core::InputError(s.source_file + ": suspension.anti_roll_share",
                           std::to_string(s.suspension.anti_roll_share),
                           "0 in the 3-D scene, whose raycast wheels have no anti-roll bars "
                           "(the planar body roll applies it)");
  }
  const SuspensionTuning suspension[2] = {SuspensionOf(s, 0), SuspensionOf(s, 1)};
  CheckResolved(s, "scene3d.stick_frequency_hz", s.scene3d.stick_frequency_hz);
  for (int v = 0; v < 2; ++v) {
    CheckResolved(
        s,
        rigid ? std::string("scene3d.rigid_frequency_hz")
              : std::string("suspension.") + (v == 0 ? "bullet" : "target") + "_ride_frequency_hz",
        suspension[v].frequency_hz);
  }
  world_ = std::make_unique<PhysicsWorld>(s.scene3d.time_step_s, core::units::kG_mps2);
  std::optional<ExtendedCorner> corner;
  if (s.bullet_corner_offset_m[0] != 0.0 || s.bullet_corner_offset_m[1] != 0.0) {
    corner = ExtendedCorner{setup_.geometry.corner_x_m, setup_.geometry.corner_y_m};
  }
  const double c_rr = s.effects.rolling_resistance_c_rr;
  bullet_ = std::make_unique<SceneVehicle>(*world_, s.bullet, suspension[0], s.tires.mu,
                                           setup_.bullet, corner, c_rr);
  target_ = std::make_unique<SceneVehicle>(*world_, s.target, suspension[1], s.tires.mu,
                                           setup_.target, std::nullopt, c_rr);
  // Driver inputs act through the wheels' force solve (scenes/lateral_tire_solver.h).
  static_cast<CoulombGripVehicle&>(bullet_->raycast_vehicle())
      .set_driver(s.bullet_driver, s.bullet);
  static_cast<CoulombGripVehicle&>(target_->raycast_vehicle())
      .set_driver(s.target_driver, s.target);
  contact_ = std::make_unique<VehicleContact>(
      *world_, *bullet_, *target_, setup_.geometry, s.contact,
      StickSettings{s.scene3d.stick_frequency_hz, s.scene3d.stick_damping_ratio}, s.effects);
}

}  // namespace sideswipe::scenes
