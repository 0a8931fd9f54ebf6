// Stiffness tuning (see stiffness_tuning.h).
#include "studies/stiffness_tuning.h"

#include <cstdio>
#include <string>

#include "core/errors.h"
#include "studies/damage_match.h"
#include "studies/root_finding.h"
#include "studies/study_run.h"

namespace sideswipe::studies {
namespace {

using core::units::kLbfPerIn_N_per_m;

/// Bracket width below which tuning stops when the sliding distance jumps [N/m] (0.01 lbf/in).
constexpr double kStiffnessResolution_N_per_m = 0.01 * kLbfPerIn_N_per_m;

std::string Lbf(double k_N_per_m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f lbf/in", k_N_per_m / kLbfPerIn_N_per_m);
  return text;
}

std::string Metres(double x_m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f m", x_m);
  return text;
}

}  // namespace

TuneResult TuneStiffness(const core::Scenario& scenario, const TuneOptions& options,
                         core::Trajectory& scratch) {
  RequireCanVary(options.model, "contact.stiffness", "tune");
  RequireTunableLaw(scenario, "tune");
  if (!(options.k_min_N_per_m > 0.0) || !(options.k_max_N_per_m > options.k_min_N_per_m)) {
    throw core::InputError("--k-min/--k-max",
                           Lbf(options.k_min_N_per_m) + ", " + Lbf(options.k_max_N_per_m),
                           "0 < k-min < k-max");
  }
  const double target_m = options.target_sliding_m.value_or(MeasuredSlidingDistance_m(scenario));
  core::Scenario trial = scenario;
  int runs = 0;
  MonotoneRootProblem problem;
  problem.f = [&](double k_N_per_m) {
    trial.contact.law.stiffness_N_per_m = k_N_per_m;
    const double measure_m = SimulateDamage_m(trial, options.model, scratch);
    if (options.on_run) options.on_run(++runs);
    return measure_m - target_m;
  };
  problem.increasing = false;
  problem.x_min = options.k_min_N_per_m;
  problem.x_max = options.k_max_N_per_m;
  problem.x_guess = scenario.contact.law.stiffness_N_per_m;
  problem.f_tolerance = options.tolerance_m;
  problem.x_tolerance = kStiffnessResolution_N_per_m;
  problem.first_step_fraction = 0.15;
  problem.max_evaluations = options.max_evaluations;
  const RootResult root = SolveMonotoneRoot(problem);

  const std::string what = scenario.id + " (" + scenario.source_file + "): ";
  switch (root.status) {
    case RootResult::Status::kConverged:
      break;
    case RootResult::Status::kAboveRange:
      throw core::ModelError(what + "no stiffness in " + Lbf(options.k_min_N_per_m) + " - " +
                             Lbf(options.k_max_N_per_m) + " reaches the target sliding distance " +
                             Metres(target_m) + ": even at the stiffest end, k = " + Lbf(root.x) +
                             ", the model slides " + Metres(root.f + target_m) +
                             " (too long; raise --k-max or check the damage length and speed)");
    case RootResult::Status::kBelowRange:
      throw core::ModelError(what + "no stiffness in " + Lbf(options.k_min_N_per_m) + " - " +
                             Lbf(options.k_max_N_per_m) + " reaches the target sliding distance " +
                             Metres(target_m) + ": even at the softest end, k = " + Lbf(root.x) +
                             ", the model slides only " + Metres(root.f + target_m) +
                             " (too short; lower --k-min or check the damage length and speed)");
    default:
      throw core::ModelError(what + "stiffness tuning did not converge (" +
                             StatusName(root.status) + "): best k = " + Lbf(root.x) + " slides " +
                             Metres(root.f + target_m) + " against the target " + Metres(target_m) +
                             " after " + std::to_string(root.evaluations) + " runs");
  }
  TuneResult result;
  result.k_N_per_m = root.x;
  result.sliding_distance_m = root.f + target_m;
  result.target_sliding_m = target_m;
  result.iterations = root.evaluations;
  return result;
}

TuneResult TuneStiffness(const core::Scenario& scenario, const TuneOptions& options) {
  core::Trajectory scratch;
  return TuneStiffness(scenario, options, scratch);
}

}  // namespace sideswipe::studies
