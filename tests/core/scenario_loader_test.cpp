// Verifies scene loading: the seven shipped tests load and give the SI values of paper-data.toml;
// --set overrides (unit replacement, vehicle overrides, TOML and bare values); and every kind of
// bad input is an InputError whose message names the file, the key, the value and what was
// expected.
#include "core/scenario_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/scene_schema.h"
#include "core/units.h"
#include "tests/core/expect_load_error.h"
#include "tests/scratch_folder.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;

// Data files print 2-4 significant digits; conversions are exact: rounding error only.
constexpr double kRounding = 1e-9;

const fs::path kSource = SIDESWIPE_SOURCE_DIR;

// ---------------------------------------------------------------------------------------------
// Shipped data.

struct PaperTest {
  const char* id;
  StruckSide side;
  double contact_x_m;
  double speed_kph;
  double duration_ms;
  double ax_g, ay_g, delta_v_kph, damage_cm, patch_width_m;
};

// paper-data.toml [[tests]] and [contact_points_m].
const PaperTest kPaperTests[] = {
    {"M2", StruckSide::kRight, -0.60, 3.4, 1000, 0.11, -0.08, 1.6, 53, 0.10},
    {"M4", StruckSide::kRight, 0.00, 6.4, 870, 0.21, -0.18, 3.2, 94, 0.15},
    {"M6", StruckSide::kRight, -0.95, 10.0, 900, 0.38, -0.24, 5.0, 140, 0.18},
    {"O2", StruckSide::kLeft, -0.60, 3.2, 830, 0.10, 0.08, 1.4, 51, 0.10},
    {"O3", StruckSide::kLeft, 0.00, 5.3, 820, 0.20, 0.12, 3.1, 69, 0.13},
    {"O4", StruckSide::kLeft, 0.00, 6.4, 1070, 0.18, 0.11, 3.4, 99, 0.15},
    {"O6", StruckSide::kLeft, -0.95, 9.5, 1100, 0.28, 0.26, 4.7, 142, 0.18},
};

TEST(ScenarioLoaderTest, ShippedTestsMatchPaperData) {
  for (const PaperTest& p : kPaperTests) {
    SCOPED_TRACE(p.id);
    const Scenario s =
        LoadScenario((kSource / "data/tests" / (std::string(p.id) + ".toml")).string());
    EXPECT_EQ(s.id, p.id);
    EXPECT_EQ(s.impact.struck_side, p.side);
    EXPECT_EQ(s.impact.bullet_corner, StrikingEnd::kFront);
    EXPECT_NEAR(s.impact.contact_point_x_m, p.contact_x_m, kRounding);
    EXPECT_NEAR(s.impact.approach_speed_mps, p.speed_kph / 3.6, kRounding);
    EXPECT_NEAR(s.impact.approach_angle_rad, 15.0 * std::numbers::pi / 180.0, kRounding);
    EXPECT_DOUBLE_EQ(s.impact.target_speed_mps, 0.0);
    EXPECT_EQ(s.contact.law.kind, ForceLawSpec::Kind::kLinear);
    EXPECT_NEAR(s.contact.law.stiffness_N_per_m, 110.0 * units::kLbfPerIn_N_per_m, 1e-6);
    EXPECT_DOUBLE_EQ(s.contact.mu_slide, 0.5);
    EXPECT_DOUBLE_EQ(s.tires.mu, 0.6);
    EXPECT_NEAR(*s.measured.duration_s, p.duration_ms / 1000.0, kRounding);
    EXPECT_NEAR(*s.measured.peak_ax_g, p.ax_g, kRounding);
    EXPECT_NEAR(*s.measured.peak_ay_g, p.ay_g, kRounding);
    EXPECT_NEAR(*s.measured.delta_v_mps, p.delta_v_kph / 3.6, kRounding);
    EXPECT_NEAR(*s.measured.damage_length_m, p.damage_cm / 100.0, kRounding);
    EXPECT_NEAR(*s.measured.patch_width_m, p.patch_width_m, kRounding);
    const bool m_series = p.id[0] == 'M';
    EXPECT_DOUBLE_EQ(s.bullet_corner_offset_m[0], m_series ? 0.20 : 0.0);
    EXPECT_DOUBLE_EQ(s.bullet_corner_offset_m[1], m_series ? 0.20 : 0.0);
    // Vehicles: paper-data.toml [vehicles.*].
    EXPECT_DOUBLE_EQ(s.bullet.mass_kg, 1542.0);
    EXPECT_DOUBLE_EQ(s.bullet.yaw_inertia_kgm2, 2760.0);
    EXPECT_DOUBLE_EQ(s.bullet.wheelbase_m, 2.756);
    EXPECT_DOUBLE_EQ(s.bullet.cg_to_front_axle_m, 1.047);
    EXPECT_DOUBLE_EQ(s.target.mass_kg, 1338.0);
    EXPECT_DOUBLE_EQ(s.target.length_m, 4.803);
    EXPECT_DOUBLE_EQ(s.target.width_m, 1.714);
    EXPECT_DOUBLE_EQ(s.target.cg_to_front_axle_m, 0.998);
    EXPECT_GT(s.target.RearOverhang_m(), 0.0);
  }
  const Scenario o3 = LoadScenario((kSource / "data/tests/O3.toml").string());
  EXPECT_NEAR(o3.impact.approach_speed_mps, 1.4722, 1e-4);  // 5.3 km/h
  EXPECT_NEAR(*o3.measured.crush_depth_m, 0.0, kRounding);
  const Scenario m2 = LoadScenario((kSource / "data/tests/M2.toml").string());
  EXPECT_NEAR(*m2.measured.bullet_fx_N, 589.0 * units::kPoundForce_N, 1e-9);  // Table 4
  EXPECT_NEAR(*m2.measured.target_fy_N, 909.0 * units::kPoundForce_N, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Synthetic scenes in a temporary folder.

const char* kVehicle = R"(name = "box car"
mass_kg = 1500.0
yaw_inertia_kgm2 = 2500.0
length_m = 4.8
width_m = 1.8
height_m = 1.4
wheelbase_m = 2.7
cg_to_front_axle_m = 1.1
front_overhang_m = 1.0
track_front_m = 1.5
track_rear_m = 1.5
cg_height_m = 0.5
roll_inertia_kgm2 = 500.0
pitch_inertia_kgm2 = 2400.0
)";

const char* kScene = R"(id = "T1"
title = "synthetic"
[bullet]
vehicle = "car.toml"
[target]
vehicle = "car.toml"
[impact]
struck_side = "left"
contact_point_x_m = 0.0
approach_angle_deg = 15.0
approach_speed_kph = 5.3
[contact]
law = "linear"
stiffness_lbf_per_in = 110.0
[measured]
damage_length_cm = 69
)";

class ScenarioLoaderFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = sideswipe::testing::FreshScratchFolder("loader");
    Write("car.toml", kVehicle);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  /// The base scene with `from` replaced by `to` (from must occur).
  std::string Scene(const std::string& from = "", const std::string& to = "") {
    std::string text = kScene;
    if (!from.empty()) {
      const std::size_t at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return Write("scene.toml", text);
  }
  /// The vehicle file with `from` replaced by `to`.
  void Vehicle(const std::string& from, const std::string& to) {
    std::string text = kVehicle;
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    Write("car.toml", text);
  }
  /// Loads and expects an InputError whose message contains every one of `parts`.
  void ExpectError(const std::string& path, const std::vector<std::string>& parts,
                   const std::vector<std::string>& overrides = {}) {
    sideswipe::testing::ExpectLoadError(path, parts, overrides);
  }
  std::string ScenePath() const { return (dir_ / "scene.toml").string(); }
  std::string CarPath() const { return (dir_ / "car.toml").string(); }
  fs::path dir_;
};

TEST_F(ScenarioLoaderFileTest, ValidSceneGivesSiAndDefaults) {
  const Scenario s = LoadScenario(Scene());
  EXPECT_NEAR(s.impact.approach_speed_mps, 5.3 / 3.6, kRounding);
  EXPECT_NEAR(s.contact.law.stiffness_N_per_m, 19263.95187711, 1e-6);
  EXPECT_DOUBLE_EQ(s.contact.mu_slide, 0.5);
  EXPECT_DOUBLE_EQ(s.tires.mu, 0.6);
  EXPECT_DOUBLE_EQ(s.impact.target_speed_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.solver.filter_hz, 40.0);
  EXPECT_EQ(s.bullet.name, "box car");
  EXPECT_EQ(s.bullet.source_file, CarPath());
  EXPECT_FALSE(s.measured.patch_width_m.has_value());
}

