// Vehicle parameters of the planar model (docs/model.md "Vehicle") and the estimates the 3-D scene
// needs. SI throughout; the loader converts the units of the data files once.
#pragma once

#include <string>

namespace sideswipe::core {

/// One vehicle, as a rigid rectangle with two axles. Body frame: x forward, y right, origin at CG.
struct VehicleParams {
  std::string name;                 ///< Human-readable name, e.g. "1996 Ford Taurus".
  std::string source_file;          ///< File the values came from (for error messages).
  double mass_kg = 0.0;             ///< Total mass [kg].
  double yaw_inertia_kgm2 = 0.0;    ///< Yaw moment of inertia about the CG [kg m^2].
  double length_m = 0.0;            ///< Overall length [m].
  double width_m = 0.0;             ///< Overall width [m].
  double height_m = 0.0;            ///< Overall height [m].
  double wheelbase_m = 0.0;         ///< Front to rear axle [m].
  double cg_to_front_axle_m = 0.0;  ///< CG to front axle, a = d_cg-f [m].
  double front_overhang_m = 0.0;    ///< Front axle to front bumper [m].
  double track_front_m = 0.0;       ///< Front track [m].
  double track_rear_m = 0.0;        ///< Rear track [m].
  double cg_height_m = 0.0;         ///< CG height above ground [m].
  double roll_inertia_kgm2 = 0.0;   ///< Roll inertia about the CG [kg m^2] (3-D scene).
  double pitch_inertia_kgm2 = 0.0;  ///< Pitch inertia about the CG [kg m^2] (3-D scene).
  // 3-D scene only (optional keys; the defaults are generic sedan estimates).
  double body_height_m = 0.75;       ///< Height of the 3-D chassis box (sill to beltline) [m].
  double ground_clearance_m = 0.25;  ///< Bottom of the 3-D chassis box above ground, at rest [m].
  double wheel_radius_m = 0.31;      ///< Loaded tire radius (3-D raycast wheels) [m].

  /// CG to rear axle, b = d_cg-r [m].
  double CgToRearAxle_m() const { return wheelbase_m - cg_to_front_axle_m; }
  /// Rear axle to rear bumper [m].
  double RearOverhang_m() const { return length_m - wheelbase_m - front_overhang_m; }
  /// Body-frame x of the front bumper [m].
  double FrontX_m() const { return cg_to_front_axle_m + front_overhang_m; }
  /// Body-frame x of the rear bumper [m].
  double RearX_m() const { return -(CgToRearAxle_m() + RearOverhang_m()); }
};

}  // namespace sideswipe::core
