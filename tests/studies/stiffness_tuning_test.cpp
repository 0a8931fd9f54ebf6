// Verifies stiffness tuning (paper Methods; docs/model.md "Inverse problems"): the tuned k of O3 makes
// the sliding distance equal the measured damage length minus patch width within the paper's
// 1 mm, a fresh run at that k reproduces it, the sliding distance falls as k rises (the physics
// the solver relies on), all seven tests tune into 95-165 lbf/in (issue 3's acceptance), and a
// missing or unreachable target gives a clear error.
#include "studies/stiffness_tuning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/units.h"
#include "studies/study_run.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

using core::units::kLbfPerIn_N_per_m;

/// The paper's tuning tolerance on the sliding distance [m].
constexpr double kSlidingTolerance_m = 1e-3;
/// Issue 3's acceptance range of the tuned k [lbf/in].
constexpr double kAcceptLow_lbf_per_in = 95.0;
constexpr double kAcceptHigh_lbf_per_in = 165.0;

TEST(StiffnessTuning, O3HitsTheMeasuredSlidingDistanceWithinOneMillimetre) {
  const core::Scenario o3 = testing::LoadTest("O3");
  const TuneResult r = TuneStiffness(o3);
  const double target_m = *o3.measured.damage_length_m - *o3.measured.patch_width_m;
  EXPECT_DOUBLE_EQ(r.target_sliding_m, target_m);
  EXPECT_NEAR(r.sliding_distance_m, target_m, kSlidingTolerance_m);
  EXPECT_GT(r.iterations, 1);
}

TEST(StiffnessTuning, TunedKFedBackReproducesTheSlidingDistance) {
  const core::Scenario o3 = testing::LoadTest("O3");
  const TuneResult r = TuneStiffness(o3);
  core::Trajectory scratch;
  const double again_m = SimulateSlidingDistance_m(WithStiffness(o3, r.k_N_per_m), scratch);
  // The same k must give the same run: the value is deterministic, so only rounding may differ.
  EXPECT_NEAR(again_m, r.sliding_distance_m, 1e-12);
  EXPECT_NEAR(again_m, r.target_sliding_m, kSlidingTolerance_m);
}

TEST(StiffnessTuning, SlidingDistanceFallsAsStiffnessRises) {
  const core::Scenario o3 = testing::LoadTest("O3");
  core::Trajectory scratch;
  double previous_m = INFINITY;
  for (const double k_lbf : {50.0, 100.0, 150.0, 250.0}) {
    const double s =
        SimulateSlidingDistance_m(WithStiffness(o3, k_lbf * kLbfPerIn_N_per_m), scratch);
    EXPECT_LT(s, previous_m) << "k " << k_lbf << " lbf/in";
    previous_m = s;
  }
}

TEST(StiffnessTuning, AllSevenTestsTuneIntoTheAcceptedRange) {
  for (const std::string& id : testing::kStagedTests) {
    const TuneResult r = TuneStiffness(testing::LoadTest(id));
    const double k_lbf = r.k_N_per_m / kLbfPerIn_N_per_m;
    EXPECT_GE(k_lbf, kAcceptLow_lbf_per_in) << id;
    EXPECT_LE(k_lbf, kAcceptHigh_lbf_per_in) << id;
    EXPECT_NEAR(r.sliding_distance_m, r.target_sliding_m, kSlidingTolerance_m) << id;
  }
}

TEST(StiffnessTuning, UnreachableDamageNamesTheSoftEndAndItsSlidingDistance) {
  // 3 m of damage at 5.3 km/h: even the softest spring stops the sliding sooner.
  const core::Scenario o3 = testing::LoadTest("O3", {"measured.damage_length_m=3.0"});
  try {
    TuneStiffness(o3);
    FAIL() << "expected a ModelError";
  } catch (const core::ModelError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("softest"), std::string::npos) << message;
    EXPECT_NE(message.find("20.0 lbf/in"), std::string::npos) << message;
  }
}

TEST(StiffnessTuning, TooShortDamageNamesTheStiffEnd) {
  const core::Scenario o3 = testing::LoadTest("O3", {"measured.damage_length_m=0.2"});
  try {
    TuneStiffness(o3);
    FAIL() << "expected a ModelError";
  } catch (const core::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("stiffest"), std::string::npos) << e.what();
  }
}

TEST(StiffnessTuning, MissingPatchWidthIsAnInputErrorNamingTheKey) {
  core::Scenario o3 = testing::LoadTest("O3");
  o3.measured.patch_width_m.reset();
  try {
    TuneStiffness(o3);
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("measured.patch_width"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sideswipe::studies
