// The approach (docs/model.md "The approach"): each car's motion before first contact, on its own
// tires and driver inputs (the contact is not yet closed), so that it arrives at the stated
// contact configuration: the placement of impact_setup.h, each car's stated heading and forward
// speed. Integrating the tires backward is ill-posed (the brush tires' relaxation decays forward,
// so it grows without bound backward); instead each car is shot forward from its start: flat
// ground makes its motion invariant under rotation and translation, so only its starting speed is
// unknown, found with the Illinois root finder so that it reaches the stated speed at t = 0; its
// path is then rotated and moved onto the stated pose. The lateral velocity, yaw rate and the
// compliance states it arrives with start the contact run.
#pragma once

#include <vector>

#include "analytic/impact_setup.h"
#include "core/scenario.h"
#include "core/trajectory.h"

namespace sideswipe::analytic {

struct Approach {
  ImpactSetup start;                  ///< The vehicles at first contact (t = 0).
  std::vector<core::Sample> samples;  ///< t in [-T, 0) at the output rate (when asked for).
  std::vector<core::Event> events;    ///< The approach's events (t < 0).
  double start_s = 0.0;  ///< First time of the run, -T (T rounded up to whole output intervals).
};

/// Whether a driver input acts before first contact (steering, or brakes or drive whose window
/// opens before t = 0, or locked wheels on a moving car): only then does the state at first
/// contact differ from the stated placement with no lateral velocity or yaw rate.
bool InputsBeforeContact(const core::Scenario& scenario);
/// The same for vehicle `v` alone (0 bullet, 1 target).
bool CarActsBeforeContact(const core::Scenario& scenario, int v);

/// The approach of `scenario` over solver.start_before_contact_s. With `want_samples` false and no
/// input before contact it is the stated placement alone (nothing is integrated). Throws
/// core::InputError when no approach reaches the stated contact (the cars overlap on the way, or a
/// drive force alone exceeds the stated speed) and core::ModelError when a run fails.
Approach ApproachToContact(const core::Scenario& scenario, bool want_samples);

}  // namespace sideswipe::analytic
