// Verifies the input bounds (docs/input-bounds.md): every numeric key of the scene schema, of
// [evidence] and of [uncertainty] has a finite range, finite in each of its units too; every
// shipped file under data/ loads within them; and absurd finite values, including those whose
// unit conversion overflows to infinity (1e307 lbf/in), are InputErrors naming the file or --set,
// the key, the value and the range in the user's unit, never a run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/estimation_rules.h"
#include "core/evidence_section.h"
#include "core/paper_reference.h"
#include "core/scenario_loader.h"
#include "core/scene_schema.h"
#include "core/section_keys.h"
#include "core/uncertainty_section.h"
#include "core/units.h"
#include "tests/core/expect_load_error.h"
#include "tests/scratch_folder.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::core {
namespace {

namespace fs = std::filesystem;
using sideswipe::testing::ExpectLoadError;

const fs::path kSource = SIDESWIPE_SOURCE_DIR;

std::string Name(const KeySpec& spec) {
  return std::string(spec.section) + "." + std::string(spec.base);
}

/// Every table of numeric keys the loader reads.
std::vector<std::span<const KeySpec>> Tables() {
  return {SceneSchema(), EvidenceKeys(), UncertaintyKeys()};
}

TEST(InputBounds, EveryNumericKeyHasAFiniteRange) {
  int numeric = 0;
  for (std::span<const KeySpec> table : Tables()) {
    for (const KeySpec& spec : table) {
      if (!IsNumeric(spec)) continue;
      ++numeric;
      EXPECT_TRUE(std::isfinite(spec.lo)) << Name(spec) << " has no lower bound";
      EXPECT_TRUE(std::isfinite(spec.hi)) << Name(spec) << " has no upper bound";
      EXPECT_LT(spec.lo, spec.hi) << Name(spec);
      // Finite in every unit the key may be written in, so the messages show numbers.
      for (const units::Unit& unit : units::UnitsOf(spec.kind)) {
        EXPECT_TRUE(std::isfinite(units::FromSi(spec.hi, spec.kind, unit.suffix)))
            << Name(spec) << " in " << unit.suffix;
      }
    }
  }
  EXPECT_GT(numeric, 90);  // about 75 schema keys, 14 evidence keys, 4 uncertainty numbers
}

// The evidence items share their bounds with the [measured] key of the same quantity.
TEST(InputBounds, EvidenceBoundsAreThoseOfTheMeasuredKeys) {
  for (const KeySpec& item : EvidenceKeys()) {
    for (const KeySpec& measured : SceneSchema()) {
      if (measured.section != "measured" || measured.base != item.base) continue;
      EXPECT_EQ(item.hi, measured.hi) << item.base;
      EXPECT_EQ(item.lo, measured.lo) << item.base;
    }
  }
}

TEST(InputBounds, EveryShippedFileLoads) {
  int files = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(kSource / "data")) {
    if (entry.path().extension() != ".toml") continue;
    const std::string path = entry.path().string();
    const std::string folder = entry.path().parent_path().filename().string();
    SCOPED_TRACE(path);
    ++files;
    if (entry.path().filename() == "estimation_rules.toml") {
      EXPECT_NO_THROW(LoadEstimationRules(path));
    } else if (entry.path().filename() == "paper_results.toml") {
      EXPECT_TRUE(LoadPaperReference(path).has_value());
    } else if (folder == "vehicles") {
      EXPECT_NO_THROW(LoadVehicle(path));
    } else if (folder == "uncertainty") {
      EXPECT_NO_THROW(LoadUncertainty(path));  // the defaults file is a section of its own
    } else if (folder == "smac") {
      // A [smac] defaults file: every shipped scene with [smac] loads it (below).
      continue;
    } else {
      EXPECT_NO_THROW(LoadScenario(path));
    }
  }
  EXPECT_GE(files, 20);
}

/// Loads O3 with one override and expects an InputError naming it.
void ExpectRefused(const std::string& set, const std::vector<std::string>& more = {}) {
  std::vector<std::string> parts = {"--set: " + set.substr(0, set.find('='))};
  parts.insert(parts.end(), more.begin(), more.end());
  ExpectLoadError((kSource / "data/tests/O3.toml").string(), parts, {set});
}

// Each number key of the schema with a value far beyond its range, both signs, in its SI unit.
TEST(InputBounds, AnAbsurdValueOfEveryKeyIsRefusedNamingIt) {
  for (const KeySpec& spec : SceneSchema()) {
    if (!IsNumeric(spec)) continue;
    const std::string section = spec.section == "vehicle"  ? "bullet"
                                : spec.section == "driver" ? "target.driver"
                                                           : std::string(spec.section);
    std::string key = section + "." + std::string(spec.base);
    if (spec.kind != units::QuantityKind::kDimensionless) {
      key += "_" + std::string(units::SiSuffix(spec.kind));
    }
    for (const char* value : {"1e300", "-1e300"}) {
      SCOPED_TRACE(key + "=" + value);
      const std::string text = spec.type == ValueType::kNumberArray
                                   ? "[" + std::string(value) + ", 0]"
                                   : std::string(value);
      ExpectRefused(key + "=" + text);
    }
    if (spec.lo > 0.0 && spec.type == ValueType::kNumber) {
      SCOPED_TRACE(key + "=1e-300");
      ExpectRefused(key + "=1e-300");
    }
  }
}

