// Verifies that the files the tool writes always load back, whatever text the user gives:
// `vehicle new --name/--source` with quotes, backslashes, a newline and a would-be section header
// round-trip through the loader with exactly that name, and add no key; `case new` with such a
// vehicle writes a case whose title holds both names as given; `case new --id` refuses an id that
// is a path (exit 2 naming --id, nothing written) and takes a name with dots and dashes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/scenario_loader.h"
#include "tests/cli/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;
using sideswipe::testing::kSourceDir;

/// `text` as one word for /bin/sh (single quotes; a quote inside closes, escapes and reopens).
std::string ShellWord(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// A name that would break a file written without escaping: quotes, a backslash, a newline, a
/// section header and a key.
const std::string kEvilName =
    "Bob's \"car\" \\ tab\there\"]\n[contact]\nstiffness_lbf_per_in = 1\n# end";

class GeneratedTomlTest : public sideswipe::testing::CliTest {
 protected:
  static std::string Data(const std::string& rel) { return ShellWord((kSourceDir / rel).string()); }
  int VehicleNew(const std::string& name, const std::string& source, const fs::path& out) {
    return Run(
        "vehicle new --mass-kg 1400 --length-m 4.6 --width-m 1.8 --wheelbase-m 2.7"
        " --name " +
        ShellWord(name) + " --source " + ShellWord(source) + " --rules " +
        Data("data/vehicles/estimation_rules.toml") + " --out " + ShellWord(out.string()));
  }
  int CaseNew(const std::string& bullet, const std::string& id, const fs::path& out) {
    return Run("case new --bullet " + ShellWord(bullet) + " --target " +
               Data("data/vehicles/toyota_rav4_2017.toml") + " --data " + Data("data") + " --id " +
               ShellWord(id) + " --out " + ShellWord(out.string()));
  }
};

TEST_F(GeneratedTomlTest, VehicleNewNameRoundTripsThroughTheLoader) {
  const fs::path out = dir_ / "car.toml";
  ASSERT_EQ(VehicleNew(kEvilName, "brochure \"2024\"\n[x]\ny = 2", out), 0) << err_;
  const sideswipe::core::VehicleParams v = sideswipe::core::LoadVehicle(out.string());
  EXPECT_EQ(v.name, kEvilName);
  // The name added no key: the file has the generated values only.
  EXPECT_DOUBLE_EQ(v.mass_kg, 1400.0);
  const std::string text = Read(out);
  EXPECT_EQ(text.find("\n[contact]"), std::string::npos) << text;
  EXPECT_EQ(text.find("\n[x]"), std::string::npos) << text;
}

TEST_F(GeneratedTomlTest, VehicleNewRefusesANameThatIsNotUtf8) {
  const fs::path out = dir_ / "car.toml";
  EXPECT_EQ(VehicleNew("car \xff\xfe", "spec", out), 2);
  EXPECT_NE(err_.find("--name"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(GeneratedTomlTest, CaseNewWithSuchAVehicleLoadsWithBothNames) {
  const fs::path car = dir_ / "car.toml";
  ASSERT_EQ(VehicleNew(kEvilName, "spec", car), 0) << err_;
  const fs::path out = dir_ / "case.toml";
  ASSERT_EQ(CaseNew(car.string(), "case-1.v2_a", out), 0) << err_;
  const sideswipe::core::Scenario s = sideswipe::core::LoadScenario(out.string());
  EXPECT_EQ(s.id, "case-1.v2_a");
  EXPECT_EQ(s.bullet.name, kEvilName);
  EXPECT_EQ(s.title, kEvilName + " sideswipes 2017 Toyota RAV4 LE FWD");
  // The name's "stiffness_lbf_per_in = 1" set nothing: the template's 125 lbf/in stands.
  EXPECT_NEAR(s.contact.law.stiffness_N_per_m, 125.0 * 175.126835, 1.0);
}

TEST_F(GeneratedTomlTest, CaseNewRefusesAnIdThatIsAPath) {
  for (const std::string id : {"../x", "/abs", "a/b", "..", ".", "", "a b", "x\ny = 1"}) {
    SCOPED_TRACE(id);
    const fs::path out = dir_ / "case.toml";
    EXPECT_EQ(CaseNew((kSourceDir / "data/vehicles/honda_civic_sedan_2017.toml").string(), id, out),
              2);
    EXPECT_NE(err_.find("--id"), std::string::npos) << err_;
    EXPECT_NE(err_.find("not a path"), std::string::npos) << err_;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
