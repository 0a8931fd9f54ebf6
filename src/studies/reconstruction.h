// Monte Carlo reconstruction of the closing speed from a measured damage length (issue 3; the
// paper's conclusion that damage alone does not fix the speed, Discussion and Fig. 13, turned into
// an interval). Each sample draws the uncertain inputs of the scene's [uncertainty] section
// independently and uniformly in their ranges (data/uncertainty/defaults.toml: k 100-150 lbf/in,
// the paper's tuned range for this pair of cars, since k cannot be tuned when the speed is the
// unknown; approach angle; mu_slide; mu_tire; each mass; each yaw inertia; the initial contact
// point; the patch width, which sets the sliding distance matched), then solves the approach speed
// that reproduces the model's damage measure (damage_match.h, speed_for_angle.h; with smac the
// step of the crushed extent nearest the measured length) and records closing speed, target
// delta-V at first common velocity and target peak a_x. Reported: 5/50/95 percentiles (linear
// interpolation between order statistics, Hyndman & Fan type 7).
//
// Reproducibility: sample i draws from std::mt19937_64 seeded by SplitMix64 of (seed, i), with
// uniforms built from the top 53 bits (input_draws.h, which also draws truncated normals and
// correlated inputs when [uncertainty] asks for them), so the samples (and every figure) are
// bit-identical for any thread count; threads take sample indices from a shared counter and write
// into their slot.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/units.h"
#include "studies/speed_for_angle.h"
#include "studies/uncertain_inputs.h"

namespace sideswipe::studies {

/// Settings of a reconstruction. The ranges drawn are the scene's [uncertainty] section
/// (uncertain_inputs.h), replaced by `ranges` (the command's flags).
struct ReconstructOptions {
  int samples = 1000;       ///< Monte Carlo samples, > 0.
  std::uint64_t seed = 1;   ///< Seed of the sample streams.
  int threads = 2;          ///< Worker threads, >= 1.
  RangeOverrides ranges;    ///< Ranges that replace the scene's, by input path.
  SpeedSolveOptions solve;  ///< Speed solve of each sample; also holds the model.
  /// Called on the calling thread about every 0.1 s with (samples done, samples in total).
  std::function<void(int, int)> progress;
  /// Throws InputError naming the option when a value is out of range.
  void Validate() const;
};

/// One sample's inputs and results.
struct ReconstructSample {
  bool solved = false;
  double k_N_per_m = 0.0;                ///< [N/m].
  double angle_rad = 0.0;                ///< [rad].
  double mu_slide = 0.0;                 ///< [-].
  double mu_tire = 0.0;                  ///< [-].
  double bullet_mass_kg = 0.0;           ///< [kg].
  double target_mass_kg = 0.0;           ///< [kg].
  double bullet_yaw_inertia_kgm2 = 0.0;  ///< [kg m^2].
  double target_yaw_inertia_kgm2 = 0.0;  ///< [kg m^2].
  double contact_point_x_m = 0.0;        ///< [m].
  double patch_width_m = 0.0;            ///< [m].
  double target_speed_mps = 0.0;         ///< The struck car's speed at first contact [m/s].
  double approach_speed_mps = 0.0;       ///< Solved approach speed [m/s].
  double closing_speed_mps = 0.0;        ///< [m/s].
  double target_delta_v_mps = 0.0;       ///< Target |dV| at first common velocity [m/s].
  double peak_target_ax_mps2 = 0.0;      ///< Target filtered peak a_x, signed [m/s^2].
  int evaluations = 0;                   ///< Simulations run for this sample.
};

/// A sample's inputs as `trial` holds them (results left at zero, solved false).
ReconstructSample SampleInputs(const core::Scenario& trial);

/// 5th, 50th and 95th percentiles [unit of the quantity].
struct Percentiles {
  double p5 = 0.0, p50 = 0.0, p95 = 0.0;
};

/// Percentile `q` in [0, 1] of `values` (type 7); `values` need not be sorted; nan when empty.
double Percentile(std::vector<double> values, double q);

struct ReconstructResult {
  std::string scene_id;
  ReconstructOptions options;
  std::vector<StudyInput> inputs;          ///< The inputs drawn and their ranges.
  std::vector<double> scene_values;        ///< The scene's value of each input [SI].
  double damage_length_m = 0.0;            ///< Measured damage length used [m].
  std::vector<ReconstructSample> samples;  ///< In sample order.
  int solved = 0;                          ///< Samples with a speed in range.
  Percentiles closing_speed_mps;           ///< Over solved samples [m/s].
  Percentiles target_delta_v_mps;          ///< [m/s].
  Percentiles peak_target_ax_mps2;         ///< [m/s^2].
  int evaluations = 0;                     ///< Simulations run in total.
};

/// Runs the Monte Carlo reconstruction of `scenario` (its damage length is the evidence; its
/// approach speed is only the first guess of each solve). Throws InputError when the scene has
/// no damage length or an option is out of range; a sample whose speed is outside the solve
/// range is counted as unsolved.
ReconstructResult Reconstruct(const core::Scenario& scenario, const ReconstructOptions& options);

}  // namespace sideswipe::studies
