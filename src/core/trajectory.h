// The recorded result of one simulation, whatever model produced it (planar spring, crush, Bullet):
// a time history sampled at a fixed rate (docs/model.md "Outputs") and the events of the run. The
// summary (peaks, filtered peaks, delta-V, sliding distance) is derived from it by
// trajectory_summary.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/sample_reduction.h"

namespace sideswipe::core {

/// Lateral slip state of one axle (paper Table 1).
enum class AxleState { kGrip = 0, kSlip = 1 };

/// Inter-vehicle contact state.
enum class ContactState { kOpen = 0, kSliding = 1, kStuck = 2 };

/// One vehicle at one instant. Accelerations are what a CG accelerometer reads (body frame).
struct VehicleSample {
  double x_m = 0.0;                 ///< Inertial CG x [m].
  double y_m = 0.0;                 ///< Inertial CG y [m].
  double psi_rad = 0.0;             ///< Heading, clockwise from above positive [rad].
  double u_mps = 0.0;               ///< Body forward velocity [m/s].
  double v_mps = 0.0;               ///< Body lateral velocity (right +) [m/s].
  double r_radps = 0.0;             ///< Yaw rate [rad/s].
  double ax_mps2 = 0.0;             ///< Body a_x = du/dt - v*r [m/s^2].
  double ay_mps2 = 0.0;             ///< Body a_y = dv/dt + u*r [m/s^2].
  double yaw_accel_radps2 = 0.0;    ///< dr/dt [rad/s^2].
  double front_axle_force_N = 0.0;  ///< Lateral front-axle tire force, body y [N].
  double rear_axle_force_N = 0.0;   ///< Lateral rear-axle tire force, body y [N].
  double front_axle_fx_N = 0.0;     ///< Longitudinal front-axle force, body x [N] (driver inputs).
  double rear_axle_fx_N = 0.0;      ///< Longitudinal rear-axle force, body x [N].
  AxleState front_axle = AxleState::kGrip;
  AxleState rear_axle = AxleState::kGrip;
  /// Brush tires: each axle's tread deflection (analytic/brush_tire.h; 0 otherwise) [m].
  double front_tire_deflection_m = 0.0;
  double rear_tire_deflection_m = 0.0;
  // 3-D scene (roll also with the planar body-roll effect; zero otherwise).
  double roll_rad = 0.0;   ///< Body roll, right side down positive [rad].
  double pitch_rad = 0.0;  ///< Body pitch, nose up positive [rad].
  double heave_m = 0.0;    ///< CG rise above its static height [m].
};

/// The inter-vehicle contact at one instant, in the target frame.
struct ContactSample {
  ContactState state = ContactState::kOpen;
  double overlap_m = 0.0;        ///< Lateral overlap d_lat [m].
  double normal_force_N = 0.0;   ///< Force on the target along its side's inward normal [N].
  double tangent_force_N = 0.0;  ///< Force on the target along its +x [N].
  double position_m = 0.0;       ///< Contact position along the side, target-frame x, s(t) [m].
  double height_m = 0.0;         ///< Contact height above ground (3-D scene, body roll) [m].
  /// How much lower on the target's side the contact sits than with unrolled bodies: the struck
  /// side's rise minus the striking corner's (3-D scene, body roll; docs/body-roll.md) [m].
  double trace_drop_m = 0.0;
  double max_crush_m = 0.0;  ///< Largest permanent crush so far (crush model) [m].
};

struct Sample {
  double t_s = 0.0;  ///< Time from first contact [s].
  VehicleSample bullet;
  VehicleSample target;
  ContactSample contact;
};

/// A discrete event of the run (tire slip start or stop, contact stick, release, separation).
struct Event {
  double t_s = 0.0;
  std::string what;  ///< e.g. "target front axle slips", "contact sticks".
};

/// Exact values the model knows at its events, which sampling alone would blur.
/// Where a vehicle came to rest: inertial pose and the time it stopped moving.
struct RestPose {
  double x_m = 0.0, y_m = 0.0;
  double psi_rad = 0.0;  ///< Heading [rad].
  double t_s = 0.0;      ///< First time it stayed below the rest speed [s].
};

struct KeyInstants {
  bool reached_common_velocity = false;
  double common_velocity_t_s = 0.0;        ///< First slide-to-stick transition [s].
  double target_delta_v_common_mps = 0.0;  ///< Target |dV| at that instant [m/s].
  double bullet_delta_v_common_mps = 0.0;  ///< Bullet |dV| at that instant [m/s].
  bool separated = false;                  ///< Contact ended within the run.
  double separation_t_s = 0.0;             ///< Time the contact ended [s].
  std::string separation_reason;           ///< "overlap closed" or "corner passed the side's end".
  double min_position_m = 0.0;             ///< Smallest s over the contact [m].
  double max_position_m = 0.0;             ///< Largest s over the contact [m].
  double peak_normal_force_N = 0.0;        ///< Largest normal force [N].
  double peak_overlap_m = 0.0;             ///< Largest overlap [m].
  std::string end_reason;                  ///< Why the run ended.
  int steps = 0;                           ///< Integrator steps taken.
  /// Each vehicle's rest (bullet, target): where and when it came to rest, when it is at rest at
  /// the end of the run (unset: still moving, e.g. a run to rest ended by its time limit).
  std::array<std::optional<RestPose>, 2> rest;
  /// Largest |heading - heading at t = 0| of each vehicle over the run [rad].
  std::array<double, 2> max_yaw_change_rad{0.0, 0.0};
  /// Each car's |delta-V| at the first separation (bullet, target) [m/s]; unset when the run
  /// started apart (the impulse model's run-out) or never separated.
  std::optional<std::array<double, 2>> delta_v_at_separation_mps;
  /// Normal contact force at the end of the run [N] (0 unless the run ends in contact).
  double end_normal_force_N = 0.0;
  /// A run that starts apart (the impulse model's run-out): the deepest the striking corner came
  /// back into the struck car's outline [m] (0: it stayed out).
  double reentry_depth_m = 0.0;
};

/// Where the energy of a run went, from first contact to the end of the run (docs/model.md "The
/// energy budget") [J]. Each term is measured on its own, from the power of its forces; the
/// residual kinetic_before - kinetic_after - contact - tires - other - stored is what the
/// integration and the model's bookkeeping leave, and the physics check `energy_budget` reads it.
struct EnergyBudget {
  double kinetic_before_J = 0.0;  ///< Both cars' kinetic energy at first contact.
  double kinetic_after_J = 0.0;   ///< The same at the end of the run.
  /// Dissipated by the contact forces (friction, crush, hysteresis, damping); what the contact
  /// still holds elastically at the end is in stored_J.
  double contact_J = 0.0;
  /// Dissipated by the tires (sliding, braking, the brush treads' relaxation; a drive force
  /// counts negative); what the treads hold at the end is in stored_J.
  double tires_J = 0.0;
  /// Taken by the diagnosis' generic terms and truth laws (0 without them).
  double other_J = 0.0;
  /// Stored at the end (tire treads, the contact's spring) minus what was stored at first
  /// contact (the treads' deflection the approach hands over).
  double stored_J = 0.0;
  /// True when a term is not measured on its own but closes the budget (3-D scene: the tires',
  /// ground's and suspensions' work together); the budget check is then not a check.
  bool closed_by_remainder = false;
  double Residual_J() const {
    return kinetic_before_J - kinetic_after_J - contact_J - tires_J - other_J - stored_J;
  }
};

/// One episode of contact between the two outlines (docs/model.md "Contact episodes"): a corner
/// of one car against a side of the other, from the instant the outlines touch until they part.
struct ContactEpisode {
  double start_s = 0.0;          ///< First touch [s].
  double end_s = 0.0;            ///< Parting, or the end of the run while still touching [s].
  bool ended = false;            ///< The outlines parted within the run.
  std::string corner;            ///< e.g. "bullet right front".
  std::string side;              ///< e.g. "target left".
  bool struck_is_target = true;  ///< The side is the target's (else the bullet's).
  /// False when the model could not apply its contact law there and ended the run (3-D scene).
  bool applied = true;
  double damage_length_m = 0.0;  ///< Length of side the corner marked (with the patch width) [m].
  /// The contact's impulse on the struck car over the episode, inertial x and y [N s].
  std::array<double, 2> impulse_Ns{0.0, 0.0};
  /// The struck car's |delta-V| over the episode, up to its first common velocity (else its end),
  /// as the summary reads delta-V [m/s].
  double target_delta_v_mps = 0.0;
  /// |velocity of the corner relative to the side's material point| at first touch [m/s].
  double closing_speed_mps = 0.0;
};

/// One ray of a crush profile (crush model): where on the undamaged outline, how deep the
/// permanent crush is. Body frame of the vehicle the profile belongs to.
struct CrushPoint {
  double ray_angle_rad = 0.0;  ///< Ray direction from the CG, clockwise from +x [rad].
  double x_m = 0.0;            ///< Body-frame x of the undamaged outline point [m].
  double y_m = 0.0;            ///< Body-frame y of the undamaged outline point [m].
  /// Position along the profile [m]: target side: body x; bullet corner: distance from the
  /// striking corner along the outline (+ along the striking end, - along the struck-facing side).
  double position_m = 0.0;
  double width_m = 0.0;      ///< Outline width the ray stands for [m].
  double crush_m = 0.0;      ///< Permanent crush along the ray, after restitution [m].
  double max_crush_m = 0.0;  ///< Deepest crush along the ray during the contact [m].
};

/// What a run keeps of its time history.
enum class Recording {
  kSamples,  ///< Every sample in Trajectory::samples (time-history files, renders, channels).
  /// No samples: only their reduction for the summary (Trajectory::reduction, updated as the run
  /// goes; Summarize gives the same values as from the samples). For studies that read the summary.
  kSummary,
  /// Neither: the key instants and events only (Summarize refuses it). For studies that read only
  /// the key instants, such as the sliding distance. The planar run also stops once the contact
  /// has ended for good (the corner past the end of the side): its end time and reason then
  /// differ from the full run's, its key instants do not.
  kKeyInstants,
};

struct Trajectory {
  std::string model;          ///< "spring", "smac", "scene3d" (models::ModelName).
  double sample_hz = 1000.0;  ///< Sampling rate of `samples` [Hz].
  /// False when the samples carry kinematics only (forces, overlap and position left at zero).
  bool has_forces = true;
  /// False for a model with no contact pulse (the impulse model): the summary's pulse quantities
  /// (peak accelerations, duration, sliding distance, time to common velocity) are null.
  bool has_pulse = true;
  std::vector<Sample> samples;  ///< Uniform in time from t = 0 (empty unless Recording::kSamples).
  /// The approach (solver.start_before_contact_s > 0; docs/model.md "The approach"): samples at
  /// the same rate from the start of the run up to, not including, t = 0, with t < 0. The summary
  /// reads `samples` only; the time-history files, plots and renders show both.
  std::vector<Sample> approach;
  /// The samples' reduction for the summary (Recording::kSummary; empty otherwise).
  SampleReduction reduction;
  std::vector<Event> events;
  KeyInstants key;
  /// Where the energy went (every model fills it; unset only for a run that did not finish).
  std::optional<EnergyBudget> energy;
  /// Every contact episode in time order; the first is the first contact at t = 0.
  std::vector<ContactEpisode> contacts;
  /// Crush profiles at the end of the run (crush model only; empty for the others): the target's
  /// struck side and the bullet's striking corner.
  std::vector<CrushPoint> target_crush;
  std::vector<CrushPoint> bullet_crush;
};

}  // namespace sideswipe::core
