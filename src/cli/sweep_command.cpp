// The sweep subcommand (see sweep_command.h). Inputs are validated before any file is written.
#include "cli/sweep_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/output_request.h"
#include "cli/progress_bar.h"
#include "cli/scene_run.h"
#include "cli/study_provenance.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "core/scenario_loader.h"
#include "core/units.h"
#include "models/model_kind.h"
#include "models/model_run.h"
#include "report/speed_angle_csv.h"
#include "report/study_plots.h"
#include "studies/damage_match.h"
#include "studies/speed_for_angle.h"
#include "studies/study_run.h"

namespace sideswipe::cli {

int RunSweep(const SweepCommandOptions& options) {
  using core::units::kDeg_rad;
  using core::units::kKph_mps;
  const models::ModelKind model = models::ParseModelKind(options.model, "--model");
  studies::RequireDamageMeasure(model, "sweep");
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  models::RequireCanRun(scenario, model);
  studies::SweepOptions sweep;
  sweep.solve.model = model;
  sweep.angles = studies::ParseAngleRange(options.angles, "--angles");
  sweep.tune_first = options.tune;
  if (!(options.speed_min_kph > 0.0) || !(options.speed_max_kph > options.speed_min_kph)) {
    throw core::InputError("--speed-min-kph/--speed-max-kph",
                           Format("%g/%g", options.speed_min_kph, options.speed_max_kph),
                           "0 < min < max");
  }
  sweep.solve.speed_min_mps = options.speed_min_kph * kKph_mps;
  sweep.solve.speed_max_mps = options.speed_max_kph * kKph_mps;
  studies::MeasuredDamage_m(scenario, model);  // InputError before any output
  const std::filesystem::path dir = options.out_dir.empty()
                                        ? std::filesystem::path("out") / scenario.id / "sweep"
                                        : std::filesystem::path(options.out_dir);
  core::OutputFolder folder(dir,
                            OutputRequestFor("sweep", options.force, ScenarioInputs(scenario)));

  std::optional<ProgressBar> bar;
  if (model == models::ModelKind::kScene3d) {
    bar.emplace("sweep " + scenario.id + " (scene3d, angles)");
    sweep.progress = [&bar](int done, int total) { bar->Update(done, total); };
  }
  const studies::SpeedAngleFamily family = studies::SweepSpeedForAngle(scenario, sweep);
  if (bar) bar->Finish();
  const bool smac = model == models::ModelKind::kSmac;
  const std::filesystem::path& stage = folder.staging();
  core::WriteFileAtomically(stage / "speed_angle.csv", report::SpeedAngleCsv(family));
  WriteStudyProvenance(
      stage, "sweep", scenario,
      {{"model", JsonString(models::ModelName(model))},
       {"angles_deg", JsonString(options.angles)},
       {"tune_first", options.tune ? "true" : "false"},
       {"k_lbf_per_in", Format("%.6g", family.k_N_per_m / core::units::kLbfPerIn_N_per_m)},
       {"kv_scale", Format("%.6g", family.kv_scale)},
       {"target_sliding_m", Format("%.6g", family.target_sliding_m)}});
  const auto plot_error = report::PlotSpeedAngleFamilies(stage, "speed_angle", {family});
  folder.Commit();

  if (smac) {
    std::cout << Format(
        "%s (smac): speed for the measured damage length %.3f m (crushed extent) "
        "at Kv scale %.4f%s\n",
        scenario.id.c_str(), family.target_sliding_m, family.kv_scale,
        family.k_tuned ? " (tuned at the test's own angle)" : "");
    std::cout << "  the crushed extent steps by one ray's width: where no 1 mm root exists the "
                 "speeds giving the length within half a ray's width are shown as a bracket\n";
  } else {
    std::cout << Format(
        "%s%s: speed for the measured sliding distance %.3f m at k = %.1f lbf/in%s\n",
        scenario.id.c_str(), model == models::ModelKind::kScene3d ? " (scene3d)" : "",
        family.target_sliding_m, family.k_N_per_m / core::units::kLbfPerIn_N_per_m,
        family.k_tuned ? " (tuned at the test's own angle)" : "");
  }
  std::cout << (smac ? "  angle deg   approach km/h   closing km/h   damage m   bracket km/h\n"
                     : "  angle deg   approach km/h   closing km/h   sliding m\n");
  for (const studies::SpeedSolution& s : family.points) {
    const bool own = std::abs(s.approach_angle_rad - family.scene_angle_rad) < 1e-9;
    if (s.solved) {
      const std::string bracket =
          s.on_step() ? Format("   (a step: %.3f -> %.3f m)", s.step_below_m, s.step_above_m)
          : s.bracketed()
              ? Format("   %.2f - %.2f", s.speed_lo_mps / kKph_mps, s.speed_hi_mps / kKph_mps)
              : std::string(smac ? "   (1 mm root)" : "");
      std::cout << Format("  %9.2f   %13.2f   %12.2f   %9.4f%s%s\n",
                          s.approach_angle_rad / kDeg_rad, s.approach_speed_mps / kKph_mps,
                          s.closing_speed_mps / kKph_mps, s.sliding_distance_m, bracket.c_str(),
                          own ? "   <- test's own angle" : "");
    } else {
      std::cout << Format("  %9.2f   no solution: %s\n", s.approach_angle_rad / kDeg_rad,
                          s.note.c_str());
    }
  }
  std::cout << Format("  %d simulations; test: %.2f km/h at %.1f deg\n", family.evaluations,
                      family.scene_speed_mps / kKph_mps, family.scene_angle_rad / kDeg_rad);
  std::cout << "wrote " << (dir / "speed_angle.csv").string();
  if (plot_error) {
    std::cout << "\n";
    std::cerr << "sideswipe: warning: " << *plot_error << "\n";
  } else {
    std::cout << ", " << (dir / "speed_angle.png").string() << "\n";
  }
  return 0;
}

}  // namespace sideswipe::cli
