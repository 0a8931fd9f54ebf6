// Verifies the [uncertainty] section and the data-file defaults the test scenes name: a shipped
// scene carries the ten ranges of data/uncertainty/defaults.toml in SI; a scene key replaces the
// default's; every bad key, unit, form or range is an InputError naming the file, the key, the
// value and what was expected; a --set into [uncertainty] is refused. The EDSMAC defaults of
// data/smac/edsmac_defaults.toml reach the scenes with the figures they had inline, and a scene
// key replaces one of them. A normal distribution is read in the key's unit with its bounds, a bad
// distribution (unknown name, lower bound above upper, sd <= 0, mean outside the bounds) is
// refused; correlations outside [-1, 1], naming an unknown input or one without a range, or making
// a matrix that is not positive definite are refused naming the file and the value. The [evidence]
// section reads each item in its key's unit and refuses unknown items, units, zero spreads and
// exact items other than the damage length.
#include "core/uncertainty_section.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/scenario_loader.h"
#include "core/units.h"
#include "tests/scratch_folder.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;
using units::kDeg_rad;

/// O3 with its [uncertainty] section replaced by `section`, in a temporary folder, with the
/// scene's data/ references made absolute.
class UncertaintyScene : public ::testing::Test {
 protected:
  std::string Write(const std::string& section) {
    const fs::path source = fs::path(SIDESWIPE_SOURCE_DIR) / "data" / "tests" / "O3.toml";
    std::ifstream in(source);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text = text.substr(0, text.find("[uncertainty]")) + section;
    const std::string data = std::string(SIDESWIPE_SOURCE_DIR) + "/data/";
    for (std::size_t at = text.find("\"../"); at != std::string::npos; at = text.find("\"../")) {
      text.replace(at, 4, "\"" + data);
    }
    dir_ = testing::FreshScratchFolder("uncertainty");
    path_ = (dir_ / "scene.toml").string();
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  /// The message of the InputError LoadScenario throws.
  std::string ErrorOf(const std::string& section) {
    try {
      LoadScenario(Write(section));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
  std::string path_;
};

TEST(Uncertainty, ShippedSceneCarriesTheDefaultsInSi) {
  const Scenario o3 = testing::LoadTest("O3");
  // Every input has a default range but the struck car's speed, which a case states (its EDR or
  // GPS speed, [evidence] target_speed) and the staged tests fix at rest.
  EXPECT_EQ(o3.uncertainty.inputs.size(), UncertainInputPaths().size() - 1);
  EXPECT_FALSE(o3.uncertainty.inputs.contains("impact.target_speed"));
  const UncertainRange& angle = o3.uncertainty.inputs.at("impact.approach_angle");
  EXPECT_EQ(angle.form, UncertainRange::Form::kInterval);
  EXPECT_DOUBLE_EQ(angle.lo, 10.0 * kDeg_rad);
  EXPECT_DOUBLE_EQ(angle.hi, 20.0 * kDeg_rad);
  EXPECT_TRUE(angle.from_defaults);
  const UncertainRange& k = o3.uncertainty.inputs.at("contact.stiffness");
  EXPECT_DOUBLE_EQ(k.lo, 100.0 * units::kLbfPerIn_N_per_m);
  const UncertainRange& mass = o3.uncertainty.inputs.at("bullet.mass");
  EXPECT_EQ(mass.form, UncertainRange::Form::kFraction);
  EXPECT_DOUBLE_EQ(mass.Low(1000.0), 950.0);
  const UncertainRange& mu = o3.uncertainty.inputs.at("contact.mu_slide");
  EXPECT_DOUBLE_EQ(mu.High(0.5), 0.6);
}

TEST_F(UncertaintyScene, SceneKeyReplacesTheDefault) {
  const Scenario s =
      LoadScenario(Write("[uncertainty]\ndefaults = \"../uncertainty/defaults.toml\"\n"
                         "\"impact.approach_angle_deg\" = [12.0, 18.0]\n"));
  const UncertainRange& angle = s.uncertainty.inputs.at("impact.approach_angle");
  EXPECT_DOUBLE_EQ(angle.lo, 12.0 * kDeg_rad);
  EXPECT_FALSE(angle.from_defaults);
  EXPECT_TRUE(s.uncertainty.inputs.at("tires.mu").from_defaults);
}

TEST_F(UncertaintyScene, BadKeysAndRangesNameFileKeyValueAndExpectation) {
  std::string e = ErrorOf("[uncertainty]\n\"solver.max_step_s\" = [0.001, 0.002]\n");
  EXPECT_NE(e.find(path_), std::string::npos) << e;
  EXPECT_NE(e.find("solver.max_step_s"), std::string::npos) << e;
  EXPECT_NE(e.find("impact.approach_angle"), std::string::npos) << e;  // the list expected
  e = ErrorOf("[uncertainty]\n\"bullet.mass_furlong\" = [1, 2]\n");
  EXPECT_NE(e.find("furlong"), std::string::npos) << e;
  e = ErrorOf("[uncertainty]\n\"impact.approach_angle_deg\" = [20.0, 10.0]\n");
  EXPECT_NE(e.find("impact.approach_angle_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("20.0, 10.0"), std::string::npos) << e;
  EXPECT_NE(e.find("lo <= hi"), std::string::npos) << e;
  e = ErrorOf("[uncertainty]\n\"impact.approach_angle_deg\" = [0.0, 10.0]\n");
  EXPECT_NE(e.find("(0, 180)"), std::string::npos) << e;
  e = ErrorOf("[uncertainty]\n\"bullet.mass_kg\" = { plus_minus_percent = 120.0 }\n");
  EXPECT_NE(e.find("0 <= p < 100"), std::string::npos) << e;
  e = ErrorOf("[uncertainty]\n\"bullet.mass_kg\" = \"wide\"\n");
  EXPECT_NE(e.find("[lo, hi]"), std::string::npos) << e;
  e = ErrorOf("[uncertainty]\ndefaults = \"none.toml\"\n");
  EXPECT_NE(e.find("none.toml"), std::string::npos) << e;
}

TEST(Uncertainty, SetIntoTheSectionIsRefused) {
  EXPECT_THROW(testing::LoadTest("O3", {"uncertainty.tires.mu=0.2"}), InputError);
}

TEST(SmacDefaults, ScenesGetTheInlineFiguresAndMayReplaceOne) {
  for (const std::string& id : testing::kStagedTests) {
    const Scenario s = testing::LoadTest(id);
    ASSERT_TRUE(s.smac.given) << id;
    EXPECT_DOUBLE_EQ(s.smac.ray_spacing_rad, 2.0 * kDeg_rad) << id;
    EXPECT_DOUBLE_EQ(s.smac.mu, 0.55) << id;
    EXPECT_DOUBLE_EQ(s.smac.restitution_c0, 0.04606) << id;
    EXPECT_DOUBLE_EQ(s.smac.collision_step_s, 1e-3) << id;
    EXPECT_TRUE(s.smac.bullet_rays_sample_interface) << id;
    EXPECT_DOUBLE_EQ(s.smac.bullet_kv_N_per_m2, 93.4 * units::kLbfPerIn2_N_per_m2) << id;
  }
  const Scenario s = testing::LoadTest("O3", {"smac.mu=0.4"});
  EXPECT_DOUBLE_EQ(s.smac.mu, 0.4);
}

constexpr const char* kDefaults = "[uncertainty]\ndefaults = \"../uncertainty/defaults.toml\"\n";

TEST_F(UncertaintyScene, NormalDistributionIsReadInTheKeysUnit) {
  const Scenario s = LoadScenario(
      Write(std::string(kDefaults) +
            "\"contact.stiffness_lbf_per_in\" = { distribution = \"normal\", mean = 125.0, "
            "sd = 10.0, bounds = [100.0, 150.0] }\n"
            "\"tires.mu\" = { distribution = \"normal\", sd = 0.05, plus_minus = 0.15 }\n"
            "\"contact.mu_slide\" = { distribution = \"uniform\", plus_minus = 0.1 }\n"));
  const UncertainRange& k = s.uncertainty.inputs.at("contact.stiffness");
  EXPECT_EQ(k.distribution, UncertainRange::Distribution::kNormal);
  EXPECT_DOUBLE_EQ(k.mean, 125.0 * units::kLbfPerIn_N_per_m);
  EXPECT_DOUBLE_EQ(k.sd, 10.0 * units::kLbfPerIn_N_per_m);
  EXPECT_DOUBLE_EQ(k.hi, 150.0 * units::kLbfPerIn_N_per_m);
  const UncertainRange& mu = s.uncertainty.inputs.at("tires.mu");
  EXPECT_EQ(mu.distribution, UncertainRange::Distribution::kNormal);
  EXPECT_TRUE(std::isnan(mu.mean));  // the scene's value
  EXPECT_DOUBLE_EQ(mu.High(0.6), 0.75);
  EXPECT_EQ(s.uncertainty.inputs.at("contact.mu_slide").distribution,
            UncertainRange::Distribution::kUniform);
}

TEST_F(UncertaintyScene, BadDistributionsAreRefusedNamingKeyAndValue) {
  const std::string key = "\"tires.mu\" = ";
  for (const auto& [text, needle] : std::vector<std::pair<std::string, std::string>>{
           {"{ distribution = \"lognormal\", plus_minus = 0.1 }", "lognormal"},
           {"{ distribution = \"uniform\", bounds = [0.7, 0.5] }", "lo <= hi"},
           {"{ distribution = \"normal\", sd = 0.0, plus_minus = 0.1 }", "sd"},
           {"{ distribution = \"normal\", sd = 0.1, mean = 0.9, bounds = [0.5, 0.7] }", "mean"},
           {"{ distribution = \"normal\", plus_minus = 0.1 }", "sd = s"},
           {"{ bounds = [0.5, 0.7] }", "distribution"},
       }) {
    const std::string e = ErrorOf(std::string(kDefaults) + key + text + "\n");
    EXPECT_NE(e.find("scene.toml"), std::string::npos) << e;
    EXPECT_NE(e.find("tires.mu"), std::string::npos) << e;
    EXPECT_NE(e.find(needle), std::string::npos) << text << ": " << e;
  }
}

TEST_F(UncertaintyScene, CorrelationsAreReadAndBadOnesRefused) {
  const Scenario s = LoadScenario(Write(
      std::string(kDefaults) + "correlations = [[\"bullet.mass_kg\", \"target.mass\", 0.5]]\n"));
  ASSERT_EQ(s.uncertainty.correlations.size(), 1u);
  EXPECT_EQ(s.uncertainty.correlations[0].a, "bullet.mass");
  EXPECT_EQ(s.uncertainty.correlations[0].b, "target.mass");
  EXPECT_DOUBLE_EQ(s.uncertainty.correlations[0].rho, 0.5);
  for (const auto& [text, needle] : std::vector<std::pair<std::string, std::string>>{
           {"[[\"bullet.mass\", \"target.mass\", 1.5]]", "[-1, 1]"},
           {"[[\"bullet.mass\", \"bullet.wheelbase\", 0.2]]", "an input the studies can vary"},
           {"[[\"bullet.mass\", \"bullet.mass\", 0.2]]", "two different inputs"},
           {"[[\"tires.mu\", \"contact.mu_slide\", 0.9], [\"tires.mu\", \"bullet.mass\", 0.9], "
            "[\"contact.mu_slide\", \"bullet.mass\", -0.9]]",
            "positive definite"},
           {"[[\"tires.mu\", \"contact.mu_slide\", 1.0]]", "positive definite"},
       }) {
    const std::string e = ErrorOf(std::string(kDefaults) + "correlations = " + text + "\n");
    EXPECT_NE(e.find("scene.toml: uncertainty.correlations"), std::string::npos) << e;
    EXPECT_NE(e.find(needle), std::string::npos) << text << ": " << e;
  }
  // An input without a range: no defaults file, only one range.
  const std::string e = ErrorOf(
      "[uncertainty]\n\"tires.mu\" = { plus_minus = 0.1 }\n"
      "correlations = [[\"tires.mu\", \"contact.mu_slide\", 0.3]]\n");
  EXPECT_NE(e.find("contact.mu_slide has none"), std::string::npos) << e;
}

TEST_F(UncertaintyScene, EvidenceIsReadInTheKeysUnit) {
  const Scenario s = LoadScenario(
      Write(std::string(kDefaults) + "[evidence]\ndamage_length_cm = { value = 99.0, sd = 2.0 }\n"
                                     "patch_width_m = { value = 0.15, half_range = 0.05 }\n"
                                     "target_delta_v_kph = { value = 3.6, sd = 0.36 }\n"
                                     "target_peak_ax_g = { value = 0.18, sd = 0.02 }\n"
                                     "approach_speed_prior_kph = [2.0, 12.0]\n"));
  const EvidenceParams& e = s.evidence;
  ASSERT_TRUE(e[EvidenceKind::kDamageLength]);
  EXPECT_DOUBLE_EQ(e[EvidenceKind::kDamageLength]->value, 0.99);
  EXPECT_DOUBLE_EQ(e[EvidenceKind::kDamageLength]->spread, 0.02);
  EXPECT_EQ(e[EvidenceKind::kPatchWidth]->form, EvidenceSpread::kHalfRange);
  EXPECT_NEAR(e[EvidenceKind::kTargetDeltaV]->value, 1.0, 1e-15);
  EXPECT_NEAR(e[EvidenceKind::kTargetPeakAx]->spread, 0.02 * units::kG_mps2, 1e-15);
  ASSERT_TRUE(e.approach_speed_prior_mps);
  EXPECT_NEAR((*e.approach_speed_prior_mps)[1], 12.0 / 3.6, 1e-15);
  EXPECT_FALSE(e[EvidenceKind::kCrushDepth]);
  EXPECT_FALSE(testing::LoadTest("O3").evidence.Any());
}

TEST_F(UncertaintyScene, BadEvidenceIsRefusedNamingKeyAndValue) {
  for (const auto& [text, needle] : std::vector<std::pair<std::string, std::string>>{
           {"skid_length_m = { value = 1.0, sd = 0.1 }", "unknown evidence item"},
           {"damage_length_ft2 = 3.0", "unit 'ft2'"},
           {"target_delta_v_kph = 3.4", "only the damage length may be exact"},
           {"target_delta_v_kph = { value = 3.4, sd = 0.0 }", "s > 0"},
           {"target_delta_v_kph = { value = 3.4, sd = 0.2, half_range = 0.3 }", "half_range"},
           {"damage_length_m = { value = -1.0, sd = 0.1 }", "a length in (0, 20] m"},
           {"approach_speed_prior_kph = [9.0, 4.0]", "lo < hi"},
       }) {
    const std::string e = ErrorOf(std::string(kDefaults) + "[evidence]\n" + text + "\n");
    EXPECT_NE(e.find("scene.toml: evidence."), std::string::npos) << e;
    EXPECT_NE(e.find(needle), std::string::npos) << text << ": " << e;
  }
}

}  // namespace
}  // namespace sideswipe::core
