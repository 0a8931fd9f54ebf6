// Summary quantities of a recorded trajectory (docs/model.md "Outputs"): peaks raw and filtered as
// the test data were (1 kHz, 2nd-order Butterworth 40 Hz forward and backward), delta-V at first
// common velocity, at the end and its largest value, contact duration, sliding distance, damage
// length.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/physics_checks.h"
#include "core/scenario.h"
#include "core/trajectory.h"

namespace sideswipe::core {

struct VehicleSummary {
  double peak_ax_mps2 = 0.0;  ///< Filtered a_x, signed sample of largest magnitude [m/s^2].
  double peak_ay_mps2 = 0.0;  ///< Filtered a_y peak (see docs/model.md) [m/s^2].
  double peak_ay_opposite_mps2 = 0.0;  ///< Filtered a_y, largest of the other sign [m/s^2].
  double peak_ax_raw_mps2 = 0.0;       ///< Unfiltered a_x peak [m/s^2].
  double peak_ay_raw_mps2 = 0.0;       ///< Unfiltered a_y peak [m/s^2].
  double peak_yaw_rate_radps = 0.0;    ///< Yaw rate, signed sample of largest magnitude [rad/s].
  double peak_roll_rad = 0.0;  ///< Body roll, signed sample of largest magnitude [rad] (0: flat).
  /// |dV| at first common velocity, else at the end; in a run to rest at the first separation
  /// [m/s].
  double delta_v_mps = 0.0;
  double delta_v_end_mps = 0.0;   ///< |dV| at the end of the run [m/s].
  double delta_v_peak_mps = 0.0;  ///< Largest |dV| over the run [m/s].
  double final_x_m = 0.0, final_y_m = 0.0, final_psi_rad = 0.0;  ///< Pose at the end.
  double final_speed_mps = 0.0;                                  ///< CG speed at the end [m/s].
  std::optional<RestPose> rest;     ///< Where it came to rest (unset: moving at the end).
  double max_yaw_change_rad = 0.0;  ///< Largest |heading - heading at t = 0| [rad].
};

struct ContactSummary {
  bool reached_common_velocity = false;
  double time_to_common_velocity_s = 0.0;  ///< First slide-to-stick instant (or run end) [s].
  bool separated = false;
  double duration_s = 0.0;  ///< Until separation, or the run's end [s].
  /// The accelerometers' contact time: first contact until the target's filtered |a_x| last
  /// exceeds kPulseEndFraction of its peak [s] (how the paper read Table 3's dt).
  double delta_t_s = 0.0;
  double end_normal_force_N = 0.0;  ///< Normal force at the end of the run (0 apart) [N].
  double sliding_distance_m = 0.0;  ///< max s - min s over the contact [m].
  /// Sliding distance + patch width; crush model: the crushed extent of the target's side [m].
  double damage_length_m = 0.0;
  double patch_width_m = 0.0;        ///< Patch width used for damage length [m].
  double peak_normal_force_N = 0.0;  ///< [N].
  double peak_overlap_m = 0.0;       ///< [m].
  double max_crush_m = 0.0;          ///< Largest permanent crush (crush model) [m].
  /// Largest trace drop while in contact (body roll, 3-D scene; docs/body-roll.md) [m].
  double trace_drop_m = 0.0;
};

/// The fraction of the peak filtered |a_x| that ends the accelerometers' contact time [-].
inline constexpr double kPulseEndFraction = 0.1;

struct Summary {
  VehicleSummary target;
  VehicleSummary bullet;
  ContactSummary contact;
  double end_time_s = 0.0;
  std::string end_reason;
  /// The physics checks of the run (physics_checks.h).
  std::vector<PhysicsCheck> checks;
};

/// The patch width the damage length adds to the sliding distance: the scene's measured
/// patch_width_m, or 0.15 m (mid of 0.10-0.20 m) when none is given [m].
double DamagePatchWidth_m(const Scenario& scenario);

/// The crushed extent of a crush profile [m]: the span of the rays with permanent crush, each
/// standing for its width of outline; with `before` (the same profile earlier), only the rays
/// crushed deeper since then (one contact episode's damage).
double CrushedExtent_m(const std::vector<CrushPoint>& profile,
                       const std::vector<CrushPoint>& before = {});

/// Derives the summary of `trajectory`; `scenario` supplies the sign of the push, the starting
/// velocities and the patch width (measured, or 0.15 m when none is given).
Summary Summarize(const Trajectory& trajectory, const Scenario& scenario);

}  // namespace sideswipe::core
