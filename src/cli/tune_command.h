// `sideswipe tune SCENE [--model spring|smac|scene3d] [--set path=value ...] [--k-min-lbf-per-in
// 20]
// [--k-max-lbf-per-in 400] [--kv-scale-min 0.05] [--kv-scale-max 20] [--json]`: what the model
// declares tunable (studies/model_tuning.h) matched to the measured damage. spring and scene3d: the
// contact stiffness k at which the sliding distance equals the damage length minus the patch
// width within 1 mm; smac: one scale on both crush stiffnesses Kv at which the crushed extent
// equals the damage length (a 1 mm root, or else the bracket of scales within half a ray's width,
// said so). With --json one object: the spring keys {"k_lbf_per_in", "k_N_per_m",
// "sliding_distance_m", "iterations"} (spring, scene3d) and {"model", "tuned", "value"}; smac adds
// "bullet_kv_lbf_per_in2", "target_kv_lbf_per_in2", "value_lo", "value_hi", "bracketed",
// "damage_length_m", "target_damage_length_m", "half_ray_width_m". scene3d shows progress on
// stderr.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct TuneCommandOptions {
  std::string scene;                ///< Scene TOML file.
  std::vector<std::string> sets;    ///< --set overrides.
  std::string model = "spring";     ///< --model.
  double k_min_lbf_per_in = 20.0;   ///< Softest allowed k [lbf/in].
  double k_max_lbf_per_in = 400.0;  ///< Stiffest allowed k [lbf/in].
  double kv_scale_min = 0.05;       ///< smac: softest scale on both Kv [-].
  double kv_scale_max = 20.0;       ///< smac: stiffest scale [-].
  bool json = false;                ///< Print JSON instead of text.
};

/// Runs the subcommand; returns 0. Throws InputError (bad scene, no damage length or patch width)
/// or ModelError (no value in the range reaches the target).
int RunTune(const TuneCommandOptions& options);

}  // namespace sideswipe::cli