TEST_F(ScenarioLoaderFileTest, AlternativeUnitsAndLaws) {
  Vehicle("cg_to_front_axle_m = 1.1", "front_weight_fraction = 0.6");
  const Scenario s = LoadScenario(
      Scene("stiffness_lbf_per_in = 110.0",
            "stiffness_N_per_m = 20000\nquadratic_lbf_per_in2 = 15\nmu_slide = 0.4"),
      {"contact.law=quadratic", "solver.max_step_ms=5", "impact.approach_speed_mph=3"});
  EXPECT_NEAR(s.bullet.cg_to_front_axle_m, 2.7 * 0.4, kRounding);  // a = L*(1-f)
  EXPECT_EQ(s.contact.law.kind, ForceLawSpec::Kind::kQuadratic);
  EXPECT_DOUBLE_EQ(s.contact.law.stiffness_N_per_m, 20000.0);
  EXPECT_NEAR(s.contact.law.quadratic_N_per_m2, 15.0 * units::kLbfPerIn2_N_per_m2, 1e-6);
  EXPECT_DOUBLE_EQ(s.contact.mu_slide, 0.4);
  EXPECT_NEAR(s.solver.max_step_s, 0.005, kRounding);
  EXPECT_NEAR(s.impact.approach_speed_mps, 3 * 0.44704, kRounding);
}

TEST_F(ScenarioLoaderFileTest, TabulatedLaw) {
  const Scenario s = LoadScenario(Scene(
      "law = \"linear\"",
      "law = \"tabulated\"\ntable_deflection_in = [0, 1, 2]\ntable_force_lbf = [0, 19.3, 68.6]"));
  ASSERT_EQ(s.contact.law.table_m_N.size(), 3u);
  EXPECT_NEAR(s.contact.law.table_m_N[2].first, 0.0508, kRounding);
  EXPECT_NEAR(s.contact.law.table_m_N[2].second, 68.6 * units::kPoundForce_N, 1e-9);
  ExpectError(Scene("law = \"linear\"",
                    "law = \"tabulated\"\ntable_deflection_m = [0, 0.02, 0.01]\n"
                    "table_force_N = [0, 1, 2]"),
              {"contact.table_deflection_m", "strictly increasing"});
  ExpectError(Scene("law = \"linear\"",
                    "law = \"tabulated\"\ntable_deflection_m = [0, 0.02]\n"
                    "table_force_N = [0, 1, 2]"),
              {"contact.table_force_N", "as many forces as deflections"});
}

TEST_F(ScenarioLoaderFileTest, ReservedSectionsAreIgnored) {
  // Whatever names scene_schema.cpp still reserves: any content is accepted and ignored.
  std::string reserved;
  for (std::string_view name : ReservedSections()) {
    reserved += "[" + std::string(name) + "]\nanything_at_all = 1\nother = \"x\"\n";
  }
  const Scenario s = LoadScenario(Scene("[measured]", reserved + "[measured]"));
  EXPECT_EQ(s.id, "T1");
}

TEST_F(ScenarioLoaderFileTest, Overrides) {
  Scene();
  // A unit-suffixed override replaces the quantity whatever unit the file used.
  Scenario s = LoadScenario(ScenePath(), {"contact.stiffness_N_per_m=25000"});
  EXPECT_DOUBLE_EQ(s.contact.law.stiffness_N_per_m, 25000.0);
  s = LoadScenario(ScenePath(), {"contact.stiffness_lbf_per_in=145"});
  EXPECT_NEAR(s.contact.law.stiffness_N_per_m, 145.0 * units::kLbfPerIn_N_per_m, 1e-6);
  // Vehicle values: the scene override wins over the vehicle file, in any unit.
  s = LoadScenario(ScenePath(), {"bullet.mass_kg=1600", "target.mass_lb=3000"});
  EXPECT_DOUBLE_EQ(s.bullet.mass_kg, 1600.0);
  EXPECT_NEAR(s.target.mass_kg, 3000 * units::kPound_kg, kRounding);
  // Bare and quoted strings, arrays, the last override winning.
  s = LoadScenario(ScenePath(), {"impact.struck_side=right", "impact.bullet_corner=\"rear\"",
                                 "bullet.corner_offset_m=[0.2, 0.1]", "tires.mu=0.3",
                                 "tires.mu=0.0", "title=changed", "solver.max_steps=1000"});
  EXPECT_EQ(s.impact.struck_side, StruckSide::kRight);
  EXPECT_EQ(s.impact.bullet_corner, StrikingEnd::kRear);
  EXPECT_DOUBLE_EQ(s.bullet_corner_offset_m[1], 0.1);
  EXPECT_DOUBLE_EQ(s.tires.mu, 0.0);
  EXPECT_EQ(s.title, "changed");
  EXPECT_EQ(s.solver.max_steps, 1000);
  // Front weight fraction replaces the vehicle file's CG position.
  s = LoadScenario(ScenePath(), {"bullet.front_weight_fraction=0.5"});
  EXPECT_NEAR(s.bullet.cg_to_front_axle_m, 1.35, kRounding);
}

