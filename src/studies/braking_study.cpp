// The braking study (see braking_study.h).
#include "studies/braking_study.h"

#include "core/trajectory_summary.h"
#include "core/units.h"
#include "models/model_run.h"
#include "studies/damage_match.h"

namespace sideswipe::studies {

std::vector<BrakingCase> StudyBrakingCases() {
  using core::units::kG_mps2;
  return {{"free", 0.0, false},
          {"0.15 g", 0.15 * kG_mps2, false},
          {"0.3 g", 0.3 * kG_mps2, false},
          {"locked", 0.0, true}};
}

std::vector<BrakingRow> BrakingRows(const core::Scenario& scenario, int& runs) {
  const double measured_m = MeasuredDamage_m(scenario, models::ModelKind::kSpring);
  const models::RunOptions options{.record_forces = false, .recording = core::Recording::kSummary};
  core::Trajectory trajectory;
  std::vector<BrakingRow> rows;
  for (const BrakingCase& c : StudyBrakingCases()) {
    core::Scenario braked = scenario;
    braked.target_driver = core::DriverInputs{};
    braked.target_driver.brake_mps2 = c.brake_mps2;
    braked.target_driver.brakes_locked = c.brakes_locked;
    BrakingRow row;
    row.id = scenario.id;
    row.braking = c;
    models::Run(braked, models::ModelKind::kSpring, trajectory, options);
    ++runs;
    const core::Summary s = core::Summarize(trajectory, braked);
    row.peak_ax_mps2 = s.target.peak_ax_mps2;
    row.delta_v_mps = s.target.delta_v_mps;
    row.duration_s = s.contact.duration_s;
    row.sliding_distance_m = s.contact.sliding_distance_m;
    row.test_speed_mps = scenario.impact.approach_speed_mps;
    row.measured_sliding_m = measured_m;
    row.speed = SolveSpeedForSlidingDistance(braked, measured_m, SpeedSolveOptions{}, trajectory);
    runs += row.speed.evaluations;
    rows.push_back(row);
  }
  return rows;
}

BrakingStudy RunBrakingStudy(const std::vector<core::Scenario>& tests) {
  BrakingStudy study;
  for (const core::Scenario& test : tests) {
    if (test.id != "O3" && test.id != "O6") continue;
    for (BrakingRow& row : BrakingRows(test, study.runs)) study.rows.push_back(row);
  }
  return study;
}

}  // namespace sideswipe::studies