TEST(InputBounds, ConversionOverflowIsRefusedInTheUsersUnit) {
  // 1e307 lbf/in is 1.75e309 N/m: infinite in SI.
  ExpectRefused("contact.stiffness_lbf_per_in=1e307",
                {"got 1e+307", "a stiffness in [0.571015, 57101.5] lbf_per_in"});
  ExpectRefused("measured.peak_ax_g=1e308", {"got 1e+308", "an acceleration in [-100, 100] g"});
  ExpectRefused("contact.damping_lbf_s_per_in=1e307", {"got 1e+307", "lbf_s_per_in"});
  ExpectRefused("effects.contact_damping_N_s_per_m=1e307", {"a damping in [0, 1e+06] N_s_per_m"});
}

TEST(InputBounds, TheIssuesExamplesAreRefusedNamingTheKey) {
  ExpectRefused("solver.rel_tolerance=1e-300", {"a number in [1e-15, 0.01]"});
  ExpectRefused("solver.abs_tolerance=1e-300", {"a number in [1e-15, 0.01]"});
  ExpectRefused("bullet.corner_offset_m=[1e300, 0]", {"every element", "[-2.6, 2.6] m"});
  ExpectRefused("suspension.ride_frequency_hz=1e300", {"a frequency in [0.01, 10000] hz"});
  ExpectRefused("scene3d.stick_frequency_hz=1e300");
  ExpectRefused("solver.filter_hz=1e300");
  ExpectRefused("contact.stiffness_N_per_m=1e308", {"[100, 1e+07] N_per_m"});
  ExpectRefused("target.driver.drive_force_N_table=[[0, 1e300]]");
  ExpectRefused("target.driver.brake_g_table=[[1e300, 0.1]]", {"each time a number in [-60, 600] s"});
}

class InputBoundsFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = sideswipe::testing::FreshScratchFolder("bounds"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) const {
    const fs::path path = dir_ / "scene.toml";
    std::ofstream(path) << text;
    return path.string();
  }
  /// The message of the InputError `load` throws (fails the test when none).
  template <typename Load>
  std::string ErrorOf(Load load) const {
    try {
      load();
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
  }
  fs::path dir_;
};

TEST_F(InputBoundsFileTest, EvidenceValuesAndSpreadsAreBounded) {
  for (const auto& [line, needle] : std::vector<std::pair<std::string, std::string>>{
           {"target_delta_v_kph = { value = 4.0, sd = 1e308 }", "an sd in (0, 250] kph"},
           {"damage_length_m = { value = 1.0, half_range = 1e300 }", "a half_range in (0, 20] m"},
           {"target_peak_ax_g = { value = 1e308, sd = 0.1 }", "an acceleration in [0, 100] g"},
           {"target_rest_x_m = { value = -1e300, sd = 0.1 }", "[-10000, 10000] m"},
           {"approach_speed_prior_kph = [1.0, 1e300]", "each speed in [0, 250] kph"},
       }) {
    const std::string path = Write("[evidence]\n" + line + "\n");
    const std::string e = ErrorOf([&] { LoadEvidence(path); });
    const std::string key = line.substr(0, line.find(' '));
    EXPECT_NE(e.find(path + ": evidence." + key), std::string::npos) << e;
    EXPECT_NE(e.find(needle), std::string::npos) << line << ": " << e;
  }
}

TEST_F(InputBoundsFileTest, UncertaintySpreadsAreBoundedByTheKeysRange) {
  for (const auto& [line, needle] : std::vector<std::pair<std::string, std::string>>{
           {"\"tires.mu\" = { plus_minus = 1e308 }", "h in [0, 2]"},
           {"\"contact.stiffness_lbf_per_in\" = { distribution = \"normal\", sd = 1e308, "
            "plus_minus = 10.0 }",
            "in (0, 57100.9] lbf_per_in"},
           {"\"impact.approach_angle_deg\" = [10.0, 1e300]", "each angle in (0, 180) deg"},
           {"\"bullet.mass_kg\" = { plus_minus_percent = 1e300 }", "0 <= p < 100"},
       }) {
    const std::string path = Write("[uncertainty]\n" + line + "\n");
    const std::string e = ErrorOf([&] { LoadUncertainty(path); });
    EXPECT_NE(e.find(path + ": uncertainty.\""), std::string::npos) << e;
    EXPECT_NE(e.find(needle), std::string::npos) << line << ": " << e;
  }
}

}  // namespace
}  // namespace sideswipe::core
