// Verifies what `tune` adjusts per model: spring tunes k as TuneStiffness does; smac tunes one
// scale on both Kv, and since the crushed extent of O3 steps by one 2 deg ray (about 30 mm) there
// is no 1 mm root: the result is a bracket whose every value gives the measured damage length
// within half a ray's width, the Kv reported are the scene's times the scale, and the scene's own
// stiffnesses (scale 1) leave the extent far short of the measured 0.69 m (the paper's EDSMAC
// under-predicted damage length); smac refuses a spring stiffness range as a study parameter.
#include "studies/model_tuning.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "studies/damage_match.h"
#include "studies/stiffness_tuning.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

using models::ModelKind;

/// Checks of the bracket: the values inside it at this spacing [-] of the bracket's width.
constexpr int kBracketProbes = 4;

TEST(ModelTuning, SpringTunesKAsTuneStiffness) {
  const core::Scenario o3 = testing::LoadTest("O3");
  core::Trajectory scratch;
  const ModelTuneResult r = TuneModel(o3, ModelTuneOptions{}, scratch);
  EXPECT_EQ(TunedParameterName(ModelKind::kSpring), "k_lbf_per_in");
  EXPECT_DOUBLE_EQ(r.value, TuneStiffness(o3).k_N_per_m);
  EXPECT_FALSE(r.bracketed());
  EXPECT_NEAR(r.measure_m, r.target_m, 1e-3);  // the paper's 1 mm
}

TEST(ModelTuning, SmacGivesABracketOfKvScalesWithinHalfARay) {
  const core::Scenario o3 = testing::LoadTest("O3");
  core::Trajectory scratch;
  ModelTuneOptions options;
  options.model = ModelKind::kSmac;
  const ModelTuneResult r = TuneModel(o3, options, scratch);
  EXPECT_EQ(TunedParameterName(ModelKind::kSmac), "kv_scale");
  ASSERT_EQ(r.status, StaircaseResult::Status::kWindow) << StaircaseStatusName(r.status);
  ASSERT_TRUE(r.bracketed());
  EXPECT_LE(r.value_lo, r.value);
  EXPECT_LE(r.value, r.value_hi);
  // Half of a 2 deg ray at the target's side, 0.86 m from its CG: 15 mm; more off its middle.
  EXPECT_GT(r.half_ray_width_m, 0.014);
  EXPECT_LT(r.half_ray_width_m, 0.03);
  for (int i = 0; i <= kBracketProbes; ++i) {
    const double scale = r.value_lo + (r.value_hi - r.value_lo) * i / kBracketProbes;
    ModelTuneResult at = r;
    at.value = scale;
    const double length_m = SimulateDamage_m(WithTuned(o3, at), ModelKind::kSmac, scratch);
    EXPECT_LE(std::abs(length_m - *o3.measured.damage_length_m), r.half_ray_width_m) << scale;
  }
  EXPECT_DOUBLE_EQ(r.bullet_kv_N_per_m2, o3.smac.bullet_kv_N_per_m2 * r.value);
  EXPECT_DOUBLE_EQ(r.target_kv_N_per_m2, o3.smac.target_kv_N_per_m2 * r.value);
  // The generic stiffnesses give about half the measured length, so the tuned scale is softer.
  EXPECT_LT(SimulateDamage_m(o3, ModelKind::kSmac, scratch), 0.6 * *o3.measured.damage_length_m);
  EXPECT_LT(r.value, 1.0);
}

TEST(ModelTuning, SmacRefusesTheSpringStiffness) {
  const core::Scenario o3 = testing::LoadTest("O3");
  TuneOptions options;
  options.model = ModelKind::kSmac;
  try {
    TuneStiffness(o3, options);
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("smac"), std::string::npos) << text;
    EXPECT_NE(text.find("contact.stiffness"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace sideswipe::studies
