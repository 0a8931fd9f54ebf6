// Verifies the [uncertainty] section and the data-file defaults the test scenes name: a shipped
// scene carries the ten ranges of data/uncertainty/defaults.toml in SI; a scene key replaces the
// default's; every bad key, unit, form or range is an InputError naming the file, the key, the
// value and what was expected; a --set into [uncertainty] is refused. The EDSMAC defaults of
// data/smac/edsmac_defaults.toml reach the scenes with the figures they had inline, and a scene
// key replaces one of them.
#include "core/uncertainty_section.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "core/scenario_loader.h"
#include "core/units.h"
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
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("sideswipe_uncertainty_" + std::string(info->name()));
    fs::create_directories(dir_);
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
  EXPECT_EQ(o3.uncertainty.inputs.size(), UncertainInputPaths().size());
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

}  // namespace
}  // namespace sideswipe::core