TEST_F(ScenarioLoaderFileTest, BadOverrides) {
  Scene();
  ExpectError(ScenePath(), {"--set: contact.stiffnes_lbf_per_in", "unknown key"},
              {"contact.stiffnes_lbf_per_in=1"});
  ExpectError(ScenePath(), {"--set: nosuch.key", "unknown section"}, {"nosuch.key=1"});
  ExpectError(ScenePath(), {"--set", "path=value"}, {"contact.stiffness_lbf_per_in"});
  ExpectError(ScenePath(), {"--set: contact.stiffness_lbf_per_ft", "lbf_per_in"},
              {"contact.stiffness_lbf_per_ft=3"});
  ExpectError(ScenePath(),
              {"--set: contact.stiffness_lbf_per_in: got -3",
               "expected a stiffness in [0.571015, 57101.5] lbf_per_in"},
              {"contact.stiffness_lbf_per_in=-3"});
  ExpectError(ScenePath(), {"--set: bullet.mass_kg: got 0", "a mass in [100, 40000] kg"},
              {"bullet.mass_kg=0"});
}

// Every bad-input case of the loader's contract; each names file, key, value and expectation.
TEST_F(ScenarioLoaderFileTest, UnknownKey) {
  ExpectError(Scene("law = \"linear\"", "law = \"linear\"\nspring_rate = 3"),
              {ScenePath() + ": contact.spring_rate: got an unknown key", "stiffness_<unit>"});
  Vehicle("name = \"box car\"", "name = \"box car\"\ncolour = \"red\"");
  ExpectError(Scene(), {CarPath() + ": colour", "unknown key"});
}

TEST_F(ScenarioLoaderFileTest, MissingRequiredKey) {
  ExpectError(Scene("approach_speed_kph = 5.3", ""),
              {ScenePath() + ": impact.approach_speed_<unit>", "required speed", "kph"});
  ExpectError(Scene("id = \"T1\"", ""), {ScenePath() + ": id", "required string"});
  ExpectError(Scene("stiffness_lbf_per_in = 110.0", ""),
              {ScenePath() + ": contact.stiffness_<unit>", "law \"linear\""});
  Vehicle("mass_kg = 1500.0\n", "");
  ExpectError(Scene(), {CarPath() + ": mass_<unit>", "required mass"});
}

TEST_F(ScenarioLoaderFileTest, TwoUnitsForOneQuantity) {
  ExpectError(Scene("stiffness_lbf_per_in = 110.0",
                    "stiffness_N_per_m = 19000\nstiffness_lbf_per_in = 110.0"),
              {"contact.stiffness_lbf_per_in", "contact.stiffness_N_per_m is also given"});
  Vehicle("cg_to_front_axle_m = 1.1", "cg_to_front_axle_m = 1.1\nfront_weight_fraction = 0.6");
  ExpectError(Scene(), {CarPath() + ": front_weight_fraction", "cg_to_front_axle_m"});
}

TEST_F(ScenarioLoaderFileTest, UnitThatDoesNotExist) {
  ExpectError(Scene("stiffness_lbf_per_in", "stiffness_lbf_per_ft"),
              {ScenePath() + ": contact.stiffness_lbf_per_ft", "unit 'lbf_per_ft'",
               "N_per_m, kN_per_m, lbf_per_in"});
}

TEST_F(ScenarioLoaderFileTest, WrongType) {
  ExpectError(Scene("approach_speed_kph = 5.3", "approach_speed_kph = \"fast\""),
              {"impact.approach_speed_kph: got \"fast\" (string)", "a number"});
  ExpectError(Scene("struck_side = \"left\"", "struck_side = \"top\""),
              {"impact.struck_side: got \"top\"", "left|right"});
  ExpectError(Scene("struck_side = \"left\"", "struck_side = 1"),
              {"impact.struck_side: got 1 (integer)"});
  ExpectError(Scene(), {"bullet.corner_offset_m", "array of 2 numbers"},
              {"bullet.corner_offset_m=[1, 2, 3]"});
}

TEST_F(ScenarioLoaderFileTest, NonPositiveMassInertiaLengths) {
  Vehicle("mass_kg = 1500.0", "mass_kg = 0");
  ExpectError(Scene(), {CarPath() + ": mass_kg: got 0", "a mass in [100, 40000] kg"});
  Vehicle("yaw_inertia_kgm2 = 2500.0", "yaw_inertia_kgm2 = -5");
  ExpectError(Scene(), {CarPath() + ": yaw_inertia_kgm2: got -5", "an inertia in [1, 1e+07] kgm2"});
  Vehicle("width_m = 1.8", "width_m = -1.8");
  ExpectError(Scene(), {CarPath() + ": width_m: got -1.8", "a length in [1, 2.6] m"});
  Vehicle("length_m = 4.8", "length_m = 0.0");
  ExpectError(Scene(), {CarPath() + ": length_m: got 0", "a length in [1.5, 20] m"});
}

