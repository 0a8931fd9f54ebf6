// The two vehicles' undeformed outlines, rectangles about each CG (front and rear ends from the
// vehicle data, the overall width), and how far each corner is from entering the other outline
// (docs/model.md "Contact episodes"). The contact models act at one pair, the striking corner
// against the struck side; these tell when any other corner touches the other car, which is a
// second contact: the planar run detects it with an event and refuses to pass through it.
#pragma once

#include <array>
#include <string>

#include "analytic/contact_geometry.h"
#include "core/body_velocity.h"
#include "core/vehicle.h"

namespace sideswipe::analytic {

/// One vehicle's rectangle in its body frame [m].
struct VehicleOutline {
  double front_x_m = 0.0, rear_x_m = 0.0;  ///< Body x of the front and rear ends (rear < 0).
  double half_width_m = 0.0;
  static VehicleOutline Of(const core::VehicleParams& p) {
    return {p.FrontX_m(), p.RearX_m(), 0.5 * p.width_m};
  }
  /// Body-frame corner `index`: 0 right front, 1 left front, 2 left rear, 3 right rear (body y is
  /// positive to the right).
  core::PlanarVector Corner(int index) const {
    const double x = index < 2 ? front_x_m : rear_x_m;
    const double y = index == 0 || index == 3 ? half_width_m : -half_width_m;
    return {x, y};
  }
};

/// The corner of `outline` nearest to the body-frame point (`x_m`, `y_m`).
int NearestCorner(const VehicleOutline& outline, double x_m, double y_m);

/// "right front", "left rear", ... for corner `index`.
std::string CornerName(int index);

/// The four corners of a vehicle with `outline` at pose (x, y, psi), inertial [m].
std::array<core::PlanarVector, 4> InertialOutline(const VehicleOutline& outline, double x_m,
                                                  double y_m, double psi_rad);

/// How deep two rectangles overlap (separating axes: the least overlap of their projections on
/// the four edge directions) [m]; <= 0 when they are apart.
double Penetration_m(const std::array<core::PlanarVector, 4>& a,
                     const std::array<core::PlanarVector, 4>& b);

/// Signed distance of the inertial `point` from the outline of a vehicle at `pose` [m]: positive
/// outside, negative inside (minus the depth to the nearest side).
double Clearance_m(const VehicleOutline& outline, const PlanarBodyState& pose,
                   const core::PlanarVector& point);

/// The side of the outline nearest to a point inside it: "left", "right", "front" or "rear".
std::string NearestSide(const VehicleOutline& outline, const PlanarBodyState& pose,
                        const core::PlanarVector& point);

/// The corner closest to entering the other vehicle's outline.
struct CornerTouch {
  int vehicle = 0;  ///< 0 bullet, 1 target: whose corner.
  int corner = 0;   ///< VehicleOutline::Corner index.
  double clearance_m = 0.0;
};

/// Corners left out of the search, [vehicle][corner] (those a contact already holds).
using CornerMask = std::array<std::array<bool, 4>, 2>;

/// Of the eight corners (each car's four against the other's outline), the one with the least
/// clearance, leaving out those `skip` marks and, when `end_face` is "front" or "rear", the
/// target's corners on the struck side (`struck_sigma`: +1 left, -1 right) where they face that
/// end of the bullet: at the end of the struck side the first contact's overlap puts the target's
/// corner inside the bullet's striking end by up to that overlap, which is the first contact
/// rounding the corner, not a second one.
CornerTouch NearestCornerTouch(const std::array<VehicleOutline, 2>& outlines,
                               const PlanarBodyState& bullet, const PlanarBodyState& target,
                               const CornerMask& skip, const std::string& end_face = "",
                               double struck_sigma = 1.0);

}  // namespace sideswipe::analytic
