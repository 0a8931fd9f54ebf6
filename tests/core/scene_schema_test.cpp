// Verifies the key table of the scene format (core/scene_schema.h) as a whole, row by row: every
// dimensioned key is found under each unit its quantity kind accepts (so no base name of the table
// swallows another's key through the longest-prefix rule), its SI unit converts with factor 1, and
// every other number key is dimensionless and found by its bare name; a key the table does not
// hold, or a known base with a unit its kind lacks, is not matched, and the loader rejects it with
// the section and key in the message; a `--set` in another unit than the file's replaces the
// file's value, converted once to SI; range messages are in the unit the user wrote.
#include "core/scene_schema.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/units.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::core {
namespace {

using sideswipe::testing::LoadTest;

/// Sections a row of `spec` is matched from: its own, and for vehicle keys the two per-test
/// override sections.
std::vector<std::string_view> SectionsOf(const KeySpec& spec) {
  if (spec.section == "vehicle") return {"vehicle", "bullet", "target"};
  return {spec.section};
}

std::string Name(const KeySpec& spec) {
  return std::string(spec.section) + "." + std::string(spec.base);
}

TEST(SceneSchema, EveryDimensionedKeyIsFoundUnderEachOfItsUnits) {
  int dimensioned = 0;
  for (const KeySpec& spec : SceneSchema()) {
    if (spec.kind == units::QuantityKind::kDimensionless) continue;
    ++dimensioned;
    const std::span<const units::Unit> accepted = units::UnitsOf(spec.kind);
    ASSERT_FALSE(accepted.empty()) << Name(spec);
    // The first unit is SI: a key written in it is taken as it stands.
    EXPECT_EQ(accepted.front().suffix, units::SiSuffix(spec.kind)) << Name(spec);
    EXPECT_EQ(accepted.front().to_si, 1.0) << Name(spec);
    EXPECT_FALSE(accepted.front().suffix.empty()) << Name(spec) << " has a kind but no unit";
    for (const units::Unit& unit : accepted) {
      const std::string key = std::string(spec.base) + "_" + std::string(unit.suffix);
      for (std::string_view section : SectionsOf(spec)) {
        const KeyMatch match = MatchKey(section, key);
        EXPECT_EQ(match.spec, &spec) << section << "." << key << " matched another row";
        EXPECT_EQ(match.suffix, unit.suffix) << section << "." << key;
        EXPECT_FALSE(match.unknown_unit) << section << "." << key;
      }
    }
  }
  EXPECT_GT(dimensioned, 40);  // the table holds about fifty dimensioned keys
}

TEST(SceneSchema, EveryOtherKeyIsFoundByItsBareName) {
  for (const KeySpec& spec : SceneSchema()) {
    if (spec.kind != units::QuantityKind::kDimensionless) continue;
    for (std::string_view section : SectionsOf(spec)) {
      const KeyMatch match = MatchKey(section, spec.base);
      EXPECT_EQ(match.spec, &spec) << section << "." << spec.base;
      EXPECT_TRUE(match.suffix.empty()) << section << "." << spec.base;
    }
    // A unit glued to a dimensionless key is not that key.
    EXPECT_NE(MatchKey(spec.section, std::string(spec.base) + "_m").spec, &spec) << Name(spec);
  }
}

TEST(SceneSchema, EverySectionListsItsKeysWithTheirUnitPlaceholder) {
  for (std::string_view section : SceneSections()) {
    const std::string list = KeyList(section);
    EXPECT_FALSE(list.empty()) << section;
    for (const KeySpec& spec : SceneSchema()) {
      if (spec.section != section) continue;
      const std::string shown = std::string(spec.base) +
                                (spec.kind == units::QuantityKind::kDimensionless ? "" : "_<unit>");
      EXPECT_NE(list.find(shown), std::string::npos) << section << ": " << shown << " in " << list;
    }
  }
}

TEST(SceneSchema, UnknownKeysAndUnitsAreNotMatched) {
  EXPECT_EQ(MatchKey("contact", "spring_rate_N_per_m").spec, nullptr);
  EXPECT_EQ(MatchKey("contact", "stifness_lbf_per_in").spec, nullptr);
  EXPECT_EQ(MatchKey("impact", "approach_angle").spec, nullptr);  // a unit is required
  EXPECT_EQ(MatchKey("", "mass_kg").spec, nullptr);  // vehicle keys only in their sections
  const KeyMatch furlongs = MatchKey("contact", "stiffness_lbf_per_furlong");
  ASSERT_NE(furlongs.spec, nullptr);
  EXPECT_EQ(furlongs.spec->base, "stiffness");
  EXPECT_TRUE(furlongs.unknown_unit);
  EXPECT_EQ(furlongs.suffix, "lbf_per_furlong");
}

/// Loads O3 with `set`, expecting an InputError that contains every one of `parts`.
void ExpectRejected(const std::string& set, const std::vector<std::string>& parts) {
  try {
    LoadTest("O3", {set});
    ADD_FAILURE() << set << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << set << ": " << message;
    }
  }
}

