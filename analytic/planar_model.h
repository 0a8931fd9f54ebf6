// The paper's planar sideswipe model (SAE 2004, "Analytical Model for Investigating Low-Speed
// Sideswipe Collisions", Methods; conventions fixed by docs/model.md): two rigid vehicles on
// Coulomb lateral tires (Table 1), a force-deflection law for the lateral contact force (eq. 1) and
// stick-slip Coulomb friction for the longitudinal one (eq. 2), integrated by an adaptive
// Dormand-Prince 5(4) scheme whose events (tire slip start and stop, stick, release, separation)
// are located on its dense output. The contact is the paper's spring (default) or the EDSMAC-style
// crush contact (PlanarOptions::contact_model = kSmac; smac_contact.h) on the same dynamics.
#pragma once

#include "analytic/impact_setup.h"
#include "analytic/planar_dynamics.h"
#include "core/scenario.h"
#include "core/trajectory.h"

namespace sideswipe::analytic {

/// What a run records beyond the kinematics.
struct PlanarOptions {
  /// Record forces, overlap and contact position at every sample (for time-history files and
  /// renders). Studies that need only the summary turn it off: the samples then carry poses,
  /// velocities and accelerations (from the dense output) and the run is several times faster.
  bool record_forces = true;
  /// Contact model: the spring (Trajectory::model "spring") or the crush contact ("smac", which
  /// also fills the trajectory's crush profiles and steps at most [smac] collision_step while the
  /// vehicles touch).
  ContactModel contact_model = ContactModel::kSpring;
  /// What the run keeps of its time history: every sample, only their reduction for the summary
  /// (core::Trajectory::reduction), or only the key instants (no sampling at all; such a run also
  /// ends as soon as the corner has passed the end of the side, after which none can change).
  core::Recording recording = core::Recording::kSamples;
  /// Stop with core::ModelError when a corner other than the striking one enters the other car's
  /// outline (a second contact; outline_contact.h). Off only for the approach's runs, whose cars
  /// are not yet placed against each other.
  bool refuse_second_contacts = true;
};

/// Runs the planar model on `scenario` from first contact to the end condition of docs/model.md and
/// returns the recorded trajectory. Throws core::InputError when the configuration cannot produce
/// a contact, core::ModelError when the state becomes non-finite.
core::Trajectory SimulatePlanar(const core::Scenario& scenario, const PlanarOptions& options = {});

/// The same run written into `out`, whose sample storage is reused: studies that run thousands of
/// simulations keep one trajectory per thread and avoid a megabyte of fresh memory per run.
void SimulatePlanarInto(const core::Scenario& scenario, const PlanarOptions& options,
                        core::Trajectory& out);

/// The same run from `start`, the vehicles at first contact as the approach leaves them
/// (approach.h): the stated placement with the lateral velocities, yaw rates and compliance
/// states the driving before the contact gives.
void SimulatePlanarFromInto(const core::Scenario& scenario, const ImpactSetup& start,
                            const PlanarOptions& options, core::Trajectory& out);

/// The vehicles of `start` on their tires alone, the contact ended at t = 0 (the post-impact motion
/// of the impulse model, impulse_model.h): the same dynamics, events and end condition (the
/// separation hold counts from t = 0); every axle with a lateral velocity starts sliding.
/// `final_state`, when given, receives the state where the run ended (the approach, approach.h,
/// continues from it).
void SimulatePlanarFreeInto(const core::Scenario& scenario, const ImpactSetup& start,
                            const PlanarOptions& options, core::Trajectory& out,
                            PlanarState* final_state = nullptr);

}  // namespace sideswipe::analytic
