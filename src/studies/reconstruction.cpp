// Monte Carlo reconstruction (see reconstruction.h).
#include "studies/reconstruction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/csv_table.h"
#include "core/errors.h"
#include "core/text_format.h"
#include "core/trajectory.h"
#include "core/trajectory_summary.h"
#include "models/model_run.h"
#include "studies/damage_match.h"
#include "studies/indexed_workers.h"
#include "studies/input_draws.h"
#include "studies/study_run.h"

namespace sideswipe::studies {
namespace {

using core::Format;

using core::units::kG_mps2;
using core::units::kKph_mps;

ReconstructSample RunSample(const core::Scenario& scenario, const ReconstructResult& result,
                            const InputSampler& sampler, std::uint64_t index,
                            core::Trajectory& scratch) {
  const ReconstructOptions& o = result.options;
  std::mt19937_64 rng = SampleStream(o.seed, index);
  core::Scenario trial = scenario;
  const std::vector<double> x = sampler.Draw(rng);
  for (std::size_t i = 0; i < result.inputs.size(); ++i)
    SetInput(trial, result.inputs[i].path, x[i]);
  ReconstructSample s = SampleInputs(trial);

  const double target_m = MeasureOf(o.solve.model) == DamageMeasure::kCrushedExtent
                              ? result.damage_length_m
                              : result.damage_length_m - s.patch_width_m;
  if (!(target_m > 0.0)) return s;
  const SpeedSolution solution = SolveSpeedForSlidingDistance(trial, target_m, o.solve, scratch);
  s.evaluations = solution.evaluations;
  if (!solution.solved) return s;
  // The solver's last run is not always the chosen speed (a bracket's middle, a step): run it.
  trial.impact.approach_speed_mps = solution.approach_speed_mps;
  if (o.solve.model == models::ModelKind::kSmac) {
    models::Run(trial, o.solve.model, scratch,
                models::RunOptions{.record_forces = false, .recording = core::Recording::kSummary});
    ++s.evaluations;
  }
  const core::Summary summary = core::Summarize(scratch, trial);
  s.solved = true;
  s.approach_speed_mps = solution.approach_speed_mps;
  s.closing_speed_mps = solution.closing_speed_mps;
  s.target_delta_v_mps = summary.target.delta_v_mps;
  s.peak_target_ax_mps2 = summary.target.peak_ax_mps2;
  return s;
}

Percentiles PercentilesOf(const std::vector<ReconstructSample>& samples,
                          double ReconstructSample::*field) {
  std::vector<double> values;
  for (const ReconstructSample& s : samples) {
    if (s.solved) values.push_back(s.*field);
  }
  return {Percentile(values, 0.05), Percentile(values, 0.50), Percentile(values, 0.95)};
}

}  // namespace

ReconstructSample SampleInputs(const core::Scenario& trial) {
  ReconstructSample s;
  s.k_N_per_m = trial.contact.law.stiffness_N_per_m;
  s.angle_rad = trial.impact.approach_angle_rad;
  s.mu_slide = trial.contact.mu_slide;
  s.mu_tire = trial.tires.mu;
  s.bullet_mass_kg = trial.bullet.mass_kg;
  s.target_mass_kg = trial.target.mass_kg;
  s.bullet_yaw_inertia_kgm2 = trial.bullet.yaw_inertia_kgm2;
  s.target_yaw_inertia_kgm2 = trial.target.yaw_inertia_kgm2;
  s.contact_point_x_m = trial.impact.contact_point_x_m;
  s.target_speed_mps = trial.impact.target_speed_mps;
  s.patch_width_m = trial.measured.patch_width_m.value_or(0.0);
  return s;
}

void ReconstructOptions::Validate() const {
  RequireSampleCount(samples);
  if (threads < 1) throw core::InputError("--threads", std::to_string(threads), "at least 1");
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = q * static_cast<double>(values.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= values.size()) return values.back();
  return values[i] + (h - static_cast<double>(i)) * (values[i + 1] - values[i]);
}

ReconstructResult Reconstruct(const core::Scenario& scenario, const ReconstructOptions& options) {
  options.Validate();
  if (options.solve.model != models::ModelKind::kSmac) RequireTunableLaw(scenario, "reconstruct");
  models::RequireCanRun(scenario, options.solve.model);
  KeepFreedHeapMemory();
  if (!scenario.measured.damage_length_m) {
    throw core::InputError(scenario.source_file + ": measured.damage_length", "nothing",
                           "the measured damage length on the target, the evidence that "
                           "`reconstruct` matches");
  }
  ReconstructResult result;
  result.scene_id = scenario.id;
  result.options = options;
  result.options.progress = nullptr;
  // smac: each sample takes the step of the crushed extent nearest the measured length (one
  // solve); the bracket's edges would triple the runs without moving the percentiles by more
  // than the step.
  result.options.solve.find_bracket = false;
  // Each sample summarises its solved run: the runs keep the summary's reduction, not samples.
  result.options.solve.recording = core::Recording::kSummary;
  result.inputs = StudyInputs(scenario, options.ranges, options.solve.model, "reconstruct");
  for (const StudyInput& input : result.inputs) {
    result.scene_values.push_back(InputValue(scenario, input.path));
  }
  result.damage_length_m = *scenario.measured.damage_length_m;
  const int n = options.samples;
  result.samples.resize(static_cast<std::size_t>(n));
  const InputSampler sampler(result.inputs, result.scene_values, scenario.uncertainty.correlations,
                             models::ModelName(options.solve.model));
  RunIndexed(
      n, options.threads,
      [&](int i, core::Trajectory& scratch) {
        result.samples[static_cast<std::size_t>(i)] =
            RunSample(scenario, result, sampler, static_cast<std::uint64_t>(i), scratch);
      },
      options.progress);

  for (const ReconstructSample& s : result.samples) {
    result.evaluations += s.evaluations;
    if (s.solved) ++result.solved;
  }
  result.closing_speed_mps = PercentilesOf(result.samples, &ReconstructSample::closing_speed_mps);
  result.target_delta_v_mps = PercentilesOf(result.samples, &ReconstructSample::target_delta_v_mps);
  result.peak_target_ax_mps2 =
      PercentilesOf(result.samples, &ReconstructSample::peak_target_ax_mps2);
  return result;
}

}  // namespace sideswipe::studies
