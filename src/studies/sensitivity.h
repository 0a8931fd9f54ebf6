// One-at-a-time sensitivity of the model's outputs to its uncertain inputs (paper, Discussion:
// "an increase in stiffness from 100 lbf/in to 150 lbf/in generally increased peak accelerations
// ... by about 15 %"; issue 3). Baseline: the scene at its tuned stiffness. Each input of the
// scene's [uncertainty] section (data/uncertainty/defaults.toml) is moved to the low and high end
// of its range and four outputs are recorded (target peak a_x, target delta-V at first
// common velocity, sliding distance, time to common velocity), in two columns:
//  - direct: k held at its tuned value (the effect of the input alone);
//  - re-tuned: k tuned again so the sliding distance still matches the damage (what a user who
//    measured the damage would conclude). The patch width acts only this way (it changes the
//    sliding distance matched); the stiffness itself has no re-tuned column.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "models/model_kind.h"

namespace sideswipe::studies {

/// The outputs a sensitivity case records.
struct SensitivityOutputs {
  double peak_target_ax_mps2 = 0.0;        ///< Target filtered peak a_x, signed [m/s^2].
  double target_delta_v_mps = 0.0;         ///< Target |dV| at first common velocity [m/s].
  double sliding_distance_m = 0.0;         ///< [m].
  double time_to_common_velocity_s = 0.0;  ///< [s].
};

/// Names and units of the four outputs, in the order of SensitivityOutputs.
inline constexpr const char* kSensitivityOutputNames[4] = {
    "target peak a_x", "target delta-V", "sliding distance", "time to common velocity"};

/// Output `index` (0-3) of `outputs` in SI.
double OutputValue(const SensitivityOutputs& outputs, int index);

/// One end (low or high) of one input.
struct SensitivityCase {
  std::string value_text;                     ///< The input's value there, e.g. "0.40".
  double direct_k_N_per_m = 0.0;              ///< Stiffness of the direct column [N/m].
  std::optional<SensitivityOutputs> direct;   ///< Unset when not applicable or failed.
  std::optional<SensitivityOutputs> retuned;  ///< Unset when not applicable or failed.
  std::optional<double> retuned_k_N_per_m;    ///< k after re-tuning [N/m].
  std::string note;                           ///< Why a column is empty, if it failed.
};

/// One uncertain input and its two ends.
struct SensitivityInput {
  std::string name;        ///< e.g. "mu_slide".
  std::string range_text;  ///< e.g. "0.5 +/- 0.1".
  SensitivityCase low;
  SensitivityCase high;
};

struct SensitivityStudy {
  std::string scene_id;
  models::ModelKind model = models::ModelKind::kSpring;
  double tuned_k_N_per_m = 0.0;  ///< Baseline stiffness [N/m].
  SensitivityOutputs baseline;   ///< Outputs at the tuned k.
  std::vector<SensitivityInput> inputs;
  int evaluations = 0;  ///< Simulations run.
};

/// Runs the study on `scenario` with `model` (spring or scene3d; tuned first) over the inputs of
/// its [uncertainty] section but the approach angle (uncertain_inputs.h). Throws InputError (no
/// ranges, smac: it has no k to re-tune) / ModelError as TuneStiffness.
SensitivityStudy RunSensitivity(const core::Scenario& scenario,
                                models::ModelKind model = models::ModelKind::kSpring);

/// Relative change of output `index` from the baseline, or nullopt [-].
std::optional<double> RelativeChange(const SensitivityStudy& study,
                                     const std::optional<SensitivityOutputs>& outputs, int index);

}  // namespace sideswipe::studies
