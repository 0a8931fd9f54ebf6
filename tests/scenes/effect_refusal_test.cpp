// Verifies the refusal table of the model layer (src/models/model_run.cpp) against what each model
// applies: every effect a model cannot apply is refused before it runs with a core::InputError
// whose message names the scene file, the [effects] key as the scene spells it, the model and what
// to run instead; every effect a model applies is accepted.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/errors.h"
#include "models/model_run.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::models {
namespace {

using testing::LoadTest;

struct Case {
  std::string set;  ///< The --set that switches the effect on.
  std::string key;  ///< The key the message must name.
  ModelKind kind;   ///< The model.
  bool refused;     ///< Whether that model refuses it.
};

const std::vector<Case> kCases = {
    {"effects.rolling_resistance_c_rr=0.015", "effects.rolling_resistance_c_rr", ModelKind::kSmac,
     false},
    {"effects.sprung_frequency_hz=2", "effects.sprung_frequency_hz", ModelKind::kSmac, false},
    {"effects.contact_damping_N_s_per_m=3000", "effects.contact_damping_N_s_per_m",
     ModelKind::kSmac, true},
    {"effects.progressive_stiffness_N_per_m2=1e6", "effects.progressive_stiffness_N_per_m2",
     ModelKind::kSmac, true},
    {"effects.ku_over_k=4", "effects.ku_over_k", ModelKind::kSmac, true},
    {"effects.rolling_resistance_c_rr=0.015", "effects.rolling_resistance_c_rr",
     ModelKind::kScene3d, false},
    {"effects.contact_damping_N_s_per_m=3000", "effects.contact_damping_N_s_per_m",
     ModelKind::kScene3d, false},
    {"effects.progressive_stiffness_N_per_m2=1e6", "effects.progressive_stiffness_N_per_m2",
     ModelKind::kScene3d, false},
    {"effects.ku_over_k=4", "effects.ku_over_k", ModelKind::kScene3d, false},
    {"effects.sprung_frequency_hz=2", "effects.sprung_frequency_hz", ModelKind::kScene3d, true},
};

TEST(EffectRefusalTest, EachModelRefusesExactlyWhatItCannotApply) {
  for (const Case& c : kCases) {
    const core::Scenario s = LoadTest("O3", {c.set});
    const std::string label = c.set + " with " + ModelName(c.kind);
    if (!c.refused) {
      EXPECT_NO_THROW(RequireCanRun(s, c.kind)) << label;
      continue;
    }
    try {
      RequireCanRun(s, c.kind);
      ADD_FAILURE() << label << " was not refused";
    } catch (const core::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("O3.toml"), std::string::npos) << what;
      EXPECT_NE(what.find(c.key), std::string::npos) << what;
      EXPECT_NE(what.find("--model " + ModelName(c.kind)), std::string::npos) << what;
      EXPECT_NE(what.find("--model spring"), std::string::npos) << what;
    }
    // Run refuses too, before it runs.
    core::Trajectory out;
    EXPECT_THROW(models::Run(s, c.kind, out), core::InputError) << label;
    EXPECT_TRUE(out.samples.empty()) << label;
  }
}

TEST(EffectRefusalTest, TheSpringModelAppliesEveryEffect) {
  const core::Scenario s =
      LoadTest("O3", {"effects.rolling_resistance_c_rr=0.015", "effects.sprung_frequency_hz=2",
                      "effects.contact_damping_N_s_per_m=3000",
                      "effects.progressive_stiffness_N_per_m2=1e6", "effects.ku_over_k=4"});
  EXPECT_NO_THROW(RequireCanRun(s, ModelKind::kSpring));
}

TEST(EffectRefusalTest, TheScene3dRefusalSaysTheSuspensionIsWhatSprungMassApproximates) {
  const core::Scenario s = LoadTest("O3", {"effects.sprung_frequency_hz=2"});
  try {
    RequireCanRun(s, ModelKind::kScene3d);
    FAIL() << "not refused";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("suspension"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sideswipe::models
