// The `sideswipe` command: CLI11 parsing of every subcommand (the only file that includes CLI11;
// each subcommand's work lives in its own <name>_command.cpp) and the mapping of errors to exit
// codes: 0 success, 2 bad input (InputError, bad command line), 3 model failure (ModelError),
// 1 anything else.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/case_command.h"
#include "cli/compare_command.h"
#include "cli/diagnose_command.h"
#include "cli/diagnose_series.h"
#include "cli/digitize_command.h"
#include "cli/reconstruct_command.h"
#include "cli/render_command.h"
#include "cli/reproduce_command.h"
#include "cli/scene_run.h"
#include "cli/sensitivity_command.h"
#include "cli/simulate_command.h"
#include "cli/sweep_command.h"
#include "cli/synth_command.h"
#include "cli/tune_command.h"
#include "cli/vehicle_new_command.h"
#include "core/errors.h"

namespace {

constexpr int kExitInputError = 2;
constexpr int kExitModelError = 3;
constexpr const char* kForceHelp =
    "Replace an output that holds files sideswipe did not write (moved aside until the new one "
    "is complete; docs/outputs.md)";

}  // namespace

int main(int argc, char** argv) {
  using namespace sideswipe;
  CLI::App app{"sideswipe: analysis of low-speed sideswipe collisions (SAE 2004 planar model)"};
  app.set_version_flag("--version", cli::Version());
  app.require_subcommand(1);

  cli::SimulateOptions simulate;
  CLI::App* simulate_cmd = app.add_subcommand("simulate", "Run one scene through one model");
  simulate_cmd->add_option("scene", simulate.scene, "Scene TOML file")->required();
  simulate_cmd->add_option("--model", simulate.model, "Model: spring, smac, scene3d or impulse")
      ->capture_default_str();
  simulate_cmd
      ->add_option("--set", simulate.sets,
                   "Override a scene value, section.key=value (repeatable), e.g. "
                   "contact.stiffness_lbf_per_in=120")
      ->allow_extra_args(false);
  simulate_cmd->add_option("--out", simulate.out_dir, "Output folder (default: out/<scene id>)");
  simulate_cmd->add_flag("--force", simulate.force, kForceHelp);

  cli::ReproduceOptions reproduce;
  cli::CompareOptions compare;
  CLI::App* compare_cmd =
      app.add_subcommand("compare", "Run one scene through several models side by side");
  compare_cmd->add_option("scene", compare.scene, "Scene TOML file")->required();
  compare_cmd
      ->add_option("--models", compare.models,
                   "Models, comma-separated: spring, smac, scene3d, impulse")
      ->delimiter(',')
      ->capture_default_str();
  compare_cmd->add_option("--set", compare.sets,
                          "Override a scene value, section.key=value (repeatable)");
  compare_cmd->add_option("--out", compare.out_dir, "Output folder (default: out/<id>/compare)");
  compare_cmd->add_flag("--force", compare.force, kForceHelp);

  CLI::App* reproduce_cmd =
      app.add_subcommand("reproduce", "Run the paper's staged tests and write the report");
  reproduce_cmd->add_option("--out", reproduce.out_dir, "Output folder")->capture_default_str();
  reproduce_cmd->add_flag("--force", reproduce.force, kForceHelp);
  reproduce_cmd->add_option("--benchmarks", reproduce.benchmarks,
                            "Google Benchmark JSON file, or folder of them, to tabulate "
                            "(scripts/run writes results/bench/)");
  reproduce_cmd->add_option("--data", reproduce.data_dir, "Data folder (holds tests/, vehicles/)")
      ->capture_default_str();
  reproduce_cmd
      ->add_option("--set", reproduce.sets,
                   "Override a value in every test, section.key=value (repeatable)")
      ->allow_extra_args(false);
  reproduce_cmd->add_flag("--quick", reproduce.quick,
                          "For quick checks only: no diagnoses, calibration or EDSMAC-speed "
                          "study, 200 reconstruction samples");
  reproduce_cmd
      ->add_option("--series-stability-runs", reproduce.series_stability_runs,
                   "Re-runs of the series search that check its selection (0-5; each costs a "
                   "whole search, about as long as the rest of the series diagnosis)")
      ->capture_default_str();

  cli::TuneCommandOptions tune;
  CLI::App* tune_cmd =
      app.add_subcommand("tune", "What the model tunes (k; smac: a Kv scale) to match the damage");
  tune_cmd->add_option("scene", tune.scene, "Scene TOML file")->required();
  tune_cmd->add_option("--model", tune.model, "Model: spring, smac or scene3d")
      ->capture_default_str();
  tune_cmd->add_option("--set", tune.sets, "Override a scene value, section.key=value (repeatable)")
      ->allow_extra_args(false);
  tune_cmd->add_option("--k-min-lbf-per-in", tune.k_min_lbf_per_in, "Softest allowed k [lbf/in]")
      ->capture_default_str();
  tune_cmd->add_option("--k-max-lbf-per-in", tune.k_max_lbf_per_in, "Stiffest allowed k [lbf/in]")
      ->capture_default_str();
  tune_cmd->add_option("--kv-scale-min", tune.kv_scale_min, "smac: softest scale on both Kv")
      ->capture_default_str();
  tune_cmd->add_option("--kv-scale-max", tune.kv_scale_max, "smac: stiffest scale on both Kv")
      ->capture_default_str();
  tune_cmd->add_flag("--json", tune.json, "Print one JSON object");

  cli::DiagnoseCommandOptions diagnose;
  CLI::App* diagnose_cmd = app.add_subcommand(
      "diagnose", "Find where model and data disagree and name the missing effect");
  cli::DiagnoseSeriesOptions diagnose_series;
  diagnose_cmd->add_option("scene", diagnose_series.scenes, "Scene TOML file (several: --series)")
      ->required();
  diagnose_cmd->add_option("--measured", diagnose_series.measured,
                           "Measured time series CSV (without: the scene's measured scalars); "
                           "with --series one per scene, '-' for scalars only");
  diagnose_cmd->add_flag("--series", diagnose_series.enabled,
                         "Diagnose the scenes together: shared parameters fitted once");
  diagnose_cmd
      ->add_option("--speed-sigma-kph", diagnose_series.speed_sigma_kph,
                   "--series: 1-sigma uncertainty of the nominal closing speeds [km/h]")
      ->capture_default_str();
  diagnose_cmd
      ->add_option("--patch-sigma-m", diagnose_series.patch_sigma_m,
                   "--series: 1-sigma uncertainty of the contact-patch widths [m]")
      ->capture_default_str();
  diagnose_cmd
      ->add_option(
          "--terms", diagnose_series.terms,
          "--series: terms the search may add (k_per_test, mu_slide_per_pair, effect names)")
      ->delimiter(',');
  diagnose_cmd
      ->add_option("--stability-runs", diagnose_series.stability_runs,
                   "--series: re-runs of the search on perturbations that check the selection "
                   "(0-5, 0: not checked; each costs a whole search)")
      ->capture_default_str();
  diagnose_cmd
      ->add_option("--set", diagnose.sets, "Override a scene value, section.key=value (repeatable)")
      ->allow_extra_args(false);
  diagnose_cmd->add_option("--out", diagnose.out_dir, "Output folder")->capture_default_str();
  diagnose_cmd->add_flag("--force", diagnose.force, kForceHelp);
  diagnose_cmd->add_option("--max-rounds", diagnose.max_rounds, "Effects added at most")
      ->capture_default_str();
  diagnose_cmd->add_flag("--serial", diagnose.serial, "Fit the candidates on one thread");
  diagnose_cmd->add_option("--model", diagnose.model, "Base model: spring, smac or scene3d")
      ->capture_default_str();
  diagnose_cmd
      ->add_option("--carry-over", diagnose.carry_over,
                   "SCENE:CSV of a second case with the same hidden effect (repeatable)")
      ->allow_extra_args(false);
  diagnose_cmd->add_flag("--no-discovery", diagnose.no_discovery,
                         "Library effects only, no discovery of missing terms");

  cli::SynthCommandOptions synth;
  CLI::App* synth_cmd =
      app.add_subcommand("synth", "Measured-like data from the model with a hidden effect");
  synth_cmd->add_option("scene", synth.scene, "Scene TOML file")->required();
  synth_cmd
      ->add_option("--effect", synth.effect,
                   "Effect name (library, or braked_target, cornering_tires, "
                   "speed_friction, bullet_drag, braked_bullet, load_friction, quadratic_drag, "
                   "loading_friction, rebound_push), or none")
      ->capture_default_str();
  synth_cmd->add_option("--param", synth.params, "Effect parameter name=value (repeatable)")
      ->allow_extra_args(false);
  synth_cmd->add_option("--seed", synth.seed, "Noise seed")->capture_default_str();
  synth_cmd->add_option("--noise-scale", synth.noise_scale, "Noise multiplier")
      ->capture_default_str();
  synth_cmd->add_flag("--no-offset", synth.no_offset, "Leave out the constant offsets");
  synth_cmd
      ->add_option("--set", synth.sets, "Override a scene value, section.key=value (repeatable)")
      ->allow_extra_args(false);
  synth_cmd->add_option("--out", synth.out, "Output CSV file")->required();
  synth_cmd->add_flag("--force", synth.force, kForceHelp);
  synth_cmd->add_option("--model", synth.model, "Model that makes the data: spring, smac, scene3d")
      ->capture_default_str();

  cli::SweepCommandOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Approach speed that reproduces the measured sliding distance, for each angle");
  sweep_cmd->add_option("scene", sweep.scene, "Scene TOML file")->required();
  sweep_cmd->add_option("--model", sweep.model, "Model: spring, smac or scene3d")
      ->capture_default_str();
  sweep_cmd->add_option("--set", sweep.sets, "Override a scene value, section.key=value")
      ->allow_extra_args(false);
  sweep_cmd->add_option("--angles", sweep.angles, "Angles first:last:step [deg]")
      ->capture_default_str();
  sweep_cmd->add_flag("--tune", sweep.tune, "Tune k at the test's own angle first (as the paper)");
  sweep_cmd->add_option("--speed-min-kph", sweep.speed_min_kph, "Slowest speed searched [km/h]")
      ->capture_default_str();
  sweep_cmd->add_option("--speed-max-kph", sweep.speed_max_kph, "Fastest speed searched [km/h]")
      ->capture_default_str();
  sweep_cmd->add_option("--out", sweep.out_dir, "Output folder (default: out/<id>/sweep)");
  sweep_cmd->add_flag("--force", sweep.force, kForceHelp);

  cli::SensitivityCommandOptions sensitivity;
  CLI::App* sensitivity_cmd = app.add_subcommand(
      "sensitivity", "How the outputs move with each uncertain input (k held and re-tuned)");
  sensitivity_cmd->add_option("scene", sensitivity.scene, "Scene TOML file")->required();
  sensitivity_cmd->add_option("--model", sensitivity.model, "Model: spring or scene3d")
      ->capture_default_str();
  sensitivity_cmd->add_option("--set", sensitivity.sets, "Override a scene value")
      ->allow_extra_args(false);
  sensitivity_cmd->add_option("--out", sensitivity.out_dir,
                              "Output folder (default: out/<id>/sensitivity)");
  sensitivity_cmd->add_flag("--force", sensitivity.force, kForceHelp);

  cli::ReconstructCommandOptions reconstruct;
  CLI::App* reconstruct_cmd = app.add_subcommand(
      "reconstruct", "Closing-speed interval that the damage allows (Monte Carlo)");
  reconstruct_cmd->add_option("scene", reconstruct.scene, "Scene TOML file")->required();
  reconstruct_cmd->add_option("--model", reconstruct.model, "Model: spring, smac or scene3d")
      ->capture_default_str();
  reconstruct_cmd->add_option("--set", reconstruct.sets, "Override a scene value")
      ->allow_extra_args(false);
  // Each range flag replaces that input's range of the scene's [uncertainty] section.
  reconstruct_cmd->add_option("--angle-deg", reconstruct.angle_deg, "Approach angle lo:hi [deg]");
  reconstruct_cmd->add_option("--k-lbf-per-in", reconstruct.k_lbf_per_in, "Stiffness lo:hi");
  reconstruct_cmd->add_option("--patch-width-m", reconstruct.patch_width_m, "Patch width lo:hi");
  reconstruct_cmd->add_option("--mu-slide-half-range", reconstruct.mu_slide_half_range,
                              "mu_slide = scene +/- this");
  reconstruct_cmd->add_option("--mu-tire-half-range", reconstruct.mu_tire_half_range,
                              "mu_tire = scene +/- this");
  reconstruct_cmd->add_option("--mass-fraction", reconstruct.mass_fraction,
                              "Masses = scene * (1 +/- this)");
  reconstruct_cmd->add_option("--yaw-inertia-fraction", reconstruct.yaw_inertia_fraction,
                              "Yaw inertias = scene * (1 +/- this)");
  reconstruct_cmd->add_option("--contact-half-range-m", reconstruct.contact_half_range_m,
                              "Initial contact point = scene +/- this [m]");
  reconstruct_cmd->add_option("--samples", reconstruct.samples,
                              "Monte Carlo samples (default 1000; scene3d 200)");
  reconstruct_cmd->add_option("--seed", reconstruct.seed, "Seed (reproducible results)")
      ->capture_default_str();
  reconstruct_cmd->add_option("--threads", reconstruct.threads, "Worker threads")
      ->capture_default_str();
  reconstruct_cmd->add_option("--out", reconstruct.out_dir,
                              "Output folder (default: out/<id>/reconstruct)");
  reconstruct_cmd->add_flag("--force", reconstruct.force, kForceHelp);
  reconstruct_cmd
      ->add_option("--method", reconstruct.method,
                   "auto, root-solve, prior-sampling (posterior, docs/reconstruction.md) "
                   "or pushforward (unweighted solutions)")
      ->capture_default_str();
  reconstruct_cmd->add_option("--min-ess", reconstruct.min_ess,
                              "Smallest effective sample size accepted (default 30, at most "
                              "--samples / 2)");
  reconstruct_cmd->add_option("--speed-prior-kph", reconstruct.speed_prior_kph,
                              "Prior on the approach speed lo:hi [km/h] (default: [evidence] "
                              "approach_speed_prior, else 0.5:60)");

  cli::RenderOptions render;
  CLI::App* render_cmd =
      app.add_subcommand("render", "Render a run offscreen to MP4, GIF or PNG frames");
  render_cmd->add_option("scene", render.scene, "Scene TOML file")->required();
  render_cmd->add_option("--model", render.model, "Model: spring, smac, scene3d")
      ->capture_default_str();
  render_cmd
      ->add_option("--view", render.view,
                   "auto (presentation for a video, overhead for PNG frames), presentation, "
                   "overhead, perspective or both")
      ->capture_default_str();
  render_cmd->add_option("--compare", render.compare, "Second model drawn beside the first");
  render_cmd->add_option("--fps", render.fps, "Frames per second of simulated time")
      ->capture_default_str();
  render_cmd->add_option("--size", render.size, "Frame size WxH [px]")->capture_default_str();
  render_cmd->add_option("--scale-mm-per-px", render.scale_mm_per_px,
                         "Overhead camera scale [mm/px] (default: fit the event)");
  render_cmd->add_option("--end-s", render.end_s, "Last rendered time [s] (default: whole run)");
  render_cmd->add_option("--still-s", render.still_s,
                         "Only the frame at this time [s], to --out X.png");
  render_cmd
      ->add_option("--samples", render.samples,
                   "Antialiasing samples per pixel: 1, 2 or 4 (1 draws PNG frames for "
                   "digitising several times faster)")
      ->capture_default_str();
  render_cmd->add_option("--out", render.out,
                         "FILE.mp4, FILE.gif or DIR/ for PNG frames (default: "
                         "out/<id>/<id>_<model>.mp4); a poster PNG is written beside it");
  render_cmd->add_flag("--force", render.force, kForceHelp);
  render_cmd->add_option("--set", render.sets, "Override a scene value, section.key=value");

  cli::DigitizeCommandOptions digitize;
  CLI::App* digitize_cmd = app.add_subcommand(
      "digitize", "Kinematics from rendered overhead frames (roof markers), checked against a run");
  digitize_cmd->add_option("frames", digitize.frames_dir, "Folder of frame_*.png")->required();
  digitize_cmd->add_option("--scale-mm-per-px", digitize.scale_mm_per_px, "Camera scale [mm/px]")
      ->required();
  digitize_cmd->add_option("--fps", digitize.fps, "Frame rate [1/s]")->capture_default_str();
  digitize_cmd->add_option("--window-ms", digitize.window_ms, "Half width of the velocity fit [ms]")
      ->capture_default_str();
  digitize_cmd->add_option("--compare", digitize.compare, "timeseries.csv of the simulated run");
  digitize_cmd->add_option("--out", digitize.out_dir, "Output folder (default: the frames folder)");
  digitize_cmd->add_flag("--force", digitize.force, kForceHelp);

  cli::CaseCommandOptions case_options;
  CLI::App* case_cmd = app.add_subcommand(
      "case", "A real case from its evidence to one self-contained HTML report (docs/case.md)");
  case_cmd->add_option("case_file", case_options.case_file, "Case TOML file");
  case_cmd->add_option("--out", case_options.out_dir, "Output folder (default: out/<id>/case)");
  case_cmd->add_flag("--force", case_options.force, kForceHelp);
  case_cmd->add_option("--samples", case_options.samples, "Reconstruction samples")
      ->capture_default_str();
  case_cmd->add_option("--seed", case_options.seed, "Seed (reproducible results)")
      ->capture_default_str();
  case_cmd->add_option("--threads", case_options.threads, "Worker threads")->capture_default_str();
  case_cmd->add_option("--size", case_options.size, "Animation frame size WxH [px]")
      ->capture_default_str();
  case_cmd->add_option("--fps", case_options.fps, "Animation frame rate")->capture_default_str();
  case_cmd->add_flag("--no-animation", case_options.no_animation, "Leave out the animation");
  case_cmd->add_option("--set", case_options.sets, "Override a case value, section.key=value")
      ->allow_extra_args(false);
  cli::CaseNewOptions case_new;
  CLI::App* case_new_cmd =
      case_cmd->add_subcommand("new", "Write a commented case-file template for two vehicles");
  case_new_cmd->add_option("--bullet", case_new.bullet, "Striking vehicle's file")->required();
  case_new_cmd->add_option("--target", case_new.target, "Struck vehicle's file")->required();
  case_new_cmd->add_option("--out", case_new.out, "Case file to write")->required();
  case_new_cmd->add_flag("--force", case_new.force, kForceHelp);
  case_new_cmd->add_option("--id", case_new.id, "Case id")->capture_default_str();
  case_new_cmd->add_option("--data", case_new.data_dir, "Data folder (uncertainty/, smac/)")
      ->capture_default_str();

  cli::VehicleNewOptions vehicle_new;
  CLI::App* vehicle_cmd = app.add_subcommand("vehicle", "Vehicle files");
  vehicle_cmd->require_subcommand(1);
  CLI::App* vehicle_new_cmd = vehicle_cmd->add_subcommand(
      "new", "A vehicle file from a spec sheet, the other values estimated by stated rules");
  vehicle_new_cmd->add_option("--mass-kg", vehicle_new.mass_kg, "Mass [kg]")->required();
  vehicle_new_cmd->add_option("--length-m", vehicle_new.length_m, "Overall length [m]")->required();
  vehicle_new_cmd->add_option("--width-m", vehicle_new.width_m, "Overall width [m]")->required();
  vehicle_new_cmd->add_option("--wheelbase-m", vehicle_new.wheelbase_m, "Wheelbase [m]")
      ->required();
  vehicle_new_cmd->add_option("--height-m", vehicle_new.height_m, "Overall height [m]");
  vehicle_new_cmd->add_option("--front-weight-fraction", vehicle_new.front_weight_fraction,
                              "Share of the weight on the front axle");
  vehicle_new_cmd->add_option("--cg-height-m", vehicle_new.cg_height_m, "CG height [m]");
  vehicle_new_cmd->add_option("--track-m", vehicle_new.track_m, "Track, front and rear [m]");
  vehicle_new_cmd->add_option("--front-overhang-m", vehicle_new.front_overhang_m,
                              "Front axle to front bumper [m]");
  vehicle_new_cmd->add_option("--wheel-radius-m", vehicle_new.wheel_radius_m,
                              "Loaded tire radius [m]");
  vehicle_new_cmd->add_option("--name", vehicle_new.name, "Vehicle name")->capture_default_str();
  vehicle_new_cmd->add_option("--source", vehicle_new.source, "Where the given values come from")
      ->capture_default_str();
  vehicle_new_cmd->add_option("--rules", vehicle_new.rules, "Estimation rules file")
      ->capture_default_str();
  vehicle_new_cmd->add_option("--out", vehicle_new.out, "Vehicle file to write")->required();
  vehicle_new_cmd->add_flag("--force", vehicle_new.force, kForceHelp);

  if (argc > 1 && argv[1][0] != '-') {  // CLI11 alone would not name the unknown word
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "sideswipe: error: unknown command \"" << argv[1] << "\"; expected one of "
                << names << " (sideswipe --help)\n";
      return kExitInputError;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitInputError;
  }

  try {
    if (*simulate_cmd) return cli::RunSimulate(simulate);
    if (*compare_cmd) return cli::RunCompare(compare);
    if (*reproduce_cmd) return cli::RunReproduce(reproduce);
    if (*tune_cmd) return cli::RunTune(tune);
    if (*sweep_cmd) return cli::RunSweep(sweep);
    if (*sensitivity_cmd) return cli::RunSensitivity(sensitivity);
    if (*reconstruct_cmd) return cli::RunReconstruct(reconstruct);
    if (*render_cmd) return cli::RunRender(render);
    if (*digitize_cmd) return cli::RunDigitize(digitize);
    if (*diagnose_cmd) return cli::RunDiagnoseOrSeries(diagnose_series, diagnose);
    if (*synth_cmd) return cli::RunSynth(synth);
    if (*case_new_cmd) return cli::RunCaseNew(case_new);
    if (*case_cmd) {
      if (case_options.case_file.empty()) {
        throw core::InputError("case", "nothing", "a case file (or `case new`)");
      }
      return cli::RunCase(case_options);
    }
    if (*vehicle_new_cmd) return cli::RunVehicleNew(vehicle_new);
  } catch (const core::InputError& e) {
    std::cerr << "sideswipe: error: " << e.what() << "\n";
    return kExitInputError;
  } catch (const core::ModelError& e) {
    std::cerr << "sideswipe: model error: " << e.what() << "\n";
    return kExitModelError;
  } catch (const std::exception& e) {
    std::cerr << "sideswipe: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
