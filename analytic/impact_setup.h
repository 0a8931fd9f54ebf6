// Placement of the two vehicles at first contact (docs/model.md "Start, end, integration"): the
// target at the origin heading along +x (moving straight ahead at its given speed, if any); the
// bullet travelling at the approach angle toward the struck side, its striking corner on the
// target's side at the initial contact point, d_lat = 0. For a rearward strike the bullet reverses
// into the target: its heading is its travel direction plus 180 degrees and its rear corner leads.
// The striking corner is the one of the striking end that lies furthest toward the target.
#pragma once

#include <array>

#include "analytic/contact_geometry.h"
#include "core/scenario.h"

namespace sideswipe::analytic {

struct ImpactSetup {
  ContactPairGeometry geometry;  ///< Corner and side of the contact.
  PlanarBodyState bullet;        ///< Bullet at t = 0.
  PlanarBodyState target;        ///< Target at t = 0.
  /// The states beyond the rigid bodies' at t = 0, in planar_dynamics.h's order (each car's body
  /// offset or roll and its rate, then the tire deflections): what the approach leaves there
  /// (approach.h); zero when the run starts at first contact.
  std::array<double, 8> compliance_state{};
};

/// Places the vehicles. Throws core::InputError when the contact point is off the struck side or
/// the corner does not close on the side (it would never reach it).
ImpactSetup PlaceVehicles(const core::Scenario& scenario);

}  // namespace sideswipe::analytic
