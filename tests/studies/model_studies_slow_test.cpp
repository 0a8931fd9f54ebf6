// Verifies the studies on the 3-D scene (about 0.1 s a run): tune on scene3d finds the k at which
// the scene's own sliding distance matches O3's measured one within 1 mm; a one-angle sweep solves
// the speed for it; a 3-sample reconstruction solves every sample, each with the sampled k.
#include <gtest/gtest.h>

#include "studies/damage_match.h"
#include "studies/model_tuning.h"
#include "studies/reconstruction.h"
#include "studies/speed_for_angle.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

using models::ModelKind;

/// The paper's tuning tolerance [m].
constexpr double kSlidingTolerance_m = 1e-3;
/// Samples of the scene3d reconstruction: each takes about ten 3-D runs.
constexpr int kScene3dSamples = 3;

TEST(Scene3dStudies, TuneFindsKForTheMeasuredSliding) {
  const core::Scenario o3 = testing::LoadTest("O3");
  core::Trajectory scratch;
  ModelTuneOptions options;
  options.model = ModelKind::kScene3d;
  const ModelTuneResult r = TuneModel(o3, options, scratch);
  EXPECT_NEAR(r.measure_m, *o3.measured.damage_length_m - *o3.measured.patch_width_m,
              kSlidingTolerance_m);
  EXPECT_NEAR(SimulateDamage_m(WithTuned(o3, r), ModelKind::kScene3d, scratch), r.target_m,
              kSlidingTolerance_m);
  // Within the tuning range, and a stiffness of the order of the paper's 100-150 lbf/in.
  EXPECT_GT(r.value, 20.0 * core::units::kLbfPerIn_N_per_m);
  EXPECT_LT(r.value, 400.0 * core::units::kLbfPerIn_N_per_m);
}

TEST(Scene3dStudies, SweepAndReconstructSolve) {
  const core::Scenario o3 = testing::LoadTest("O3");
  SweepOptions sweep;
  sweep.angles = ParseAngleRange("15:15", "--angles");
  sweep.solve.model = ModelKind::kScene3d;
  const SpeedAngleFamily family = SweepSpeedForAngle(o3, sweep);
  ASSERT_EQ(family.points.size(), 1u);
  ASSERT_TRUE(family.points[0].solved) << family.points[0].note;
  EXPECT_NEAR(family.points[0].sliding_distance_m, family.target_sliding_m, kSlidingTolerance_m);

  ReconstructOptions options;
  options.samples = kScene3dSamples;
  options.solve.model = ModelKind::kScene3d;
  const ReconstructResult r = Reconstruct(testing::LoadTest("O4"), options);
  EXPECT_EQ(r.solved, kScene3dSamples);
  for (const ReconstructSample& s : r.samples) {
    EXPECT_GE(s.k_N_per_m, 100.0 * core::units::kLbfPerIn_N_per_m - 1e-9);
    EXPECT_LE(s.k_N_per_m, 150.0 * core::units::kLbfPerIn_N_per_m + 1e-9);
    EXPECT_GT(s.closing_speed_mps, 0.0);
  }
}

}  // namespace
}  // namespace sideswipe::studies
