// Verifies the EDSMAC-speed study on O3: the smac speed reproduces the measured damage length with
// the crushed extent within half a ray's width (every speed of its bracket too, at the ends), the
// spring speed reproduces the sliding distance within 1 mm, both at 15 deg; and since smac at the
// generic stiffnesses leaves about half the measured extent at the test's own speed and the extent
// grows with speed, the speed it needs is above the test's (the paper's claim); a missing test
// gives a row with an error instead of an exception; where one step of the extent jumps over the
// measured length (O2), the speed is that step's, its sides giving the extents it names.
#include "studies/edsmac_speed.h"

#include <gtest/gtest.h>

#include <cmath>

#include "studies/damage_match.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

/// The paper's tuning tolerance [m].
constexpr double kSlidingTolerance_m = 1e-3;
/// The speed solve locates a step of the staircase to 1e-4 m/s (speed_for_angle.cpp); its two
/// sides are at most that apart, with rounding slack [m/s].
constexpr double kStepResolution_mps = 1.5e-4;

TEST(EdsmacSpeed, O3SpeedsReproduceTheDamage) {
  const core::Scenario o3 = testing::LoadTest("O3");
  EdsmacSpeedOptions options;
  options.tests = {"O3", "X9"};
  const EdsmacSpeedStudy study = RunEdsmacSpeedStudy({o3}, options);
  ASSERT_EQ(study.rows.size(), 2u);
  const EdsmacSpeedRow& row = study.rows[0];
  ASSERT_TRUE(row.error.empty()) << row.error;
  ASSERT_TRUE(row.smac.solved) << row.smac.note;
  EXPECT_LE(row.smac.speed_lo_mps, row.smac.approach_speed_mps);
  EXPECT_LE(row.smac.approach_speed_mps, row.smac.speed_hi_mps);
  core::Trajectory scratch;
  for (const double v_mps :
       {row.smac.speed_lo_mps, row.smac.approach_speed_mps, row.smac.speed_hi_mps}) {
    core::Scenario at = o3;
    at.impact.approach_speed_mps = v_mps;
    EXPECT_LE(
        std::abs(SimulateDamage_m(at, models::ModelKind::kSmac, scratch) - row.measured_damage_m),
        row.smac_half_ray_width_m)
        << v_mps;
  }
  ASSERT_TRUE(row.spring.solved) << row.spring.note;
  EXPECT_NEAR(row.spring.sliding_distance_m,
              *o3.measured.damage_length_m - *o3.measured.patch_width_m, kSlidingTolerance_m);
  EXPECT_GT(row.smac.approach_speed_mps, row.test_speed_mps);
  EXPECT_GT(row.smac_peak_ax_mps2, 0.0);  // the target is pushed forward (+x) by the strike
  EXPECT_EQ(study.solved, 1);
  EXPECT_NEAR(study.mean_smac_over_test, row.smac.approach_speed_mps / row.test_speed_mps, 1e-12);
  EXPECT_FALSE(study.rows[1].error.empty());
}

TEST(EdsmacSpeed, O2SpeedLiesOnTheStepThatJumpsOverTheDamage) {
  // O2 at 15 deg: one step of the crushed extent (several rays at once) jumps across the measured
  // 0.51 m, so no speed gives it within half a ray's width (results/REPORT.md of session 4: "at
  // 6.6 km/h it steps from 0.464 m to 0.558 m"). The damage passes 0.51 m within that step: the
  // speed is the step's, interpolated within it.
  const core::Scenario o2 = testing::LoadTest("O2");
  EdsmacSpeedOptions options;
  options.tests = {"O2"};
  const EdsmacSpeedStudy study = RunEdsmacSpeedStudy({o2}, options);
  ASSERT_EQ(study.rows.size(), 1u);
  const EdsmacSpeedRow& row = study.rows[0];
  ASSERT_TRUE(row.error.empty()) << row.error;
  ASSERT_TRUE(row.smac.solved) << row.smac.note;
  ASSERT_TRUE(row.smac.on_step()) << "O2 no longer jumps over its damage: " << row.smac.note;
  EXPECT_FALSE(row.smac.bracketed());
  EXPECT_LT(row.smac.step_below_m, row.measured_damage_m - row.smac_half_ray_width_m);
  EXPECT_GT(row.smac.step_above_m, row.measured_damage_m + row.smac_half_ray_width_m);
  EXPECT_LE(row.smac.speed_lo_mps, row.smac.approach_speed_mps);
  EXPECT_LE(row.smac.approach_speed_mps, row.smac.speed_hi_mps);
  EXPECT_LE(row.smac.speed_hi_mps - row.smac.speed_lo_mps, kStepResolution_mps);
  // The runs either side of the step give the extents it names (the model is deterministic).
  core::Trajectory scratch;
  core::Scenario at = o2;
  at.impact.approach_angle_rad = options.angle_rad;
  at.impact.approach_speed_mps = row.smac.speed_lo_mps;
  EXPECT_DOUBLE_EQ(SimulateDamage_m(at, models::ModelKind::kSmac, scratch), row.smac.step_below_m);
  at.impact.approach_speed_mps = row.smac.speed_hi_mps;
  EXPECT_DOUBLE_EQ(SimulateDamage_m(at, models::ModelKind::kSmac, scratch), row.smac.step_above_m);
  EXPECT_EQ(study.solved, 1);
  EXPECT_GT(row.smac.approach_speed_mps, row.test_speed_mps);  // the paper's claim holds here too
}

}  // namespace
}  // namespace sideswipe::studies
