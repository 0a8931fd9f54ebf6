// The impulse-momentum comparison model (`--model impulse`, docs/impulse-model.md): the collision
// as one instantaneous impulse at the first-contact point (impulse_impact.h, Brach's planar impact
// mechanics), then each vehicle's motion on its tires alone (the planar model's dynamics and
// integrator with the contact ended, planar_model.h). No contact pulse: the trajectory's first
// sample is the pre-impact state at t = 0, the rest the post-impact motion; has_pulse is false.
#pragma once

#include "analytic/impact_setup.h"
#include "analytic/impulse_impact.h"
#include "analytic/planar_model.h"
#include "core/scenario.h"
#include "core/trajectory.h"

namespace sideswipe::analytic {

/// The impulse problem of `scenario` at first contact: the vehicles placed as every model places
/// them (impact_setup.h), the impulse centre at the striking corner, the normal into the struck
/// side, restitution, ratio mode and mu from [impulse]. `setup`, when given, receives the
/// placement.
ImpulseProblem ImpulseProblemAtFirstContact(const core::Scenario& scenario,
                                            ImpactSetup* setup = nullptr);

/// The same problem with the vehicles as `placed` gives them (the approach's state at first
/// contact, approach.h).
ImpulseProblem ImpulseProblemAt(const core::Scenario& scenario, const ImpactSetup& placed);

/// Solves the impulse and runs the post-impact motion into `out` (model "impulse", an event
/// "impulse" at t = 0; key delta-Vs are the impulse's). Throws core::ModelError (no closing
/// velocity, run failure) and core::InputError (placement).
void SimulateImpulseInto(const core::Scenario& scenario, const PlanarOptions& options,
                         core::Trajectory& out);

/// The same from `start`, the vehicles at first contact as the approach leaves them.
void SimulateImpulseFromInto(const core::Scenario& scenario, const ImpactSetup& start,
                             const PlanarOptions& options, core::Trajectory& out);

}  // namespace sideswipe::analytic
