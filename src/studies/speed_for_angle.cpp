// Speed-for-angle family (see speed_for_angle.h).
#include "studies/speed_for_angle.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/csv_table.h"
#include "core/errors.h"
#include "core/text_format.h"
#include "studies/damage_match.h"
#include "studies/model_tuning.h"
#include "studies/root_finding.h"
#include "studies/staircase_root.h"
#include "studies/stiffness_tuning.h"
#include "studies/study_run.h"

namespace sideswipe::studies {
namespace {

using core::units::kDeg_rad;
using core::units::kKph_mps;

/// Bracket width below which the speed solve stops on a jump of the sliding distance [m/s].
constexpr double kSpeedResolution_mps = 1e-4;
/// Slack in the angle count, so that 5:30:1 includes 30 despite rounding [-].
constexpr double kAngleCountSlack = 1e-9;
/// Largest angle count a range may produce (a typo such as step 0.0001 stops here).
constexpr std::size_t kMaxAngles = 10000;

std::string Metres(double x_m) { return core::Format("%.3f m", x_m); }

std::string Kph(double v_mps) { return core::Format("%.1f km/h", v_mps / kKph_mps); }

/// The smac speed solve: the crushed extent is a staircase in speed (staircase_root.h).
SpeedSolution SolveSpeedOnStaircase(const core::Scenario& scenario, double target_m,
                                    const SpeedSolveOptions& options, core::Trajectory& scratch,
                                    std::optional<double> speed_guess_mps) {
  core::Scenario trial = scenario;
  trial.impact.approach_speed_mps = speed_guess_mps.value_or(scenario.impact.approach_speed_mps);
  SimulateDamage_m(trial, options.model, scratch, options.recording);
  StaircaseProblem p;
  p.half_window_m = HalfRayWidth_m(scratch, trial);
  p.measure_m = [&](double v_mps) {
    trial.impact.approach_speed_mps = v_mps;
    return SimulateDamage_m(trial, options.model, scratch, options.recording);
  };
  p.target_m = target_m;
  p.increasing = true;
  p.x_min = options.speed_min_mps;
  p.x_max = options.speed_max_mps;
  p.x_guess = trial.impact.approach_speed_mps;
  p.x_resolution = kSpeedResolution_mps;
  p.tolerance_m = options.tolerance_m;
  p.find_window = options.find_bracket;
  p.max_evaluations = options.max_evaluations;
  const StaircaseResult r = SolveStaircase(p);

  SpeedSolution s;
  s.approach_angle_rad = scenario.impact.approach_angle_rad;
  s.approach_speed_mps = r.x;
  s.speed_lo_mps = r.x_lo;
  s.speed_hi_mps = r.x_hi;
  s.sliding_distance_m = r.measure_m;
  s.evaluations = r.evaluations + 1;
  s.solved = r.solved();
  switch (r.status) {
    case StaircaseResult::Status::kRoot:
    case StaircaseResult::Status::kWindow:
    case StaircaseResult::Status::kStepOnly:
      break;
    case StaircaseResult::Status::kAboveRange:
      s.note = "needs more than " + Kph(options.speed_max_mps);
      break;
    case StaircaseResult::Status::kBelowRange:
      s.note = "needs less than " + Kph(options.speed_min_mps);
      break;
    case StaircaseResult::Status::kJumpsOver:
      // No speed gives the measured length within half a ray's width, but the step that jumps
      // over it is located to the speed resolution: the damage passes the measured length there.
      s.solved = true;
      s.approach_speed_mps = InterpolateWithinStep(r, target_m);
      s.step_below_m = r.below_m;
      s.step_above_m = r.above_m;
      s.note = "the crushed extent steps from " + Metres(r.below_m) + " to " + Metres(r.above_m) +
               " at " + Kph(s.approach_speed_mps) + " (speed interpolated within the step)";
      break;
    default:
      s.note = StaircaseStatusName(r.status);
  }
  trial.impact.approach_speed_mps = s.approach_speed_mps;
  s.closing_speed_mps = ClosingSpeed_mps(trial);
  return s;
}

}  // namespace

SpeedSolution SolveSpeedForSlidingDistance(const core::Scenario& scenario, double target_sliding_m,
                                           const SpeedSolveOptions& given,
                                           core::Trajectory& scratch,
                                           std::optional<double> speed_guess_mps) {
  // A speed prior may start at 0 km/h (docs/reconstruction.md); an approach at zero speed is no
  // collision, so the search starts at the slowest speed that still makes one.
  SpeedSolveOptions options = given;
  options.speed_min_mps = std::max(options.speed_min_mps, kSlowestSearchedSpeed_mps);
  if (!(options.speed_max_mps > options.speed_min_mps)) {
    SpeedSolution none;
    none.approach_angle_rad = scenario.impact.approach_angle_rad;
    none.note = "needs less than " + Kph(options.speed_min_mps);
    return none;
  }
  if (options.model == models::ModelKind::kSmac) {
    return SolveSpeedOnStaircase(scenario, target_sliding_m, options, scratch, speed_guess_mps);
  }
  core::Scenario trial = scenario;
  MonotoneRootProblem problem;
  problem.f = [&](double v_mps) {
    trial.impact.approach_speed_mps = v_mps;
    return SimulateDamage_m(trial, options.model, scratch, options.recording) - target_sliding_m;
  };
  problem.increasing = true;
  problem.x_min = options.speed_min_mps;
  problem.x_max = options.speed_max_mps;
  problem.x_guess = speed_guess_mps.value_or(scenario.impact.approach_speed_mps);
  problem.f_tolerance = options.tolerance_m;
  problem.x_tolerance = kSpeedResolution_mps;
  problem.first_step_fraction = 0.1;
  // The sliding distance grows about in proportion to the speed (Fig. 13's families are near
  // straight lines through the low-speed end), so the first step scales the speed by that law.
  problem.first_step_model = [target_sliding_m](double v_mps, double f_m) {
    const double sliding_m = f_m + target_sliding_m;
    return sliding_m > 0.0 ? v_mps * target_sliding_m / sliding_m : 2.0 * v_mps;
  };
  problem.max_evaluations = options.max_evaluations;
  const RootResult root = SolveMonotoneRoot(problem);

  SpeedSolution s;
  s.approach_angle_rad = scenario.impact.approach_angle_rad;
  s.approach_speed_mps = root.x;
  s.sliding_distance_m = root.f + target_sliding_m;
  s.evaluations = root.evaluations;
  s.solved = root.converged();
  trial.impact.approach_speed_mps = root.x;
  s.closing_speed_mps = ClosingSpeed_mps(trial);
  s.speed_lo_mps = s.speed_hi_mps = root.x;
  switch (root.status) {
    case RootResult::Status::kConverged:
      break;
    case RootResult::Status::kAboveRange:
      s.note = "needs more than " + Kph(options.speed_max_mps);
      break;
    case RootResult::Status::kBelowRange:
      s.note = "needs less than " + Kph(options.speed_min_mps);
      break;
    default:
      s.note = StatusName(root.status);
  }
  return s;
}

std::vector<double> AngleRange::Angles_rad() const {
  std::vector<double> angles;
  const double count = std::floor((last_rad - first_rad) / step_rad + kAngleCountSlack);
  for (int i = 0; i <= static_cast<int>(count); ++i) angles.push_back(first_rad + i * step_rad);
  return angles;
}

AngleRange ParseAngleRange(const std::string& text, const std::string& flag) {
  const std::string expected =
      "first:last[:step] in degrees with 0 < first <= last < 180, step > 0 and at most " +
      std::to_string(kMaxAngles) + " angles, e.g. 5:30:1";
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon == std::string::npos ? colon : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) {
    throw core::InputError(flag, "\"" + text + "\"", expected);
  }
  double values[3] = {0.0, 0.0, 1.0};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    try {
      std::size_t used = 0;
      values[i] = std::stod(parts[i], &used);
      if (used != parts[i].size()) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw core::InputError(flag, "\"" + text + "\"", expected);
    }
  }
  if (!(values[0] > 0.0) || !(values[1] >= values[0]) || !(values[1] < 180.0) ||
      !(values[2] > 0.0) || (values[1] - values[0]) / values[2] > kMaxAngles) {
    throw core::InputError(flag, "\"" + text + "\"", expected);
  }
  return AngleRange{values[0] * kDeg_rad, values[1] * kDeg_rad, values[2] * kDeg_rad};
}

