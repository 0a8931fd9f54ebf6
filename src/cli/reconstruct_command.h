// `sideswipe reconstruct SCENE [--model spring|smac|scene3d] [--angle-deg 10:20] [--k-lbf-per-in
// 100:150] [--patch-width-m 0.10:0.20] [--mu-slide-half-range 0.1] [--mu-tire-half-range 0.1]
// [--mass-fraction 0.05] [--yaw-inertia-fraction 0.15] [--contact-half-range-m 0.1] [--samples N]
// [--seed S] [--threads T] [--out DIR] [--set ...] [--method auto|root-solve|prior-sampling|
// pushforward] [--min-ess N] [--speed-prior-kph lo:hi]`: the posterior interval of the closing
// speed given the scene's [evidence] (else its measured damage length, exact), studies/posterior.h
// and docs/reconstruction.md; --method pushforward keeps the former unweighted solutions
// (studies/reconstruction.h), which the paper's report still shows. The ranges drawn are the
// scene's [uncertainty] section (its defaults file, then its own keys); each flag given replaces
// that input's range. Samples default to 1000, 200 with scene3d (about 0.1 s a run). Prints the
// 5/50/95 percentiles of closing speed, target delta-V and target peak a_x; writes
// DIR/reconstruction.md, DIR/samples.csv, DIR/closing_speed_histogram.png (+ .gp, .dat) and
// DIR/provenance.json (default DIR: out/<scene id>/reconstruct). A progress bar goes to stderr.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace sideswipe::cli {

/// --samples not given.
inline constexpr int kSamplesUnset = std::numeric_limits<int>::min();

struct ReconstructCommandOptions {
  std::string scene;                 ///< Scene TOML file.
  std::vector<std::string> sets;     ///< --set overrides.
  std::string model = "spring";      ///< --model.
  std::string angle_deg;             ///< Approach angle range lo:hi [deg] ("": the scene's).
  std::string k_lbf_per_in;          ///< Stiffness range lo:hi [lbf/in].
  std::string patch_width_m;         ///< Patch width range lo:hi [m].
  std::string mu_slide_half_range;   ///< mu_slide = scene +/- this [-].
  std::string mu_tire_half_range;    ///< mu_tire = scene +/- this [-].
  std::string mass_fraction;         ///< Masses = scene * (1 +/- this) [-].
  std::string yaw_inertia_fraction;  ///< Yaw inertias = scene * (1 +/- this) [-].
  std::string contact_half_range_m;  ///< Initial contact point = scene +/- this [m].
  int samples = kSamplesUnset;       ///< Monte Carlo samples (unset: 1000, scene3d 200).
  std::uint64_t seed = 1;            ///< Seed (bit-identical results for any thread count).
  int threads = 2;                   ///< Worker threads.
  std::string out_dir;               ///< Output folder ("" = out/<id>/reconstruct).
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
  /// auto | root-solve | prior-sampling: the posterior (studies/posterior.h); pushforward: the
  /// unweighted solutions of studies/reconstruction.h.
  std::string method = "auto";
  double min_ess = 0.0;         ///< Smallest ESS accepted (0: 30, at most half the samples).
  std::string speed_prior_kph;  ///< Prior lo:hi [km/h] ("": [evidence], else the speed range).
};

/// Runs the subcommand; returns 0.
int RunReconstruct(const ReconstructCommandOptions& options);

}  // namespace sideswipe::cli