TEST_F(ScenarioLoaderFileTest, FrictionOutOfRange) {
  ExpectError(Scene("[measured]", "[tires]\nmu = 2.5\n[measured]"),
              {ScenePath() + ": tires.mu: got 2.5", "in [0, 2]"});
  ExpectError(Scene("law = \"linear\"", "law = \"linear\"\nmu_slide = -0.1"),
              {ScenePath() + ": contact.mu_slide: got -0.1", "in [0, 2]"});
}

TEST_F(ScenarioLoaderFileTest, NonFiniteValues) {
  ExpectError(Scene("stiffness_lbf_per_in = 110.0", "stiffness_lbf_per_in = nan"),
              {"contact.stiffness_lbf_per_in: got nan", "a finite number"});
  ExpectError(Scene("contact_point_x_m = 0.0", "contact_point_x_m = -inf"),
              {"impact.contact_point_x_m: got -inf", "a finite number"});
}

TEST_F(ScenarioLoaderFileTest, CgOutsideWheelbase) {
  Vehicle("cg_to_front_axle_m = 1.1", "cg_to_front_axle_m = 2.9");
  ExpectError(Scene(), {CarPath() + ": cg_to_front_axle_m: got 2.9", "inside the wheelbase"});
}

TEST_F(ScenarioLoaderFileTest, NegativeRearOverhang) {
  Vehicle("front_overhang_m = 1.0", "front_overhang_m = 2.5");
  ExpectError(Scene(),
              {CarPath() + ": front_overhang_m: got 2.5", "rear overhang would be negative"});
}

TEST_F(ScenarioLoaderFileTest, ApproachAngleOutsideOpenInterval) {
  for (const char* angle : {"0.0", "180", "190", "-15"}) {
    ExpectError(Scene("approach_angle_deg = 15.0", std::string("approach_angle_deg = ") + angle),
                {"impact.approach_angle_deg: got", "an angle in (0, 180) deg"});
  }
  ExpectError(Scene("approach_angle_deg = 15.0", "approach_angle_rad = 4"),
              {"impact.approach_angle_rad: got 4", "(0, 3.14159) rad"});
}

TEST_F(ScenarioLoaderFileTest, NonPositiveApproachSpeed) {
  ExpectError(Scene("approach_speed_kph = 5.3", "approach_speed_kph = 0"),
              {"impact.approach_speed_kph: got 0", "a speed in (0, 250) kph"});
  ExpectError(Scene("approach_speed_kph = 5.3", "approach_speed_mps = -1.5"),
              {"impact.approach_speed_mps: got -1.5", "a speed in (0, 69.4444) mps"});
}

TEST_F(ScenarioLoaderFileTest, MissingVehicleFile) {
  ExpectError(Scene("[target]\nvehicle = \"car.toml\"", "[target]\nvehicle = \"nope.toml\""),
              {ScenePath() + ": target.vehicle: got \"nope.toml\"", "an existing vehicle file",
               "nope.toml not found"});
  ExpectError((dir_ / "missing_scene.toml").string(), {"missing_scene.toml", "not found"});
}

TEST_F(ScenarioLoaderFileTest, TomlSyntaxErrorGivesLine) {
  ExpectError(Scene("approach_speed_kph = 5.3", "approach_speed_kph = = 5.3"),
              {ScenePath() + ":11:", "TOML syntax error"});
  Vehicle("cg_height_m = 0.5", "cg_height_m = 0.5 0.5");
  ExpectError(Scene(), {CarPath() + ":12:", "TOML syntax error"});
}

TEST_F(ScenarioLoaderFileTest, UnknownSection) {
  ExpectError(Scene("[measured]", "[tyres]\nmu = 0.6\n[measured]"),
              {ScenePath() + ": [tyres]", "unknown section", "tires"});
}

TEST_F(ScenarioLoaderFileTest, VehicleLoadsAlone) {
  const VehicleParams v = LoadVehicle(CarPath());
  EXPECT_DOUBLE_EQ(v.RearOverhang_m(), 4.8 - 2.7 - 1.0);
  EXPECT_DOUBLE_EQ(v.pitch_inertia_kgm2, 2400.0);
}

}  // namespace
}  // namespace sideswipe::core