SpeedAngleFamily SweepSpeedForAngle(const core::Scenario& scenario, const SweepOptions& options,
                                    core::Trajectory& scratch) {
  SpeedAngleFamily family;
  family.scene_id = scenario.id;
  family.model = options.solve.model;
  family.target_sliding_m = MeasuredDamage_m(scenario, family.model);
  family.scene_angle_rad = scenario.impact.approach_angle_rad;
  family.scene_speed_mps = scenario.impact.approach_speed_mps;
  core::Scenario base = scenario;
  if (options.tune_first) {
    ModelTuneOptions tune;
    tune.model = family.model;
    const ModelTuneResult tuned = TuneModel(scenario, tune, scratch);
    base = WithTuned(scenario, tuned);
    if (family.model == models::ModelKind::kSmac) family.kv_scale = tuned.value;
    family.k_tuned = true;
    family.evaluations += tuned.iterations;
  }
  family.k_N_per_m = base.contact.law.stiffness_N_per_m;
  std::optional<double> guess;
  const std::vector<double> angles = options.angles.Angles_rad();
  for (const double angle_rad : angles) {
    core::Scenario trial = base;
    trial.impact.approach_angle_rad = angle_rad;
    SpeedSolution s =
        SolveSpeedForSlidingDistance(trial, family.target_sliding_m, options.solve, scratch, guess);
    family.evaluations += s.evaluations;
    if (s.solved) guess = s.approach_speed_mps;
    family.points.push_back(std::move(s));
    if (options.progress)
      options.progress(static_cast<int>(family.points.size()), static_cast<int>(angles.size()));
  }
  return family;
}

SpeedAngleFamily SweepSpeedForAngle(const core::Scenario& scenario, const SweepOptions& options) {
  core::Trajectory scratch;
  return SweepSpeedForAngle(scenario, options, scratch);
}

}  // namespace sideswipe::studies
