// `sideswipe reconstruct SCENE [--angle-deg 10:20] [--k-lbf-per-in 100:150] [--patch-width-m
// 0.10:0.20] [--samples N] [--seed S] [--threads T] [--out DIR] [--set ...]`: Monte Carlo interval
// of the closing speed that the scene's measured damage length allows (studies/reconstruction.h).
// Prints the 5/50/95 percentiles of closing speed, target delta-V and target peak a_x; writes
// DIR/reconstruction.md, DIR/samples.csv, DIR/closing_speed_histogram.png (+ .gp, .dat) and
// DIR/provenance.json (default DIR: out/<scene id>/reconstruct). A progress bar goes to stderr.
// Scenes' [uncertainty] section is reserved but not read by the loader yet: ranges come from flags.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sideswipe::cli {

struct ReconstructCommandOptions {
  std::string scene;                        ///< Scene TOML file.
  std::vector<std::string> sets;            ///< --set overrides.
  std::string angle_deg = "10:20";          ///< Approach angle range lo:hi [deg].
  std::string k_lbf_per_in = "100:150";     ///< Stiffness range lo:hi [lbf/in].
  std::string patch_width_m = "0.10:0.20";  ///< Patch width range lo:hi [m].
  double mu_slide_half_range = 0.1;         ///< mu_slide = scene +/- this [-].
  double mu_tire_half_range = 0.1;          ///< mu_tire = scene +/- this [-].
  double mass_fraction = 0.05;              ///< Masses = scene * (1 +/- this) [-].
  double yaw_inertia_fraction = 0.15;       ///< Yaw inertias = scene * (1 +/- this) [-].
  double contact_half_range_m = 0.1;        ///< Initial contact point = scene +/- this [m].
  int samples = 1000;                       ///< Monte Carlo samples.
  std::uint64_t seed = 1;                   ///< Seed (bit-identical results for any thread count).
  int threads = 2;                          ///< Worker threads.
  std::string out_dir;                      ///< Output folder ("" = out/<id>/reconstruct).
};

/// Runs the subcommand; returns 0.
int RunReconstruct(const ReconstructCommandOptions& options);

}  // namespace sideswipe::cli
