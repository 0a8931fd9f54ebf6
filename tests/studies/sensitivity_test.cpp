// Verifies the sensitivity study: the baseline is the tuned k; k from 100 to 150 lbf/in raises the
// target's peak a_x and shortens the sliding (a stiffer spring builds friction sooner, docs/model.md
// "Inverse problems"); every re-tuned case still matches the damage within 1 mm; the patch width
// acts only through re-tuning and k has no re-tuned column; every input of the defaults but the
// angle is studied, and at least the friction, mass, inertia and contact-point ends re-tune (so
// the 1 mm check cannot pass by checking nothing); a scene range replaces the default's.
#include "studies/sensitivity.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/units.h"
#include "report/sensitivity_tables.h"
#include "studies/stiffness_tuning.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

/// The paper's tuning tolerance [m].
constexpr double kSlidingTolerance_m = 1e-3;
/// Input ends that re-tune on M4 (every input but k and the patch, low and high): all of them
/// tune within 20-400 lbf/in on the shipped scene.
constexpr int kRetunableEnds = 14;

TEST(Sensitivity, StiffnessRaisesPeakAxAndShortensSliding) {
  const core::Scenario m4 = testing::LoadTest("M4");
  const SensitivityStudy s = RunSensitivity(m4);
  EXPECT_NEAR(s.tuned_k_N_per_m, TuneStiffness(m4).k_N_per_m, 1e-9);
  const SensitivityInput& k = s.inputs.front();
  ASSERT_TRUE(k.low.direct && k.high.direct);
  EXPECT_GT(k.high.direct->peak_target_ax_mps2, k.low.direct->peak_target_ax_mps2);
  EXPECT_LT(k.high.direct->sliding_distance_m, k.low.direct->sliding_distance_m);
  EXPECT_FALSE(k.low.retuned || k.high.retuned);
}

TEST(Sensitivity, RetunedCasesMatchTheDamageAndPatchActsOnlyThroughRetuning) {
  const core::Scenario m4 = testing::LoadTest("M4");
  const SensitivityStudy s = RunSensitivity(m4);
  const double damage_m = *m4.measured.damage_length_m;
  bool saw_patch = false;
  int retuned = 0;
  for (const SensitivityInput& input : s.inputs) {
    for (const SensitivityCase* c : {&input.low, &input.high}) {
      if (input.name.rfind("patch", 0) == 0) {
        saw_patch = true;
        EXPECT_FALSE(c->direct);
        ASSERT_TRUE(c->retuned) << c->note;
        EXPECT_NEAR(c->retuned->sliding_distance_m, damage_m - std::stod(c->value_text),
                    kSlidingTolerance_m);
      } else if (c->retuned) {
        ++retuned;
        EXPECT_NEAR(c->retuned->sliding_distance_m, damage_m - *m4.measured.patch_width_m,
                    kSlidingTolerance_m)
            << input.name;
      }
    }
  }
  EXPECT_TRUE(saw_patch);
  // Two ends of mu_slide, mu_tire, two masses, two yaw inertias and the contact point: 14 ends.
  EXPECT_GE(retuned, kRetunableEnds);
  EXPECT_NE(report::SensitivityCsv(s).find("retuned"), std::string::npos);
}

TEST(Sensitivity, InputsComeFromTheUncertaintySection) {
  const core::Scenario m4 = testing::LoadTest("M4");
  const SensitivityStudy s = RunSensitivity(m4);
  // The nine inputs of data/uncertainty/defaults.toml but the approach angle.
  ASSERT_EQ(s.inputs.size(), 9u);
  for (const SensitivityInput& input : s.inputs)
    EXPECT_EQ(input.name.find("angle"), std::string::npos);
  core::Scenario narrow = m4;
  narrow.uncertainty.inputs["contact.mu_slide"].form = core::UncertainRange::Form::kInterval;
  narrow.uncertainty.inputs["contact.mu_slide"].lo = 0.45;
  narrow.uncertainty.inputs["contact.mu_slide"].hi = 0.55;
  const SensitivityStudy n = RunSensitivity(narrow);
  EXPECT_EQ(n.inputs[1].name, "mu_slide");
  EXPECT_EQ(n.inputs[1].low.value_text, "0.45");
  EXPECT_EQ(n.inputs[1].high.value_text, "0.55");
}

TEST(Sensitivity, SmacIsRefusedNamingTheStiffness) {
  EXPECT_THROW(RunSensitivity(testing::LoadTest("M4"), models::ModelKind::kSmac), core::InputError);
}

}  // namespace
}  // namespace sideswipe::studies
