// The sweep subcommand (see sweep_command.h). Inputs are validated before any file is written.
#include "cli/sweep_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli/scene_run.h"
#include "cli/study_provenance.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/scenario_loader.h"
#include "core/units.h"
#include "report/study_plots.h"
#include "studies/speed_for_angle.h"
#include "studies/study_run.h"

namespace sideswipe::cli {

int RunSweep(const SweepCommandOptions& options) {
  using core::units::kDeg_rad;
  using core::units::kKph_mps;
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  studies::SweepOptions sweep;
  sweep.angles = studies::ParseAngleRange(options.angles, "--angles");
  sweep.tune_first = options.tune;
  if (!(options.speed_min_kph > 0.0) || !(options.speed_max_kph > options.speed_min_kph)) {
    throw core::InputError("--speed-min-kph/--speed-max-kph",
                           Format("%g/%g", options.speed_min_kph, options.speed_max_kph),
                           "0 < min < max");
  }
  sweep.solve.speed_min_mps = options.speed_min_kph * kKph_mps;
  sweep.solve.speed_max_mps = options.speed_max_kph * kKph_mps;
  studies::MeasuredSlidingDistance_m(scenario);  // InputError before any output
  const std::filesystem::path dir = options.out_dir.empty()
                                        ? std::filesystem::path("out") / scenario.id / "sweep"
                                        : std::filesystem::path(options.out_dir);

  const studies::SpeedAngleFamily family = studies::SweepSpeedForAngle(scenario, sweep);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir.string() + ": cannot create folder (" + ec.message() + ")");
  core::WriteFileAtomically(dir / "speed_angle.csv", studies::SpeedAngleCsv(family));
  WriteStudyProvenance(
      dir, "sweep", scenario,
      {{"angles_deg", JsonString(options.angles)},
       {"tune_first", options.tune ? "true" : "false"},
       {"k_lbf_per_in", Format("%.6g", family.k_N_per_m / core::units::kLbfPerIn_N_per_m)},
       {"target_sliding_m", Format("%.6g", family.target_sliding_m)}});
  const auto plot_error = report::PlotSpeedAngleFamilies(dir, "speed_angle", {family});

  std::cout << Format("%s: speed for the measured sliding distance %.3f m at k = %.1f lbf/in%s\n",
                      scenario.id.c_str(), family.target_sliding_m,
                      family.k_N_per_m / core::units::kLbfPerIn_N_per_m,
                      family.k_tuned ? " (tuned at the test's own angle)" : "");
  std::cout << "  angle deg   approach km/h   closing km/h   sliding m\n";
  for (const studies::SpeedSolution& s : family.points) {
    const bool own = std::abs(s.approach_angle_rad - family.scene_angle_rad) < 1e-9;
    if (s.solved) {
      std::cout << Format("  %9.2f   %13.2f   %12.2f   %9.4f%s\n", s.approach_angle_rad / kDeg_rad,
                          s.approach_speed_mps / kKph_mps, s.closing_speed_mps / kKph_mps,
                          s.sliding_distance_m, own ? "   <- test's own angle" : "");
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
