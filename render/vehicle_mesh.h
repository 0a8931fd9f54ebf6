// A vehicle of the presentation view built from its dimensions alone (no model files): a lower
// body extruded from a side profile (bumpers, hood, rear deck, wheel arches cut around the real
// wheel positions), a glasshouse narrowing toward the roof with windscreen, rear and side windows,
// pillars, door seams, head and tail lamps, bumpers, a number plate, and four tires with hubs.
// The shape rules (docs/rendering.md "Vehicles"): the body spans the vehicle's length and width;
// the sill is the 3-D scene's ground clearance and the beltline its sill plus body height
// (snapshot_builder.cpp clamps them into the overall height); the windscreen base, roof and rear
// window sit at fixed fractions of the length, a vehicle taller than kTwoBoxHeight_m being drawn
// as a two-box shape (SUV, van) with its roof to the rear. The body rolls and pitches about its
// CG and heaves; the tires stay on the ground.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "render/frame_snapshot.h"
#include "render/lit_mesh.h"

namespace sideswipe::render {

/// Overall height above which a vehicle is drawn as a two-box shape [m].
inline constexpr double kTwoBoxHeight_m = 1.6;

/// Bevel between the body sides and its top [m].
inline constexpr double kChamfer_m = 0.05;

/// The side profile and glasshouse corners of one vehicle, body frame [m].
struct VehicleProfile {
  double front_x, rear_x, length, half_w, sill, belt, roof;
  bool two_box;
  double x_ws, x_rf, x_rr, x_rw;  ///< Windscreen base, roof front, roof rear, rear window base.
  double nose_h, tail_h;          ///< Body top at the front and rear bumper.
  double arch_x[2], arch_r, arch_h;

  /// Top of the lower body: hood falling to the nose, deck falling to the tail.
  double Top(double x) const {
    if (x > x_ws) {
      const double u = (x - x_ws) / (front_x - x_ws);
      return belt - (belt - nose_h) * u * u;
    }
    if (x < x_rw) {
      const double u = (x_rw - x) / (x_rw - rear_x);
      return belt - (belt - tail_h) * u * u;
    }
    return belt;
  }
  /// Bottom of the lower body: the sill, raised at the bumpers and around the wheels.
  double Bottom(double x) const {
    constexpr double kEndRise_m = 0.08, kEndReach_m = 0.3;
    double b = sill;
    const double to_end = std::min(front_x - x, x - rear_x);
    if (to_end < kEndReach_m) b += kEndRise_m * (1.0 - to_end / kEndReach_m);
    for (double ax : arch_x) {
      const double dx = x - ax;
      if (std::abs(dx) < arch_r) b = std::max(b, arch_h + std::sqrt(arch_r * arch_r - dx * dx));
    }
    return std::min(b, Top(x) - 0.1);
  }
};

/// The profile of `v` by the rules above.
VehicleProfile VehicleProfileOf(const VehicleSnapshot& v);

/// Colours of the parts that are not paint.
struct VehicleLook {
  Rgb8 glass{52, 66, 82};
  Rgb8 trim{34, 35, 38};  ///< Bumpers, seams, grille.
  Rgb8 tire{30, 30, 32};
  Rgb8 hub{168, 172, 178};
  Rgb8 underside{22, 22, 24};  ///< Wheel wells and floor.
  Rgb8 head_lamp{250, 246, 222};
  Rgb8 tail_lamp{210, 28, 24};
  Rgb8 plate{228, 228, 220};
};

/// Body frame (x forward, y right, height h up) to inertial, through the vehicle's roll, pitch and
/// heave about its CG height, then its heading and position; `with_attitude` false: heading and
/// position only (the tires).
class BodyPose {
 public:
  BodyPose(const VehicleSnapshot& v, bool with_attitude);
  /// Inertial point of body point (bx, by, h) [m].
  Eigen::Vector3d At(double bx, double by, double h) const;
  /// Inertial direction of body direction (dx, dy, dh) (dh up).
  Eigen::Vector3d Direction(double dx, double dy, double dh) const;

 private:
  double x_m_, y_m_, c_, s_, cr_, sr_, cp_, sp_, pivot_h_m_, heave_m_;
};

/// Appends the lit triangles of `v`.
void AddVehicleMesh(const VehicleSnapshot& v, const VehicleLook& look, LitMesh& mesh);

}  // namespace sideswipe::render
