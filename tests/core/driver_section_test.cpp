// Verifies the [bullet.driver] / [target.driver] sections (docs/driver-inputs.md): keys in any of
// their units, the table form, --set overrides, the time window, and each bad-input case of issue
// 13 as an InputError naming the file, the key, the value and what was expected.
#include "core/driver_section.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/scenario_loader.h"
#include "core/units.h"
#include "tests/core/expect_load_error.h"
#include "tests/scratch_folder.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

// Unit conversions multiply once: rounding only.
constexpr double kRounding = 1e-12;

const fs::path kSource = SIDESWIPE_SOURCE_DIR;

class DriverSectionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = sideswipe::testing::FreshScratchFolder("driver");
    const fs::path data = kSource / "data";
    std::ifstream in(data / "tests/O3.toml");
    scene_.assign(std::istreambuf_iterator<char>(in), {});
    // The files the shipped scene names (vehicles, defaults) stay where it points.
    const std::string from = "\"../", to = "\"" + data.string() + "/";
    for (std::size_t at = scene_.find(from); at != std::string::npos; at = scene_.find(from)) {
      scene_.replace(at, from.size(), to);
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// O3 with `extra` appended.
  std::string Scene(const std::string& extra) {
    const fs::path path = dir_ / "scene.toml";
    std::ofstream(path) << scene_ << "\n" << extra;
    return path.string();
  }
  void ExpectError(const std::string& path, const std::vector<std::string>& parts,
                   const std::vector<std::string>& overrides = {}) {
    sideswipe::testing::ExpectLoadError(path, parts, overrides);
  }
  fs::path dir_;
  std::string scene_;
};

TEST_F(DriverSectionTest, NoSectionMeansNoInputs) {
  const Scenario s = LoadScenario(Scene(""));
  EXPECT_FALSE(s.bullet_driver.Any());
  EXPECT_FALSE(s.target_driver.Any());
}

TEST_F(DriverSectionTest, KeysInTheirUnits) {
  const Scenario s = LoadScenario(
      Scene("[target.driver]\nbrake_g = 0.3\nbrake_front_share = 0.7\nstart_ms = 100\n"
            "end_s = 1.5\n[bullet.driver]\ndrive_force_lbf = 200\ndriven_axle = \"rear\"\n"));
  EXPECT_NEAR(s.target_driver.brake_mps2, 0.3 * units::kG_mps2, kRounding);
  EXPECT_DOUBLE_EQ(s.target_driver.brake_front_share, 0.7);
  EXPECT_NEAR(s.target_driver.start_s, 0.1, kRounding);
  EXPECT_DOUBLE_EQ(s.target_driver.end_s, 1.5);
  EXPECT_DOUBLE_EQ(s.target_driver.Brake_mps2(0.05), 0.0);  // before the window
  EXPECT_DOUBLE_EQ(s.target_driver.Brake_mps2(2.0), 0.0);   // after it
  EXPECT_NEAR(s.bullet_driver.drive_force_N, 200.0 * units::kPoundForce_N, 1e-9);
  EXPECT_EQ(s.bullet_driver.driven_axle, DriverInputs::Axle::kRear);
  EXPECT_FALSE(s.bullet_driver.BrakesOn());
}

TEST_F(DriverSectionTest, TablesInterpolateLinearly) {
  const Scenario s =
      LoadScenario(Scene("[target.driver]\nbrake_g_table = [[0.0, 0.1], [0.5, 0.3]]\n"
                         "[bullet.driver]\ndrive_force_kN_table = [[0.2, 1.0], [0.4, 3.0]]\n"));
  EXPECT_NEAR(s.target_driver.Brake_mps2(0.25), 0.2 * units::kG_mps2, 1e-12);
  EXPECT_NEAR(s.target_driver.Brake_mps2(1.0), 0.3 * units::kG_mps2, 1e-12);  // held
  EXPECT_NEAR(s.bullet_driver.DriveForce_N(0.3), 2000.0, 1e-9);
  EXPECT_NEAR(s.bullet_driver.DriveForce_N(0.0), 1000.0, 1e-9);
}

TEST_F(DriverSectionTest, SetOverridesLikeEveryOtherKey) {
  const std::string path = Scene("[target.driver]\nbrake_g = 0.1\n");
  const Scenario s =
      LoadScenario(path, {"target.driver.brake_mps2=2.5", "bullet.driver.brakes_locked=true"});
  EXPECT_DOUBLE_EQ(s.target_driver.brake_mps2, 2.5);  // another unit replaces the file's
  EXPECT_TRUE(s.bullet_driver.brakes_locked);
  ExpectError(path, {"--set: target.driver.pedal", "unknown key", "brake_<unit>"},
              {"target.driver.pedal=1"});
}

TEST_F(DriverSectionTest, BadInputNamesFileKeyValueAndExpectation) {
  // A braking demand above mu (0.6 in O3).
  ExpectError(Scene("[target.driver]\nbrake_g = 0.7\n"),
              {"scene.toml: target.driver.brake_g", "got 0.7", "at most tires.mu = 0.6"});
  ExpectError(Scene("[target.driver]\nbrake_g_table = [[0, 0.1], [1, 0.8]]\n"),
              {"target.driver.brake_g_table", "at most tires.mu"});
  // A negative drive force.
  ExpectError(Scene("[bullet.driver]\ndrive_force_N = -100\n"),
              {"scene.toml: bullet.driver.drive_force_N", "got -100", "a force in [0, 1e+07] N"});
  // A start after the end.
  ExpectError(Scene("[target.driver]\nbrake_g = 0.2\nstart_s = 2.0\nend_s = 1.0\n"),
              {"target.driver.start_s", "got 2", "a start time before target.driver.end"});
  // A table with decreasing times.
  ExpectError(Scene("[target.driver]\nbrake_g_table = [[0.5, 0.1], [0.2, 0.3]]\n"),
              {"target.driver.brake_g_table", "strictly increasing times"});
  // Locked brakes with a drive force.
  ExpectError(Scene("[bullet.driver]\nbrakes_locked = true\ndrive_force_N = 500\n"),
              {"bullet.driver.drive_force_N", "got 500", "no drive force with"});
  // Unknown keys and units, wrong types.
  ExpectError(Scene("[target.driver]\nbrake_furlong = 1\n"),
              {"target.driver.brake_furlong", "unit 'furlong'", "mps2, g"});
  ExpectError(Scene("[target.driver]\ndriven_axle = \"middle\"\n"),
              {"target.driver.driven_axle", "\"middle\"", "front|rear"});
  ExpectError(Scene("[target.driver]\nbrakes_locked = 1\n"),
              {"target.driver.brakes_locked", "true or false"});
}

}  // namespace
}  // namespace sideswipe::core
