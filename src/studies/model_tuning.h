// What `tune` adjusts, declared per model (docs/model.md "Inverse problems"): the spring stiffness
// k of eq. 1 for spring and scene3d (stiffness_tuning.h, matched to the sliding distance within
// 1 mm), and for smac one scale factor on both crush stiffnesses Kv (bullet_kv and target_kv),
// matched to the crush model's own damage length. That length is a staircase in the scale
// (staircase_root.h): where no 1 mm root exists the result is the bracket of scales that give the
// measured length within half a ray's width, and says so.
#pragma once

#include <functional>
#include <string>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "core/units.h"
#include "models/model_kind.h"
#include "studies/staircase_root.h"

namespace sideswipe::studies {

/// The tuned parameter's JSON name: "k_lbf_per_in" (spring, scene3d) or "kv_scale" (smac).
std::string TunedParameterName(models::ModelKind model);

struct ModelTuneOptions {
  models::ModelKind model = models::ModelKind::kSpring;
  double k_min_N_per_m = 20.0 * core::units::kLbfPerIn_N_per_m;   ///< spring/scene3d [N/m].
  double k_max_N_per_m = 400.0 * core::units::kLbfPerIn_N_per_m;  ///< spring/scene3d [N/m].
  double kv_scale_min = 0.05;       ///< smac: softest scale on both Kv [-].
  double kv_scale_max = 20.0;       ///< smac: stiffest scale [-].
  int max_evaluations = 60;         ///< Budget of each solve.
  std::function<void(int)> on_run;  ///< Called after each run with the runs so far.
};

struct ModelTuneResult {
  models::ModelKind model = models::ModelKind::kSpring;
  double value = 0.0;  ///< k [N/m], or the Kv scale [-] (the bracket's middle when bracketed).
  /// smac: how the scale was found (kRoot: a 1 mm root; kWindow: [value_lo, value_hi]).
  StaircaseResult::Status status = StaircaseResult::Status::kRoot;
  double value_lo = 0.0, value_hi = 0.0;  ///< The bracket (both = value for a root).
  double measure_m = 0.0;                 ///< The model's measure at `value` [m].
  double target_m = 0.0;                  ///< Measured value matched [m].
  double half_ray_width_m = 0.0;          ///< smac: half a ray's width at the crushed ends [m].
  double bullet_kv_N_per_m2 = 0.0;        ///< smac: tuned bullet Kv [N/m^2].
  double target_kv_N_per_m2 = 0.0;        ///< smac: tuned target Kv [N/m^2].
  int iterations = 0;                     ///< Runs.
  bool bracketed() const { return value_hi > value_lo; }
};

/// Tunes `scenario` for `options.model`. Throws InputError (missing damage length, a law without a
/// stiffness, a model without a [smac] section) and ModelError (no value in the range reaches the
/// target, or one step of the crushed extent jumps over it: the message names the step).
ModelTuneResult TuneModel(const core::Scenario& scenario, const ModelTuneOptions& options,
                          core::Trajectory& scratch);

/// `scenario` with the tuned value applied (k, or both Kv scaled).
core::Scenario WithTuned(const core::Scenario& scenario, const ModelTuneResult& tuned);

}  // namespace sideswipe::studies
