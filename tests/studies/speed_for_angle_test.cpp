// Verifies the speed-for-angle family (paper Fig. 13): at the test's own angle and its tuned k
// the solved speed is the test's speed; the speed needed for the same damage rises with the
// approach angle (a steeper strike loads the spring faster, so friction stops the sliding sooner,
// and less of the speed lies along the side: the paper's "slow and shallow or fast and steep");
// speeds outside the searched range give no-solution rows, not errors; bad ranges are rejected.
#include "studies/speed_for_angle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/units.h"
#include "report/speed_angle_csv.h"
#include "studies/stiffness_tuning.h"
#include "studies/study_run.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

using core::units::kDeg_rad;
using core::units::kKph_mps;

/// Speed accuracy implied by the 1 mm sliding tolerance: ds/dv is about 0.1 m per km/h here, so
/// 1 mm is about 0.01 km/h; allow five times that [m/s].
constexpr double kSpeedAccuracy_mps = 0.05 * kKph_mps;

TEST(SpeedForAngle, OwnAngleAtTunedStiffnessGivesTheTestSpeed) {
  const core::Scenario o3 = testing::LoadTest("O3");
  SweepOptions options;
  options.angles = ParseAngleRange("15:15", "--angles");
  options.tune_first = true;
  const SpeedAngleFamily f = SweepSpeedForAngle(o3, options);
  ASSERT_EQ(f.points.size(), 1u);
  ASSERT_TRUE(f.points[0].solved) << f.points[0].note;
  EXPECT_NEAR(f.points[0].approach_speed_mps, o3.impact.approach_speed_mps, kSpeedAccuracy_mps);
}

TEST(SpeedForAngle, SteeperAngleNeedsMoreSpeedForTheSameDamage) {
  for (const char* id : {"O3", "M6"}) {
    const core::Scenario scenario = testing::LoadTest(id);
    SweepOptions options;
    options.angles = ParseAngleRange("5:30:5", "--angles");
    const SpeedAngleFamily f = SweepSpeedForAngle(scenario, options);
    ASSERT_EQ(f.points.size(), 6u);
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      ASSERT_TRUE(f.points[i].solved) << id << " " << f.points[i].note;
      EXPECT_NEAR(f.points[i].sliding_distance_m, f.target_sliding_m, 1e-3) << id;
      if (i > 0) {
        EXPECT_GT(f.points[i].approach_speed_mps, f.points[i - 1].approach_speed_mps)
            << id << " at " << f.points[i].approach_angle_rad / kDeg_rad << " deg";
      }
    }
  }
}

TEST(SpeedForAngle, OutOfRangeSpeedsAreNoSolutionRows) {
  // 19 m of damage (the loader takes at most 20 m, the longest vehicle) needs far more than
  // 60 km/h at any of these angles.
  const core::Scenario o3 = testing::LoadTest("O3", {"measured.damage_length_m=19"});
  SweepOptions options;
  options.angles = ParseAngleRange("10:20:5", "--angles");
  const SpeedAngleFamily f = SweepSpeedForAngle(o3, options);
  ASSERT_EQ(f.points.size(), 3u);
  for (const SpeedSolution& s : f.points) {
    EXPECT_FALSE(s.solved);
    EXPECT_NE(s.note.find("more than 60.0 km/h"), std::string::npos) << s.note;
  }
  EXPECT_NE(report::SpeedAngleCsv(f).find("false"), std::string::npos);
}

TEST(SpeedForAngle, AngleRangeParsing) {
  const AngleRange r = ParseAngleRange("5:30:1", "--angles");
  EXPECT_EQ(r.Angles_rad().size(), 26u);
  EXPECT_NEAR(r.Angles_rad().back(), 30.0 * kDeg_rad, 1e-12);
  EXPECT_EQ(ParseAngleRange("10:20", "--angles").Angles_rad().size(), 11u);
  for (const char* bad : {"", "5", "30:5", "5:30:0", "a:b", "5:30:1:2", "0:10", "5:190"}) {
    EXPECT_THROW(ParseAngleRange(bad, "--angles"), core::InputError) << bad;
  }
}

}  // namespace
}  // namespace sideswipe::studies
