// Speed for angle (paper, Methods "Computational modeling" and Fig. 13; docs/model.md "Inverse
// problems"): for each approach angle of a range, the approach speed at which the model's sliding
// distance equals the measured one, at the scene's stiffness (or at k tuned first at the scene's
// own angle, as the paper did). Sliding distance rises with speed at a fixed angle, so each angle
// is one monotone root (root_finding.h), warm-started from the previous angle's speed. Speeds
// outside a sane range (0.5-60 km/h by default) give a no-solution row, not an error.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "core/units.h"
#include "models/model_kind.h"

namespace sideswipe::studies {

/// The slowest approach speed a solve searches, whatever its lower bound [m/s].
inline constexpr double kSlowestSearchedSpeed_mps = 0.1 * core::units::kKph_mps;

/// Settings of the speed solve at one angle.
struct SpeedSolveOptions {
  double speed_min_mps = 0.5 * core::units::kKph_mps;   ///< Slowest speed searched [m/s].
  double speed_max_mps = 60.0 * core::units::kKph_mps;  ///< Fastest speed searched [m/s].
  double tolerance_m = 1e-3;                            ///< Sliding distance tolerance [m].
  int max_evaluations = 40;                             ///< Simulation budget per angle.
  /// Model run. spring and scene3d match the sliding distance; smac its crushed extent, whose
  /// staircase gives a bracket of speeds (damage_match.h, staircase_root.h).
  models::ModelKind model = models::ModelKind::kSpring;
  /// smac: locate both edges of the bracket (two more solves); off: the step nearest the target.
  bool find_bracket = true;
  /// What each run keeps (core::Recording): the key instants are all the solve reads; kSummary
  /// when the caller summarises the solved run (a converged spring solve's last run is at the
  /// solved speed).
  core::Recording recording = core::Recording::kKeyInstants;
};

/// One solved (or unsolvable) approach speed.
struct SpeedSolution {
  bool solved = false;
  double approach_angle_rad = 0.0;  ///< [rad].
  double approach_speed_mps = 0.0;  ///< Solved speed [m/s] (the range end when not solved).
  double closing_speed_mps = 0.0;   ///< |v_bullet - v_target| at first contact [m/s].
  double sliding_distance_m = 0.0;  ///< Model sliding distance at that speed [m].
  int evaluations = 0;              ///< Simulations run.
  std::string note;                 ///< Why there is no solution ("" when solved).
  /// smac without a 1 mm root: the speeds [m/s] that give the measured damage length within half
  /// a ray's width (approach_speed_mps is their middle); both equal the speed otherwise.
  double speed_lo_mps = 0.0, speed_hi_mps = 0.0;
  /// smac where one step of the crushed extent jumps over the measured length (no speed gives it
  /// within half a ray's width): the extent just below and just above the step [m]; the speed is
  /// then interpolated within the step (speed_lo_mps - speed_hi_mps, the runs either side of it),
  /// where the damage, which grows continuously, passes the measured length. Both 0 otherwise.
  double step_below_m = 0.0, step_above_m = 0.0;
  bool bracketed() const { return speed_hi_mps > speed_lo_mps && !on_step(); }
  bool on_step() const { return step_below_m != step_above_m; }
};

/// The approach speed of `scenario` (its own angle and speed as first guess, unless
/// `speed_guess_mps` is given) that reproduces `target_sliding_m`.
SpeedSolution SolveSpeedForSlidingDistance(const core::Scenario& scenario, double target_sliding_m,
                                           const SpeedSolveOptions& options,
                                           core::Trajectory& scratch,
                                           std::optional<double> speed_guess_mps = std::nullopt);

/// A range of approach angles, first:last:step in degrees as the CLI writes it.
struct AngleRange {
  double first_rad = 5.0 * core::units::kDeg_rad;  ///< [rad].
  double last_rad = 30.0 * core::units::kDeg_rad;  ///< [rad].
  double step_rad = 1.0 * core::units::kDeg_rad;   ///< [rad], > 0.
  /// The angles, first to last inclusive (last included when it falls within 1e-9 of a step).
  std::vector<double> Angles_rad() const;
};

/// Parses "first:last:step" (degrees; "first:last" means step 1) for the option `flag`; throws
/// InputError naming the flag and the value.
AngleRange ParseAngleRange(const std::string& text, const std::string& flag);

/// The whole family of one scene.
struct SpeedAngleFamily {
  std::string scene_id;
  models::ModelKind model = models::ModelKind::kSpring;
  double k_N_per_m = 0.0;             ///< Stiffness used [N/m] (spring, scene3d).
  double kv_scale = 1.0;              ///< Scale on both Kv used (smac) [-].
  bool k_tuned = false;               ///< k was tuned at the scene's own angle first.
  double target_sliding_m = 0.0;      ///< Measure matched [m] (smac: the damage length).
  double scene_angle_rad = 0.0;       ///< The test's own angle [rad].
  double scene_speed_mps = 0.0;       ///< The test's own speed [m/s].
  std::vector<SpeedSolution> points;  ///< One per angle, in order.
  int evaluations = 0;                ///< Simulations run in total (tuning included).
};

/// Settings of a sweep.
struct SweepOptions {
  AngleRange angles;
  bool tune_first = false;  ///< Tune k (smac: the Kv scale) at the scene's angle and speed first.
  SpeedSolveOptions solve;  ///< Also holds the model.
  /// Called after each angle with (angles done, angles in total), e.g. for a progress bar.
  std::function<void(int, int)> progress;
};

/// Solves every angle of `options.angles` for `scenario`. Throws InputError when the scene has no
/// measured sliding distance, ModelError when tuning fails.
SpeedAngleFamily SweepSpeedForAngle(const core::Scenario& scenario, const SweepOptions& options,
                                    core::Trajectory& scratch);

/// Same, with its own trajectory.
SpeedAngleFamily SweepSpeedForAngle(const core::Scenario& scenario, const SweepOptions& options);

}  // namespace sideswipe::studies
