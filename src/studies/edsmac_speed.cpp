// The EDSMAC-speed study (see edsmac_speed.h).
#include "studies/edsmac_speed.h"

#include <algorithm>
#include <exception>

#include "core/errors.h"
#include "core/trajectory.h"
#include "core/trajectory_summary.h"
#include "models/model_run.h"
#include "studies/damage_match.h"

namespace sideswipe::studies {
namespace {

EdsmacSpeedRow Row(const core::Scenario& scene, const EdsmacSpeedOptions& options,
                   core::Trajectory& scratch) {
  EdsmacSpeedRow row;
  row.id = scene.id;
  row.test_speed_mps = scene.impact.approach_speed_mps;
  row.measured_peak_ax_g = scene.measured.peak_ax_g;
  core::Scenario at_angle = scene;
  at_angle.impact.approach_angle_rad = options.angle_rad;

  SpeedSolveOptions smac = options.solve;
  smac.model = models::ModelKind::kSmac;
  smac.find_bracket = true;
  row.measured_damage_m = MeasuredDamage_m(at_angle, smac.model);
  row.smac = SolveSpeedForSlidingDistance(at_angle, row.measured_damage_m, smac, scratch);
  core::Scenario at_speed = at_angle;
  at_speed.impact.approach_speed_mps = row.smac.approach_speed_mps;
  models::Run(at_speed, smac.model, scratch,
              models::RunOptions{.record_forces = false, .recording = core::Recording::kSummary});
  row.smac_half_ray_width_m = HalfRayWidth_m(scratch, at_speed);
  row.smac_peak_ax_mps2 = core::Summarize(scratch, at_speed).target.peak_ax_mps2;

  SpeedSolveOptions spring = options.solve;
  spring.model = models::ModelKind::kSpring;
  row.spring_k_N_per_m = scene.contact.law.stiffness_N_per_m;
  row.spring = SolveSpeedForSlidingDistance(at_angle, MeasuredDamage_m(at_angle, spring.model),
                                            spring, scratch);
  return row;
}

}  // namespace

EdsmacSpeedStudy RunEdsmacSpeedStudy(const std::vector<core::Scenario>& scenarios,
                                     const EdsmacSpeedOptions& options) {
  EdsmacSpeedStudy study;
  study.angle_rad = options.angle_rad;
  core::Trajectory scratch;
  double ratio_sum = 0.0;
  for (const std::string& id : options.tests) {
    const auto it = std::find_if(scenarios.begin(), scenarios.end(),
                                 [&](const core::Scenario& s) { return s.id == id; });
    if (it == scenarios.end()) {
      EdsmacSpeedRow row;
      row.id = id;
      row.error = "no test " + id + " in the data";
      study.rows.push_back(row);
      continue;
    }
    try {
      study.rows.push_back(Row(*it, options, scratch));
    } catch (const std::exception& e) {
      EdsmacSpeedRow row;
      row.id = id;
      row.error = e.what();
      study.rows.push_back(row);
      continue;
    }
    const EdsmacSpeedRow& row = study.rows.back();
    if (row.smac.solved) {
      ++study.solved;
      ratio_sum += row.smac.approach_speed_mps / row.test_speed_mps;
    }
  }
  if (study.solved > 0) study.mean_smac_over_test = ratio_sum / study.solved;
  return study;
}

}  // namespace sideswipe::studies
