// Verifies the scene3d model against the planar model in rigid mode on test O3 (issue 5
// cross-validation, one test; all seven in scene3d_cross_validation_slow_test.cpp), that rigid mode
// keeps roll and pitch under 0.1 deg (the planar model's assumption), that suspension mode rolls
// the target toward the side away from the push, and that the recorded trajectory has the shape
// the rest of the rig expects (model name, rate, events, key instants).
#include "scenes/scene3d_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "analytic/planar_model.h"
#include "core/scenario_loader.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "tests/scenes/cross_validation.h"

namespace sideswipe::scenes {
namespace {

const std::string kO3 = std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/O3.toml";
/// Rigid mode: largest roll and pitch of either body (issue 5) [rad].
constexpr double kRigidAttitude_rad = 0.1 * core::units::kDeg_rad;

TEST(Scene3dModelTest, RigidModeMatchesThePlanarModelOnO3) {
  const core::Scenario s = core::LoadScenario(kO3);
  const CrossValidation cv = CrossValidate(s);
  ExpectWithinTolerances(cv);
}

TEST(Scene3dModelTest, RigidModeKeepsRollAndPitchUnderATenthOfADegree) {
  const core::Scenario s = core::LoadScenario(kO3);
  const core::Trajectory t = SimulateScene3d(s);
  for (const core::Sample& x : t.samples) {
    for (const core::VehicleSample* v : {&x.bullet, &x.target}) {
      ASSERT_LT(std::abs(v->roll_rad), kRigidAttitude_rad) << x.t_s;
      ASSERT_LT(std::abs(v->pitch_rad), kRigidAttitude_rad) << x.t_s;
    }
  }
}

TEST(Scene3dModelTest, SuspensionModeRollsTheTargetAwayFromThePush) {
  const core::Scenario s = core::LoadScenario(kO3, {"scene3d.mode=\"suspension\""});
  const core::Trajectory t = SimulateScene3d(s);
  double largest_roll_rad = 0.0;
  for (const core::Sample& x : t.samples)
    largest_roll_rad = std::max(largest_roll_rad, x.target.roll_rad);
  // Struck on its left side: the right side goes down (roll > 0), by a few degrees.
  EXPECT_GT(largest_roll_rad, 1.0 * core::units::kDeg_rad);
  EXPECT_LT(largest_roll_rad, 8.0 * core::units::kDeg_rad);
}

TEST(Scene3dModelTest, TrajectoryHasTheRigsShape) {
  const core::Scenario s = core::LoadScenario(kO3);
  const core::Trajectory t = SimulateScene3d(s);
  EXPECT_EQ(t.model, "scene3d");
  EXPECT_DOUBLE_EQ(t.sample_hz, s.solver.output_hz);
  ASSERT_GT(t.samples.size(), 1000u);
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    ASSERT_NEAR(t.samples[i].t_s, static_cast<double>(i) / s.solver.output_hz, 1e-9);
  }
  EXPECT_TRUE(t.key.reached_common_velocity);
  EXPECT_TRUE(t.key.separated);
  EXPECT_FALSE(t.events.empty());
  EXPECT_EQ(t.samples.front().contact.state, core::ContactState::kOpen);  // d = 0 at t = 0
  EXPECT_EQ(t.samples.front().target.front_axle, core::AxleState::kGrip);
}

}  // namespace
}  // namespace sideswipe::scenes
