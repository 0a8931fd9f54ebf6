// The tune subcommand (see tune_command.h).
#include "cli/tune_command.h"

#include <iostream>

#include "cli/scene_run.h"
#include "core/errors.h"
#include "core/scenario_loader.h"
#include "core/units.h"
#include "studies/stiffness_tuning.h"

namespace sideswipe::cli {

int RunTune(const TuneCommandOptions& options) {
  using core::units::kLbfPerIn_N_per_m;
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  if (!(options.k_min_lbf_per_in > 0.0) || !(options.k_max_lbf_per_in > options.k_min_lbf_per_in)) {
    throw core::InputError("--k-min-lbf-per-in/--k-max-lbf-per-in",
                           Format("%g/%g", options.k_min_lbf_per_in, options.k_max_lbf_per_in),
                           "0 < k-min < k-max");
  }
  studies::TuneOptions tune;
  tune.k_min_N_per_m = options.k_min_lbf_per_in * kLbfPerIn_N_per_m;
  tune.k_max_N_per_m = options.k_max_lbf_per_in * kLbfPerIn_N_per_m;
  const studies::TuneResult r = studies::TuneStiffness(scenario, tune);
  const double k_lbf = r.k_N_per_m / kLbfPerIn_N_per_m;
  if (options.json) {
    std::cout << Format(
        "{\"k_lbf_per_in\": %.6g, \"k_N_per_m\": %.6g, \"sliding_distance_m\": %.6g, "
        "\"iterations\": %d}\n",
        k_lbf, r.k_N_per_m, r.sliding_distance_m, r.iterations);
    return 0;
  }
  const core::MeasuredValues& m = scenario.measured;
  std::cout << Format("%s: tuned k = %.2f lbf/in = %.0f N/m after %d iterations\n",
                      scenario.id.c_str(), k_lbf, r.k_N_per_m, r.iterations);
  std::cout << Format("  sliding distance %.4f m, target %.4f m (damage %.3f m - patch %.3f m)\n",
                      r.sliding_distance_m, r.target_sliding_m, m.damage_length_m.value_or(0.0),
                      m.patch_width_m.value_or(0.0));
  return 0;
}

}  // namespace sideswipe::cli