TEST(SceneSchema, TheLoaderRejectsAnUnknownKeyOfEverySectionNamingIt) {
  for (std::string_view section : SceneSections()) {
    const std::string key = std::string(section) + ".no_such_key_m";
    ExpectRejected(key + "=1", {key, "unknown key"});
  }
  ExpectRejected("impact.approach_speed_furlongs=1", {"impact.approach_speed_furlongs", "kph"});
}

TEST(SceneSchema, AnOverrideInAnotherUnitReplacesTheFilesValue) {
  const Scenario file = LoadTest("O3");
  // O3 writes each of these in another unit than the override's (kph, deg, lbf/in, cm, ms, kg,
  // lbf/in^2); the override replaces the quantity, whatever unit the file used.
  const Scenario speed = LoadTest("O3", {"impact.approach_speed_mps=2"});
  EXPECT_DOUBLE_EQ(speed.impact.approach_speed_mps, 2.0);
  const Scenario angle = LoadTest("O3", {"impact.approach_angle_rad=0.3"});
  EXPECT_DOUBLE_EQ(angle.impact.approach_angle_rad, 0.3);
  const Scenario stiffness = LoadTest("O3", {"contact.stiffness_kN_per_m=20"});
  EXPECT_DOUBLE_EQ(stiffness.contact.law.stiffness_N_per_m, 20000.0);
  const Scenario damage = LoadTest("O3", {"measured.damage_length_in=30"});
  EXPECT_NEAR(*damage.measured.damage_length_m, 30 * units::kInch_m, 1e-12);
  const Scenario duration = LoadTest("O3", {"measured.duration_s=0.5"});
  EXPECT_DOUBLE_EQ(*duration.measured.duration_s, 0.5);
  const Scenario mass = LoadTest("O3", {"target.mass_lb=3000"});  // vehicle file: mass_kg
  EXPECT_NEAR(mass.target.mass_kg, 3000 * units::kPound_kg, 1e-9);
  EXPECT_DOUBLE_EQ(mass.bullet.mass_kg, file.bullet.mass_kg);
  const Scenario kv = LoadTest("O3", {"smac.target_kv_N_per_m2=700000"});
  EXPECT_DOUBLE_EQ(kv.smac.target_kv_N_per_m2, 700000.0);
  // Nothing else moved.
  EXPECT_DOUBLE_EQ(speed.impact.approach_angle_rad, file.impact.approach_angle_rad);
  EXPECT_DOUBLE_EQ(angle.impact.approach_speed_mps, file.impact.approach_speed_mps);
}

TEST(SceneSchema, RangeMessagesUseTheUnitTheUserWrote) {
  const KeyMatch angle = MatchKey("impact", "approach_angle_deg");
  ASSERT_NE(angle.spec, nullptr);
  EXPECT_EQ(ExpectedRange(*angle.spec, "deg"), "an angle in (0, 180) deg");
  EXPECT_EQ(ExpectedRange(*angle.spec, "rad"), "an angle in (0, 3.14159) rad");
  ExpectRejected("impact.approach_angle_deg=190", {"impact.approach_angle_deg", "190", "180) deg"});
  const KeyMatch spacing = MatchKey("smac", "ray_spacing_deg");
  ASSERT_NE(spacing.spec, nullptr);
  EXPECT_EQ(ExpectedRange(*spacing.spec, "deg"), "an angle in [1, 5] deg");
}

}  // namespace
}  // namespace sideswipe::core
