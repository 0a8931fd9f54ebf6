// Impulse against spring on the staged tests (see impulse_comparison.h).
#include "studies/impulse_comparison.h"

#include <cmath>

#include "analytic/impulse_impact.h"
#include "analytic/impulse_model.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "models/model_run.h"

namespace sideswipe::studies {

ImpulseComparison CompareImpulseModel(const std::vector<core::Scenario>& tests, double mu) {
  ImpulseComparison out;
  out.mu = mu;
  const models::RunOptions options{.record_forces = false};
  core::Trajectory trajectory;
  for (const core::Scenario& test : tests) {
    ImpulseComparisonRow row;
    row.id = test.id;
    row.test_delta_v_mps = test.measured.delta_v_mps;
    if (test.measured.peak_ax_g)
      row.test_peak_ax_mps2 = *test.measured.peak_ax_g * core::units::kG_mps2;
    row.test_duration_s = test.measured.duration_s;
    models::Run(test, models::ModelKind::kSpring, trajectory, options);
    const core::Summary spring = core::Summarize(trajectory, test);
    row.spring_delta_v_mps = spring.target.delta_v_mps;
    row.spring_peak_ax_mps2 = spring.target.peak_ax_mps2;
    row.spring_duration_s = spring.contact.time_to_common_velocity_s;
    core::Scenario sc = test;
    sc.impulse.restitution = out.restitution;
    sc.impulse.mu = mu;
    sc.impulse.ratio_mode = core::ImpulseParams::RatioMode::kSliding;
    models::Run(sc, models::ModelKind::kImpulse, trajectory, options);
    row.sliding_delta_v_mps = core::Summarize(trajectory, sc).target.delta_v_mps;
    sc.impulse.ratio_mode = core::ImpulseParams::RatioMode::kSticking;
    models::Run(sc, models::ModelKind::kImpulse, trajectory, options);
    row.sticking_delta_v_mps = core::Summarize(trajectory, sc).target.delta_v_mps;
    row.sticking_ratio =
        std::abs(analytic::SolveImpulse(analytic::ImpulseProblemAtFirstContact(sc)).sticking_ratio);
    out.rows.push_back(row);
  }
  return out;
}

}  // namespace sideswipe::studies
