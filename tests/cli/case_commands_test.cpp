// End-to-end checks of `case`, `case new` and `vehicle new` (docs/case.md): `vehicle new` writes a
// loadable file whose yaw inertia is the stated rule m*a*b and whose every value not given is
// marked `estimate`; `case new` writes a template that loads as written; a vehicle file missing a
// key, a bad distribution or correlation in [uncertainty] and a bad [braking_question] exit 2
// naming the file, the key, the value and what was expected, before any run; damage no speed can
// give is an answer (exit 0, the message on the console, in report.html and in results.json), not
// a crash; a bad option writes nothing; a case's report embeds every image as a data: URI, every
// number it shows is in results.json and none shows as a negative zero, and results.json holds the
// interval the console prints; a missing OpenGL module leaves a report that says so.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/scenario_loader.h"
#include "core/value_status.h"
#include "tests/cli/cli_test_fixture.h"
#include "tests/cli/edited_case.h"

namespace {

namespace fs = std::filesystem;
using sideswipe::testing::kSourceDir;

class CaseCommandsTest : public sideswipe::testing::CliTest {
 protected:
  static std::string Data(const std::string& rel) {
    return "'" + (kSourceDir / rel).string() + "'";
  }
  static std::string LightCase() { return Data("data/cases/light_civic_into_rav4.toml"); }
  std::string Rules() const { return " --rules " + Data("data/vehicles/estimation_rules.toml"); }
  static nlohmann::json ReadJson(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
  }
  /// The light case edited (tests/cli/edited_case.h), in the scratch folder.
  fs::path EditedLightCase(const std::vector<std::pair<std::string, std::string>>& replace,
                           const std::string& append = "") {
    return sideswipe::testing::EditedCase(dir_, "light_civic_into_rav4.toml", "light.toml", replace,
                                          append);
  }
  /// Runs `case` on `file` and expects exit 2 with a message holding every one of `parts`, and
  /// no output folder.
  void ExpectBadInput(const fs::path& file, const std::vector<std::string>& parts) {
    const fs::path out = dir_ / "out";
    EXPECT_EQ(Run("case '" + file.string() + "' --no-animation --out '" + out.string() + "'"), 2)
        << err_;
    for (const std::string& part : parts) {
      EXPECT_NE(err_.find(part), std::string::npos) << "missing \"" << part << "\" in " << err_;
    }
    EXPECT_FALSE(fs::exists(out));
  }
};

TEST_F(CaseCommandsTest, VehicleNewEstimatesByTheStatedRules) {
  const fs::path out = dir_ / "car.toml";
  ASSERT_EQ(Run("vehicle new --mass-kg 1400 --length-m 4.6 --width-m 1.8 --wheelbase-m 2.7"
                " --height-m 1.45 --name 'test car'" +
                Rules() + " --out '" + out.string() + "'"),
            0)
      << err_;
  const sideswipe::core::VehicleParams v = sideswipe::core::LoadVehicle(out.string());
  // a = WB * (1 - 0.60) and I_yaw = 1.0 * m * a * b, the rules file's constants; the file rounds
  // a to 1 mm and the inertia to 1 kg m^2, which bounds the differences.
  EXPECT_NEAR(v.cg_to_front_axle_m, 2.7 * 0.40, 0.0005);
  const double a = v.cg_to_front_axle_m, b = v.CgToRearAxle_m();
  EXPECT_NEAR(v.yaw_inertia_kgm2, 1400.0 * a * b, 0.5 + 1400.0 * 2.7 * 0.0005);
  EXPECT_NEAR(v.pitch_inertia_kgm2, 0.95 * v.yaw_inertia_kgm2, 1.0);
  EXPECT_NEAR(v.roll_inertia_kgm2, 0.85 * 1400.0 * (1.8 * 1.8 + 1.45 * 1.45) / 12.0, 0.5);
  for (const auto& value : sideswipe::core::ReadValueStatuses(out.string())) {
    if (value.key == "name") continue;
    const bool given = value.key == "mass_kg" || value.key == "length_m" ||
                       value.key == "width_m" || value.key == "wheelbase_m" ||
                       value.key == "height_m";
    EXPECT_EQ(value.status, given ? "spec" : "estimate") << value.key;
    EXPECT_FALSE(value.note.empty()) << value.key << ": every value names its source or rule";
  }
}

TEST_F(CaseCommandsTest, VehicleNewRefusesAWheelbaseLongerThanTheCar) {
  const fs::path out = dir_ / "car.toml";
  EXPECT_EQ(Run("vehicle new --mass-kg 1400 --length-m 2.5 --width-m 1.8 --wheelbase-m 2.7" +
                Rules() + " --out '" + out.string() + "'"),
            2);
  EXPECT_NE(err_.find("--wheelbase-m"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CaseCommandsTest, CaseNewWritesATemplateThatLoads) {
  const fs::path out = dir_ / "my_case.toml";
  ASSERT_EQ(Run("case new --bullet " + Data("data/vehicles/honda_civic_sedan_2017.toml") +
                " --target " + Data("data/vehicles/toyota_rav4_2017.toml") + " --data " +
                Data("data") + " --id mine --out '" + out.string() + "'"),
            0)
      << err_;
  const sideswipe::core::Scenario s = sideswipe::core::LoadScenario(out.string());
  EXPECT_EQ(s.id, "mine");
  EXPECT_EQ(s.target.name, "2017 Toyota RAV4 LE FWD");
  ASSERT_TRUE(s.measured.damage_length_m.has_value());
  EXPECT_TRUE(s.smac.given);
  EXPECT_FALSE(s.uncertainty.inputs.empty());
}

TEST_F(CaseCommandsTest, VehicleFileMissingAKeyExitsTwoNamingFileAndKey) {
  // The RAV4's file without its yaw inertia, beside a copy of the light case.
  const fs::path vehicles = dir_ / "vehicles", cases = dir_ / "cases";
  fs::create_directories(vehicles);
  fs::create_directories(cases);
  fs::copy(kSourceDir / "data/vehicles/honda_civic_sedan_2017.toml", vehicles);
  {
    std::ifstream in(kSourceDir / "data/vehicles/toyota_rav4_2017.toml");
    std::ofstream out(vehicles / "toyota_rav4_2017.toml");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("yaw_inertia_kgm2", 0) != 0) out << line << "\n";
    }
  }
  fs::copy(kSourceDir / "data/cases/light_civic_into_rav4.toml", cases);
  fs::copy(kSourceDir / "data/smac", dir_ / "smac", fs::copy_options::recursive);
  fs::copy(kSourceDir / "data/uncertainty", dir_ / "uncertainty", fs::copy_options::recursive);
  const fs::path out = dir_ / "out";
  EXPECT_EQ(Run("case '" + (cases / "light_civic_into_rav4.toml").string() + "' --out '" +
                out.string() + "'"),
            2);
  EXPECT_NE(err_.find("toyota_rav4_2017.toml"), std::string::npos) << err_;
  EXPECT_NE(err_.find("yaw_inertia"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CaseCommandsTest, UnreproducibleDamageIsAnAnswerNotACrash) {
  // 9 m of damage: no closing speed up to 60 km/h slides that far along the RAV4, under either
  // braking hypothesis. The case's answer is that sentence (exit 0), as docs/case.md says.
  const fs::path file = EditedLightCase(
      {{"damage_length_m =", "damage_length_m = { value = 9.0, sd = 0.03 }  # measured: test"}});
  const fs::path out = dir_ / "out";
  ASSERT_EQ(
      Run("case '" + file.string() + "' --samples 16 --no-animation --out '" + out.string() + "'"),
      0)
      << err_;
  const std::string message =
      "no closing speed in 0.5-60 km/h reproduces 9.00 m of damage with these inputs";
  EXPECT_NE(out_.find(message), std::string::npos) << out_;
  EXPECT_NE(Read(out / "report.html").find(message), std::string::npos);
  const nlohmann::json j = ReadJson(out / "results.json");
  EXPECT_NE(j["reconstruction"]["no_solution"].get<std::string>().find(message), std::string::npos);
  EXPECT_TRUE(j["reconstruction"]["closing_speed_mps"]["p50"].is_null());
  EXPECT_EQ(j["braking"]["favoured"], -1);
}

TEST_F(CaseCommandsTest, NormalBoundsReversedExitTwo) {
  ExpectBadInput(EditedLightCase({{"\"tires.mu\" =",
                                   "\"tires.mu\" = { distribution = \"normal\", sd = "
                                   "0.05, bounds = [0.9, 0.7] }"}}),
                 {"light.toml", "tires.mu", "0.9", "expected"});
}

TEST_F(CaseCommandsTest, UnknownDistributionExitsTwo) {
  ExpectBadInput(EditedLightCase({{"\"tires.mu\" =",
                                   "\"tires.mu\" = { distribution = \"cauchy\", plus_minus = "
                                   "0.1 }"}}),
                 {"light.toml", "tires.mu", "cauchy", "expected"});
}

TEST_F(CaseCommandsTest, CorrelationOutsideUnitIntervalExitsTwo) {
  ExpectBadInput(EditedLightCase({{"\"tires.mu\" =",
                                   "\"tires.mu\" = { plus_minus = 0.1 }\ncorrelations = "
                                   "[[\"bullet.mass\", \"target.mass\", 1.5]]"}}),
                 {"light.toml", "correlations", "1.5", "expected"});
}

TEST_F(CaseCommandsTest, CorrelationOfAnUnknownInputExitsTwo) {
  ExpectBadInput(EditedLightCase({{"\"tires.mu\" =",
                                   "\"tires.mu\" = { plus_minus = 0.1 }\ncorrelations = "
                                   "[[\"bullet.mass\", \"bullet.colour\", 0.5]]"}}),
                 {"light.toml", "correlations", "bullet.colour", "expected"});
}

TEST_F(CaseCommandsTest, BrakingHypothesisAboveTheTireLimitExitsTwo) {
  ExpectBadInput(EditedLightCase({{"hypotheses =",
                                   "hypotheses = [{ label = \"free\" }, { label = "
                                   "\"hard\", brake_g = 1.2 }]"}}),
                 {"light.toml", "braking_question.hypotheses[1]", "brake_g", "1.2", "expected"});
}

TEST_F(CaseCommandsTest, BrakingQuestionBesideTheDriverSectionExitsTwo) {
  ExpectBadInput(EditedLightCase({}, "\n[target.driver]\nbrakes_locked = true\n"),
                 {"light.toml", "braking_question", "target.driver", "expected"});
}

TEST_F(CaseCommandsTest, BrakingQuestionWithOneHypothesisExitsTwo) {
  ExpectBadInput(EditedLightCase({{"hypotheses =", "hypotheses = [{ label = \"free\" }]"}}),
                 {"light.toml", "braking_question.hypotheses", "1 hypotheses", "at least two"});
}

TEST_F(CaseCommandsTest, BadOptionWritesNothing) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(Run("case " + LightCase() + " --size 10x10 --out '" + out.string() + "'"), 2);
  EXPECT_NE(err_.find("--size"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(Run("case " + LightCase() + " --samples 0 --out '" + out.string() + "'"), 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CaseCommandsTest, ReportIsSelfContainedAndResultsHoldTheInterval) {
  const fs::path out = dir_ / "out";
  // An earlier output of the tool: a marked folder holding a file the new report does not write.
  fs::create_directories(out);
  std::ofstream(out / "stale.txt") << "from an earlier run";
  std::ofstream(out / ".sideswipe-output") << "command case\nversion 0\nfile stale.txt\n";
  // Without the OpenGL module the report still writes and says why there is no animation.
  const std::string env = "SIDESWIPE_GL_MODULE=/nonexistent/libsideswipe_gl.so ";
  const std::string command = "'" + sideswipe::testing::kBinary + "' case " + LightCase() +
                              " --samples 24 --out '" + out.string() + "' >'" +
                              (dir_ / "stdout.txt").string() + "' 2>'" +
                              (dir_ / "stderr.txt").string() + "'";
  ASSERT_EQ(std::system((env + command).c_str()), 0) << Read(dir_ / "stderr.txt");
  const std::string console = Read(dir_ / "stdout.txt");
  EXPECT_FALSE(fs::exists(out / "stale.txt")) << "the folder is replaced whole";
  const std::string html = Read(out / "report.html");
  EXPECT_NE(html.find("No animation: renderer: cannot load the OpenGL module"), std::string::npos);
  // Every image is embedded: no src that is not a data: URI.
  int images = 0;
  for (std::size_t at = html.find("src=\""); at != std::string::npos;
       at = html.find("src=\"", at + 1)) {
    EXPECT_EQ(html.compare(at + 5, 5, "data:"), 0) << html.substr(at, 80);
    ++images;
  }
  EXPECT_GE(images, 3) << "histogram, tornado and time histories";
  // The console's interval is results.json's, rounded to 0.1 km/h.
  const nlohmann::json j = ReadJson(out / "results.json");
  const auto& p = j["reconstruction"]["closing_speed_mps"];
  char expected[64];
  std::snprintf(expected, sizeof expected, "closing speed %.1f to %.1f km/h",
                p["p5"].get<double>() * 3.6, p["p95"].get<double>() * 3.6);
  EXPECT_NE(console.find(expected), std::string::npos) << console << " vs " << expected;
  // The answer's contract: both speeds and the closing speed in km/h, per sample too.
  EXPECT_NEAR(j["answer"]["closing_speed_kph"]["p05"].get<double>(), p["p5"].get<double>() * 3.6,
              1e-9);
  EXPECT_LE(j["answer"]["bullet_speed_kph"]["p05"].get<double>(),
            j["answer"]["bullet_speed_kph"]["p95"].get<double>());
  EXPECT_EQ(j["samples"].size(), 24u);
  EXPECT_EQ(j["failures"], 0);
  EXPECT_EQ(j["reconstruction"]["samples"], 24);
  EXPECT_FALSE(j["animation"]["rendered"].get<bool>());

  // Every number the page shows is marked with the value results.json holds (<data value>), and
  // each of those values is in results.json, exactly (both print 17 significant digits).
  std::set<double> numbers;
  std::function<void(const nlohmann::json&)> collect = [&](const nlohmann::json& node) {
    if (node.is_number()) numbers.insert(node.get<double>());
    if (node.is_structured()) {
      for (const auto& child : node) collect(child);
    }
  };
  collect(j);
  // Plain string scans, not <regex>: GCC 12's regex headers trip -Wmaybe-uninitialized under
  // the ASan preset's -Werror.
  const std::string data_open = "<data value=\"";
  int shown = 0;
  for (std::size_t at = html.find(data_open); at != std::string::npos;
       at = html.find(data_open, at + 1)) {
    const std::size_t begin = at + data_open.size();
    const std::string text = html.substr(begin, html.find('"', begin) - begin);
    const double value = std::stod(text);
    EXPECT_TRUE(numbers.contains(value)) << "shown but not in results.json: " << text;
    // The figure as shown is never a negative zero ("-0.00"): a minus needs a digit 1-9.
    const std::size_t shown_begin = html.find('>', begin) + 1;
    const std::string figure = html.substr(shown_begin, html.find("</data>", begin) - shown_begin);
    if (!figure.empty() && figure.front() == '-') {
      EXPECT_NE(figure.find_first_of("123456789"), std::string::npos)
          << "a negative zero shown for " << text;
    }
    ++shown;
  }
  // The answer, the evidence table, the percentile table, the braking table, the median case
  // and the models' table hold at least this many.
  EXPECT_GE(shown, 40);
  // A table cell that is a bare number (-?[0-9][0-9.]*) is one the reader cannot trace: none
  // may be.
  for (std::size_t at = html.find("<td>"); at != std::string::npos;
       at = html.find("<td>", at + 1)) {
    const std::size_t begin = at + 4;
    const std::size_t end = html.find("</td>", begin);
    if (end == std::string::npos) break;
    std::string cell = html.substr(begin, end - begin);
    if (!cell.empty() && cell.front() == '-') cell.erase(0, 1);
    const bool bare = !cell.empty() && std::isdigit(static_cast<unsigned char>(cell.front())) &&
                      cell.find_first_not_of("0123456789.") == std::string::npos;
    EXPECT_FALSE(bare) << "a bare number in a table cell: <td>" << html.substr(begin, end - begin);
  }
}

}  // namespace
