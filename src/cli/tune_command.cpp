// The tune subcommand (see tune_command.h).
#include "cli/tune_command.h"

#include <iostream>
#include <optional>

#include "cli/progress_bar.h"
#include "cli/scene_run.h"
#include "core/errors.h"
#include "core/scenario_loader.h"
#include "core/scene_schema.h"
#include "core/units.h"
#include "models/model_kind.h"
#include "studies/damage_match.h"
#include "studies/model_tuning.h"

namespace sideswipe::cli {

int RunTune(const TuneCommandOptions& options) {
  using core::units::kLbfPerIn2_N_per_m2;
  using core::units::kLbfPerIn_N_per_m;
  const models::ModelKind model = models::ParseModelKind(options.model, "--model");
  studies::RequireDamageMeasure(model, "tune");
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  // Within the range a scene's contact stiffness may take (docs/input-bounds.md).
  const core::KeySpec& k_spec = *core::MatchKey("contact", "stiffness_lbf_per_in").spec;
  const double softest = k_spec.lo / kLbfPerIn_N_per_m, stiffest = k_spec.hi / kLbfPerIn_N_per_m;
  if (!(options.k_min_lbf_per_in >= softest) ||
      !(options.k_max_lbf_per_in > options.k_min_lbf_per_in) ||
      !(options.k_max_lbf_per_in <= stiffest)) {
    throw core::InputError("--k-min-lbf-per-in/--k-max-lbf-per-in",
                           Format("%g/%g", options.k_min_lbf_per_in, options.k_max_lbf_per_in),
                           Format("%g <= k-min < k-max <= %g [lbf/in]", softest, stiffest));
  }
  studies::ModelTuneOptions tune;
  tune.model = model;
  tune.k_min_N_per_m = options.k_min_lbf_per_in * kLbfPerIn_N_per_m;
  tune.k_max_N_per_m = options.k_max_lbf_per_in * kLbfPerIn_N_per_m;
  tune.kv_scale_min = options.kv_scale_min;
  tune.kv_scale_max = options.kv_scale_max;
  std::optional<ProgressBar> bar;
  if (model == models::ModelKind::kScene3d) {
    bar.emplace("tune " + scenario.id + " (scene3d runs)");
    tune.on_run = [&bar, budget = tune.max_evaluations](int runs) { bar->Update(runs, budget); };
  }
  core::Trajectory scratch;
  const studies::ModelTuneResult r = studies::TuneModel(scenario, tune, scratch);
  if (bar) bar->Finish();
  const std::string name = models::ModelName(model);
  const std::string tuned = studies::TunedParameterName(model);
  const bool smac = model == models::ModelKind::kSmac;
  if (options.json) {
    if (smac) {
      std::cout << Format(
          "{\"model\": \"%s\", \"tuned\": \"%s\", \"value\": %.6g, \"value_lo\": %.6g, "
          "\"value_hi\": %.6g, \"bracketed\": %s, ",
          name.c_str(), tuned.c_str(), r.value, r.value_lo, r.value_hi,
          r.bracketed() ? "true" : "false");
      std::cout << Format(
          "\"bullet_kv_lbf_per_in2\": %.6g, \"target_kv_lbf_per_in2\": %.6g, "
          "\"damage_length_m\": %.6g, \"target_damage_length_m\": %.6g, "
          "\"half_ray_width_m\": %.6g, \"iterations\": %d}\n",
          r.bullet_kv_N_per_m2 / kLbfPerIn2_N_per_m2, r.target_kv_N_per_m2 / kLbfPerIn2_N_per_m2,
          r.measure_m, r.target_m, r.half_ray_width_m, r.iterations);
      return 0;
    }
    const double k_lbf = r.value / kLbfPerIn_N_per_m;
    std::cout << Format(
        "{\"k_lbf_per_in\": %.6g, \"k_N_per_m\": %.6g, \"sliding_distance_m\": %.6g, "
        "\"iterations\": %d, ",
        k_lbf, r.value, r.measure_m, r.iterations);
    std::cout << Format("\"model\": \"%s\", \"tuned\": \"%s\", \"value\": %.6g}\n", name.c_str(),
                        tuned.c_str(), k_lbf);
    return 0;
  }
  const core::MeasuredValues& m = scenario.measured;
  if (smac) {
    std::cout << Format("%s (smac): Kv scale %.4f", scenario.id.c_str(), r.value);
    if (r.bracketed()) {
      std::cout << Format(" (no 1 mm root: scales %.4f - %.4f", r.value_lo, r.value_hi)
                << Format(" give the measured length within half a ray's width, %.1f mm)",
                          1e3 * r.half_ray_width_m);
    }
    std::cout << Format(" after %d runs\n", r.iterations);
    std::cout << Format("  bullet Kv %.2f lbf/in^2, target Kv %.2f lbf/in^2\n",
                        r.bullet_kv_N_per_m2 / kLbfPerIn2_N_per_m2,
                        r.target_kv_N_per_m2 / kLbfPerIn2_N_per_m2);
    std::cout << Format("  damage length (crushed extent) %.4f m, measured %.4f m\n", r.measure_m,
                        r.target_m);
    return 0;
  }
  const double k_lbf = r.value / kLbfPerIn_N_per_m;
  std::cout << Format("%s%s: tuned k = %.2f lbf/in = %.0f N/m after %d iterations\n",
                      scenario.id.c_str(),
                      model == models::ModelKind::kSpring ? "" : (" (" + name + ")").c_str(), k_lbf,
                      r.value, r.iterations);
  std::cout << Format("  sliding distance %.4f m, target %.4f m (damage %.3f m - patch %.3f m)\n",
                      r.measure_m, r.target_m, m.damage_length_m.value_or(0.0),
                      m.patch_width_m.value_or(0.0));
  return 0;
}

}  // namespace sideswipe::cli
