// Stiffness tuning (paper, Methods "Computational modeling"; docs/model.md "Inverse problems"): the
// lateral contact stiffness k of eq. 1 at which the model's inter-vehicular sliding distance equals
// the measured one, damage length minus contact-patch width, to within 1 mm. The paper updated its
// guess by linear interpolation; here the guess is bracketed and refined by Illinois regula falsi
// (root_finding.h). A stiffer spring builds friction sooner and stops the sliding sooner, so the
// sliding distance falls as k rises: a target longer than the sliding at the softest allowed k,
// or shorter than at the stiffest, has no solution and is reported with the value at that end.
#pragma once

#include <functional>
#include <optional>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "core/units.h"
#include "models/model_kind.h"

namespace sideswipe::studies {

/// Settings of a tuning run.
struct TuneOptions {
  double k_min_N_per_m = 20.0 * core::units::kLbfPerIn_N_per_m;   ///< Softest allowed k [N/m].
  double k_max_N_per_m = 400.0 * core::units::kLbfPerIn_N_per_m;  ///< Stiffest allowed k [N/m].
  double tolerance_m = 1e-3;  ///< Sliding distance tolerance, the paper's 1 mm [m].
  /// Sliding distance to match [m]; unset: the scene's damage length - patch width.
  std::optional<double> target_sliding_m;
  int max_evaluations = 60;  ///< Simulation budget.
  /// Model run: spring or scene3d (both have the spring contact of eq. 1); smac has no k and is
  /// refused (its tuning is kv_tuning.h).
  models::ModelKind model = models::ModelKind::kSpring;
  /// Called after each run with the runs so far (a progress bar for the 3-D scene).
  std::function<void(int)> on_run;
};

/// Result of TuneStiffness.
struct TuneResult {
  double k_N_per_m = 0.0;           ///< Tuned stiffness [N/m].
  double sliding_distance_m = 0.0;  ///< Model sliding distance at k_N_per_m [m].
  double target_sliding_m = 0.0;    ///< Sliding distance matched [m].
  int iterations = 0;               ///< Simulations run.
};

/// Tunes the stiffness of `scenario` (its own k is the first guess). `scratch` is the caller's
/// reused trajectory. Throws InputError when the scene lacks the damage length or patch width or
/// its law has no tunable stiffness; ModelError when no k in [k_min, k_max] reaches the target
/// (naming the end and the sliding distance there) or the solver does not converge.
TuneResult TuneStiffness(const core::Scenario& scenario, const TuneOptions& options,
                         core::Trajectory& scratch);

/// Same, with its own trajectory.
TuneResult TuneStiffness(const core::Scenario& scenario, const TuneOptions& options = {});

}  // namespace sideswipe::studies
