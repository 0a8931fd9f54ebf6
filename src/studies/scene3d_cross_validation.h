// The Bullet 3-D scene checked against the planar model (issue 5): every staged test in rigid mode
// (suspension so stiff that roll and pitch stay under 0.1 deg) beside the planar model at the same
// k, within the tolerances below; and the roll study in suspension mode on a slow and a fast test
// (tolerances: scenes/cross_validation_tolerances.h; target roll, the drop of the striking corner's
// trace on the door, the early-contact force and the peaks against the planar model). Plain values;
// the report formats them.
//
// Trace drop: the damage trace is drawn on the target's door by the bullet's striking corner. A
// point of that corner at a fixed height on the bullet rises by heave_b - c_y sin(roll_b) +
// c_x sin(pitch_b) (c: the corner in the bullet's body frame); the door under it rises by
// heave_t + sigma (w_t/2) sin(roll_t) + s sin(pitch_t) (sigma = +1 for the left side, s the
// contact position). Their difference is how far the trace has moved on the door since first
// contact; negative: the trace bends downward (small-angle formulas, the angles are a few deg).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/trajectory_summary.h"
#include "scenes/cross_validation_tolerances.h"

namespace sideswipe::studies {

/// One test in rigid mode: the planar model and the 3-D scene at the same k.
struct Scene3dCheck {
  std::string id;
  std::string error;  ///< ModelError of either run; empty when both ran.
  core::Summary planar, scene3d;
  double largest_roll_rad = 0.0;  ///< Largest |roll| of either body in the 3-D run [rad].
};

/// One test of the roll study in suspension mode.
struct RollStudy {
  std::string id;
  std::string error;                     ///< ModelError of the suspension run; empty when it ran.
  double suspension_frequency_hz = 0.0;  ///< Target ride frequency, [suspension] [Hz].
  double suspension_damping_ratio = 0.0;
  double peak_roll_rad = 0.0;  ///< Target roll of largest magnitude [rad].
  double peak_roll_t_s = 0.0;
  double roll_at_common_velocity_rad = 0.0;
  double drop_at_common_velocity_m = 0.0;  ///< Trace's rise on the door (negative: dropped).
  double lowest_drop_m = 0.0;              ///< Lowest trace rise over the contact [m].
  double door_rise_at_common_velocity_m = 0.0;
  double corner_rise_at_common_velocity_m = 0.0;
  double early_window_s = 0.0;              ///< "Early contact": [0, this] [s].
  double early_mean_force_planar_N = 0.0;   ///< Mean normal force over the window, planar.
  double early_mean_force_scene3d_N = 0.0;  ///< Same, 3-D suspension.
  core::Summary planar, suspension;
};

/// One scene with body roll: the planar spring model with effects.body_roll against the 3-D scene
/// in suspension mode, the same [suspension] data and k (docs/body-roll.md).
struct RollCheck {
  std::string id;
  std::string error;  ///< Error of either run; empty when both ran.
  core::Summary planar, scene3d;
  core::Summary flat;                  ///< The planar model without roll, same k.
  double flat_early_force_N = 0.0;     ///< Mean normal force over the early window, flat planar.
  double early_window_s = 0.0;         ///< "Early contact": [0, this] [s].
  core::MeasuredValues measured;       ///< The scene's Table 3 values (staged tests).
  double planar_early_force_N = 0.0;   ///< Mean normal force over the early window, planar roll.
  double scene3d_early_force_N = 0.0;  ///< Same, 3-D suspension.
  /// The 3-D trace drop's part from the two bodies' roll alone (no heave or pitch) [m].
  double scene3d_roll_drop_m = 0.0;
};

struct Scene3dCrossValidation {
  scenes::CrossValidationTolerances tolerances = scenes::kCrossValidation;
  scenes::RollCrossValidationTolerances roll_tolerances = scenes::kRollCrossValidation;
  std::vector<Scene3dCheck> checks;    ///< In test order.
  std::vector<RollStudy> roll;         ///< The roll-study tests that ran in rigid mode.
  std::vector<RollCheck> roll_checks;  ///< Planar body roll against 3-D suspension, per scene.
};

/// Whether a check is within every tolerance (and the 3-D run reached a common velocity).
bool WithinTolerances(const Scene3dCheck& check,
                      const scenes::CrossValidationTolerances& tolerances);

/// Each tolerance of a roll check: target peak a_x, peak roll, time to common velocity, sliding
/// distance, trace drop (true: within).
struct RollVerdict {
  bool peak_ax = false, peak_roll = false, common_velocity_time = false, sliding_distance = false,
       trace_drop = false;
  bool All() const {
    return peak_ax && peak_roll && common_velocity_time && sliding_distance && trace_drop;
  }
};
RollVerdict JudgeRoll(const RollCheck& check, const scenes::RollCrossValidationTolerances& tol);

/// The planar body roll against the 3-D suspension scene on `scenario` (at its own k and
/// [suspension] data). Never throws a ModelError or InputError: a failed run carries its message.
RollCheck RunRollCheck(const core::Scenario& scenario);

/// Runs the cross-validation on `scenarios` (each at its scene stiffness), the roll study on
/// `roll_tests` among them, and the body-roll check on every scenario and then on `roll_scenes`
/// (scenes outside the staged tests, data/roll). Never throws a ModelError: a failed run carries
/// its message.
Scene3dCrossValidation RunScene3dCrossValidation(
    const std::vector<core::Scenario>& scenarios,
    const std::vector<std::string>& roll_tests = {"O3", "O6"},
    const std::vector<core::Scenario>& roll_scenes = {});

}  // namespace sideswipe::studies
