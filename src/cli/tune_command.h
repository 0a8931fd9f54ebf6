// `sideswipe tune SCENE [--set path=value ...] [--k-min-lbf-per-in 20] [--k-max-lbf-per-in 400]
// [--json]`: the contact stiffness at which the model's sliding distance equals the measured
// damage length minus patch width within 1 mm (studies/stiffness_tuning.h). Prints k in lbf/in and
// N/m, the sliding distance and the iterations; with --json one object {"k_lbf_per_in",
// "k_N_per_m", "sliding_distance_m", "iterations"}.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct TuneCommandOptions {
  std::string scene;                ///< Scene TOML file.
  std::vector<std::string> sets;    ///< --set overrides.
  double k_min_lbf_per_in = 20.0;   ///< Softest allowed k [lbf/in].
  double k_max_lbf_per_in = 400.0;  ///< Stiffest allowed k [lbf/in].
  bool json = false;                ///< Print JSON instead of text.
};

/// Runs the subcommand; returns 0. Throws InputError (bad scene, no damage length or patch width)
/// or ModelError (no k in the range reaches the target).
int RunTune(const TuneCommandOptions& options);

}  // namespace sideswipe::cli
