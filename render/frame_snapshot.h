// One frame of a run as plain data: what the renderer draws and nothing else. Any model (planar
// spring, crush, Bullet) can fill it; the renderer never sees a model type. Positions are in the
// inertial frame of docs/model.md (x forward along the target's initial heading, y to the right,
// heading psi clockwise from above), or in a vehicle's body frame (x forward, y right, origin at
// its CG) where the name says so. Heights are above the ground [m].
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sideswipe::render {

/// An 8-bit sRGB colour.
struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

/// A point or vector in a plane [m] (or [N] where the name says so).
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// One vehicle at one instant.
struct VehicleSnapshot {
  std::string label;       ///< Shown in the HUD, e.g. "bullet".
  double x_m = 0.0;        ///< Inertial CG x [m].
  double y_m = 0.0;        ///< Inertial CG y [m].
  double psi_rad = 0.0;    ///< Heading, clockwise from above [rad].
  double length_m = 0.0;   ///< Overall length [m].
  double width_m = 0.0;    ///< Overall width [m].
  double height_m = 0.0;   ///< Overall height (roof) [m].
  double front_x_m = 0.0;  ///< Body-frame x of the front bumper [m] (> 0).
  double rear_x_m = 0.0;   ///< Body-frame x of the rear bumper [m] (< 0).
  Rgb8 body_color;         ///< Paint colour.
  /// Wheel centres in the body frame [m]: front left, front right, rear left, rear right.
  std::array<Point2, 4> wheels_body_m{};
  double wheel_radius_m = 0.31;  ///< Tire radius [m].
  double wheel_width_m = 0.20;   ///< Tire width [m].
  /// Roof markers in the body frame [m]: [0] front, [1] rear. Their midpoint is the CG, so the
  /// digitiser recovers the CG and heading from the pair.
  std::array<Point2, 2> markers_body_m{};
  double marker_radius_m = 0.08;        ///< Radius of each roof marker disk [m].
  std::array<Rgb8, 2> marker_colors{};  ///< Colours of the front and rear marker.
  double speed_mps = 0.0;               ///< CG ground speed [m/s] (HUD).
  double ax_mps2 = 0.0;                 ///< Body a_x [m/s^2] (HUD).
  // Presentation view only (render/vehicle_mesh.h): the body's attitude and its heights.
  double roll_rad = 0.0;        ///< Body roll, right side down positive [rad].
  double pitch_rad = 0.0;       ///< Body pitch, nose up positive [rad].
  double heave_m = 0.0;         ///< CG rise above its static height [m].
  double cg_height_m = 0.5;     ///< Static CG height, the roll and pitch centre [m].
  double sill_height_m = 0.25;  ///< Bottom of the body between the wheels [m].
  double belt_height_m = 0.97;  ///< Beltline, where the glass starts [m].
};

/// The inter-vehicle contact at one instant and what it left so far on the target.
struct ContactSnapshot {
  bool active = false;                ///< Overlap > 0 now: point and arrow are drawn.
  Point2 point_inertial_m;            ///< Contact point on the target's side [m].
  Point2 force_on_target_inertial_N;  ///< Contact force on the target [N].
  /// Damage trace on the target's struck side so far: target body-frame points along the side [m].
  std::vector<Point2> damage_trace_target_m;
  /// Crush profile of the target's side (deformed edge), target body-frame polyline [m]; empty
  /// when the run has none (only the crush model produces one).
  std::vector<Point2> crush_profile_target_m;
  double height_m = 0.0;  ///< Contact height above the ground [m] (3-D scene; 0: not known).
};

/// The road the presentation view lays under the event: straight lanes along the target's initial
/// heading, the target's lane centred on its initial CG (docs/rendering.md "The road").
struct RoadSnapshot {
  Point2 origin_m;           ///< A point on the target lane's centre line (inertial) [m].
  double heading_rad = 0.0;  ///< Direction of the lanes, clockwise from +x [rad].
  double lane_width_m = 3.5;
  /// Body-frame side of the target that is struck: -1 left, +1 right (the bullet's lane).
  double struck_side_sign = -1.0;
};

/// Values of the heads-up display.
struct HudValues {
  std::string title;              ///< First line, e.g. "O3 spring".
  double t_s = 0.0;               ///< Time from first contact [s].
  double bullet_speed_kph = 0.0;  ///< Bullet CG speed [km/h].
  double target_speed_kph = 0.0;  ///< Target CG speed [km/h].
  double target_ax_g = 0.0;       ///< Target body a_x, 40 Hz filtered [g].
  std::string model;              ///< Model name, e.g. "spring" (presentation caption).
};

/// Everything one panel of one frame shows.
struct FrameSnapshot {
  VehicleSnapshot bullet;
  VehicleSnapshot target;
  ContactSnapshot contact;
  HudValues hud;
  RoadSnapshot road;
  /// The run records a body roll of either vehicle (3-D scene, body-roll runs): the presentation
  /// view adds its view from behind (presentation_insets.h).
  bool run_has_roll = false;
};

}  // namespace sideswipe::render
