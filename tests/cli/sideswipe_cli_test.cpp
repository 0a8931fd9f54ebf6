// End-to-end checks of the `sideswipe` executable: bad scenes and bad options exit with code 2, the
// message on stderr names the file, key and value, and no output folder or file is created; a good
// scene exits 0 and writes timeseries.csv and summary.json; every subcommand has --help; and every
// subcommand, run on O3 with small sizes, exits 0 and gives one known or physical fact in its
// output (reproduce, a few minutes long, runs whole in reproduce_slow_test.cpp; here only its
// refusal of a bad data folder).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sideswipe::testing::kSourceDir;

/// Every subcommand of the `sideswipe` executable.
constexpr const char* kSubcommands[] = {"simulate",    "compare",     "tune",     "sweep",
                                        "sensitivity", "reconstruct", "render",   "digitize",
                                        "diagnose",    "synth",       "reproduce"};

/// The data rows of a CSV file (comment lines and the header left out), split at commas.
std::vector<std::vector<std::string>> CsvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> fields;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) fields.push_back(cell);
    rows.push_back(fields);
  }
  return rows;
}

class SideswipeCliTest : public sideswipe::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    fs::copy_file(kSourceDir / "data/vehicles/ford_taurus_1996.toml", dir_ / "taurus.toml");
    fs::copy_file(kSourceDir / "data/vehicles/buick_skylark_1996.toml", dir_ / "skylark.toml");
  }

  /// The shipped O3 scene pointing at the copied vehicles, with `from` replaced by `to`.
  std::string Scene(const std::string& from = "", const std::string& to = "") {
    std::ifstream in(kSourceDir / "data/tests/O3.toml");
    std::string text(std::istreambuf_iterator<char>(in), {});
    auto replace = [&](const std::string& a, const std::string& b) {
      const std::size_t at = text.find(a);
      EXPECT_NE(at, std::string::npos) << a;
      if (at != std::string::npos) text.replace(at, a.size(), b);
    };
    if (!from.empty()) replace(from, to);
    replace("../vehicles/ford_taurus_1996.toml", "taurus.toml");
    replace("../vehicles/buick_skylark_1996.toml", "skylark.toml");
    if (text.find("../smac/") != std::string::npos) {
      replace("../smac/", (kSourceDir / "data/smac/").string());
    }
    replace("../uncertainty/", (kSourceDir / "data/uncertainty/").string());
    std::ofstream(dir_ / "scene.toml") << text;
    return (dir_ / "scene.toml").string();
  }

  fs::path Out() const { return dir_ / "out"; }

  /// The shipped O3 scene's [smac] section, header to the next section.
  static std::string SmacSection() {
    std::ifstream in(kSourceDir / "data/tests/O3.toml");
    const std::string text(std::istreambuf_iterator<char>(in), {});
    const std::size_t begin = text.find("[smac]");
    return text.substr(begin, text.find("\n[", begin) - begin);
  }
};

TEST_F(SideswipeCliTest, NegativeStiffnessExits2NamingFileKeyValue) {
  const std::string scene = Scene("stiffness_lbf_per_in = 110.0", "stiffness_lbf_per_in = -3");
  EXPECT_EQ(Run("simulate '" + scene + "' --out '" + Out().string() + "'"), 2);
  EXPECT_NE(err_.find(scene + ": contact.stiffness_lbf_per_in: got -3, expected a stiffness "
                              "in [0.571015, 57101.5] lbf_per_in"),
            std::string::npos)
      << err_;
  EXPECT_FALSE(fs::exists(Out()));
}

TEST_F(SideswipeCliTest, BadOverrideExits2) {
  const std::string scene = Scene();
  EXPECT_EQ(Run("simulate '" + scene + "' --set contact.stiffness_lbf_per_ft=100 --out '" +
                Out().string() + "'"),
            2);
  EXPECT_NE(err_.find("contact.stiffness_lbf_per_ft"), std::string::npos) << err_;
  EXPECT_NE(err_.find("lbf_per_in"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Out()));
  EXPECT_EQ(Run("simulate '" + scene + "' --set bullet.wings=2 --out '" + Out().string() + "'"), 2);
  EXPECT_NE(err_.find("bullet.wings"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Out()));
}

TEST_F(SideswipeCliTest, BadVehicleFileExits2) {
  std::ofstream(dir_ / "taurus.toml", std::ios::app) << "mass_lb = 3400\n";
  const std::string scene = Scene();
  EXPECT_EQ(Run("simulate '" + scene + "' --out '" + Out().string() + "'"), 2);
  EXPECT_NE(err_.find((dir_ / "taurus.toml").string() + ": mass_lb"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Out()));
}

TEST_F(SideswipeCliTest, MissingSceneAndUnknownModelExit2) {
  EXPECT_EQ(Run("simulate '" + (dir_ / "none.toml").string() + "' --out '" + Out().string() + "'"),
            2);
  EXPECT_NE(err_.find("none.toml"), std::string::npos) << err_;
  EXPECT_EQ(Run("simulate '" + Scene() + "' --model edsmac --out '" + Out().string() + "'"), 2);
  EXPECT_NE(err_.find("--model: got \"edsmac\", expected spring, smac, scene3d or impulse"),
            std::string::npos)
      << err_;
  // "bullet" is the striking vehicle; the engine's model is scene3d, and the message says so.
  EXPECT_EQ(Run("simulate '" + Scene() + "' --model bullet --out '" + Out().string() + "'"), 2);
  EXPECT_NE(err_.find("the Bullet 3-D scene is `scene3d`"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Out()));
  // The crush model needs the scene's [smac] section (removed here).
  const std::string no_smac = Scene(SmacSection(), "");
  EXPECT_EQ(Run("simulate '" + no_smac + "' --model smac --out '" + Out().string() + "'"), 2);
  EXPECT_NE(err_.find("[smac]"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Out()));
  EXPECT_EQ(Run("simulate"), 2);  // missing positional scene: a command-line error
}

TEST_F(SideswipeCliTest, HelpForEverySubcommand) {
  ASSERT_EQ(Run("--help"), 0);
  const std::string top = out_;
  for (const char* cmd : kSubcommands) {
    EXPECT_NE(top.find(std::string("\n  ") + cmd + " "), std::string::npos) << cmd << " listed";
    EXPECT_EQ(Run(std::string(cmd) + " --help"), 0) << cmd;
    EXPECT_NE(out_.find(std::string(" ") + cmd + " [OPTIONS]"), std::string::npos) << out_;
  }
}

TEST_F(SideswipeCliTest, GoodSceneWritesOutputs) {
  ASSERT_EQ(Run("simulate '" + Scene() + "' --out '" + Out().string() + "'"), 0) << err_;
  EXPECT_TRUE(fs::exists(Out() / "timeseries.csv"));
  const json summary = json::parse(Read(Out() / "summary.json"));
  EXPECT_EQ(summary["model"], "spring");
  // docs/model.md "Summary": damage length = sliding distance + the bumper's patch (O3: 0.13 m).
  const json& contact = summary["contact"];
  EXPECT_NEAR(contact["damage_length_m"].get<double>(),
              contact["sliding_distance_m"].get<double>() + 0.13, 1e-9);
}

TEST_F(SideswipeCliTest, SetBeforeSceneTakesOneValue) {
  // `--set` takes one value per occurrence, so the scene may follow it.
  ASSERT_EQ(Run("simulate --set contact.stiffness_lbf_per_in=120 '" + Scene() + "' --out '" +
                Out().string() + "'"),
            0)
      << err_;
  std::ifstream in(Out() / "summary.json");
  const std::string json(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(json.find("\"stiffness_N_per_m\": 21015.2"), std::string::npos);
}

TEST_F(SideswipeCliTest, EveryModelOptionRefusesBulletAndSuggestsScene3d) {
  // Whichever subcommands take --model (their --help says so), "bullet" is refused before any
  // output: the bullet is the striking vehicle, the engine's model is scene3d.
  int with_model = 0;
  for (const char* cmd : kSubcommands) {
    ASSERT_EQ(Run(std::string(cmd) + " --help"), 0) << cmd;
    if (out_.find("--model ") == std::string::npos) continue;
    ++with_model;
    const std::string out =
        out_.find("--out ") == std::string::npos ? "" : " --out '" + Out().string() + "'";
    EXPECT_EQ(Run(std::string(cmd) + " " + ShippedScene("O3") + " --model bullet" + out), 2) << cmd;
    EXPECT_NE(err_.find("scene3d"), std::string::npos) << cmd << ": " << err_;
    EXPECT_FALSE(fs::exists(Out())) << cmd;
  }
  EXPECT_GE(with_model, 2);  // simulate and render at least
}

// --- Every subcommand, one fact each -------------------------------------------------------------

TEST_F(SideswipeCliTest, SimulateScene3dAgreesWithThePlanarPeak) {
  ASSERT_EQ(Run("simulate " + ShippedScene("O3") + " --out '" + (dir_ / "spring").string() + "'"),
            0)
      << err_;
  ASSERT_EQ(Run("simulate " + ShippedScene("O3") + " --model scene3d --out '" +
                (dir_ / "scene3d").string() + "'"),
            0)
      << err_;
  const json planar = json::parse(Read(dir_ / "spring/summary.json"));
  const json bullet = json::parse(Read(dir_ / "scene3d/summary.json"));
  EXPECT_EQ(bullet["model"], "scene3d");
  // Rigid mode against the planar model: the cross-validation's 5 % on the target's peak a_x.
  const double planar_g = planar["target"]["peak_ax_g"].get<double>();
  EXPECT_NEAR(bullet["target"]["peak_ax_g"].get<double>(), planar_g, 0.05 * std::abs(planar_g));
}

TEST_F(SideswipeCliTest, CompareTabulatesEachModelAndOnlyTheCrushModelCrushes) {
  ASSERT_EQ(
      Run("compare " + ShippedScene("O3") + " --models spring,smac --out '" + Out().string() + "'"),
      0)
      << err_;
  std::istringstream table(Read(Out() / "compare.txt"));
  std::string line;
  double spring_mm = -1.0, smac_mm = -1.0;
  bool header = false;
  while (std::getline(table, line)) {
    if (line.rfind("quantity", 0) == 0) {
      header = line.find("spring") != std::string::npos && line.find("smac") != std::string::npos;
    }
    if (line.rfind("largest crush [mm]", 0) == 0 && spring_mm < 0.0) {
      std::istringstream(line.substr(std::string("largest crush [mm]").size())) >> spring_mm >>
          smac_mm;
    }
  }
  EXPECT_TRUE(header) << Read(Out() / "compare.txt");
  EXPECT_EQ(spring_mm, 0.0);  // the spring model leaves no permanent crush
  EXPECT_GT(smac_mm, 1.0);    // the crush model's O3 crush is a few centimetres
}

TEST_F(SideswipeCliTest, TuneMatchesTheMeasuredSlidingDistance) {
  ASSERT_EQ(Run("tune " + ShippedScene("O3") + " --json"), 0) << err_;
  const json tuned = json::parse(out_);
  // O3: damage 0.69 m - patch 0.13 m; the tuning stops within 1 mm (docs/model.md).
  EXPECT_NEAR(tuned["sliding_distance_m"].get<double>(), 0.56, 1e-3) << out_;
}

TEST_F(SideswipeCliTest, SweepAtTheTestsAngleMatchesTheMeasuredSlidingDistance) {
  ASSERT_EQ(Run("sweep " + ShippedScene("O3") + " --angles 15:15:1 --out '" + Out().string() + "'"),
            0)
      << err_;
  const auto rows = CsvRows(Read(Out() / "speed_angle.csv"));
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_GE(rows[0].size(), 4u);
  EXPECT_EQ(std::stod(rows[0][0]), 15.0);
  EXPECT_NEAR(std::stod(rows[0][3]), 0.56, 1e-3);  // sliding_distance_m, the root's 1 mm
}

TEST_F(SideswipeCliTest, SensitivityMoreSlidingFrictionShortensTheSliding) {
  ASSERT_EQ(Run("sensitivity " + ShippedScene("O3") + " --out '" + Out().string() + "'"), 0)
      << err_;
  EXPECT_TRUE(fs::exists(Out() / "sensitivity.md"));
  // Columns: input, end, value, column (direct/retuned/tuned), ..., sliding_distance_m (8th).
  double low_m = -1.0, high_m = -1.0;
  for (const auto& row : CsvRows(Read(Out() / "sensitivity.csv"))) {
    if (row.size() < 8 || row[0] != "\"mu_slide\"" || row[3] != "direct") continue;
    (row[1] == "low" ? low_m : high_m) = std::stod(row[7]);
  }
  ASSERT_GT(low_m, 0.0);
  ASSERT_GT(high_m, 0.0);
  // At a held k, higher friction stops the sliding sooner (O3: 0.61 m at 0.4, 0.52 m at 0.6).
  EXPECT_LT(high_m, low_m - 0.02);
}

TEST_F(SideswipeCliTest, ReconstructWritesOneRowPerSample) {
  ASSERT_EQ(Run("reconstruct " + ShippedScene("O3") + " --samples 12 --threads 1 --out '" +
                Out().string() + "'"),
            0)
      << err_;
  const auto rows = CsvRows(Read(Out() / "samples.csv"));
  ASSERT_EQ(rows.size(), 12u);
  // The posterior (default): column 2 is the weight, 17 the closing speed; the weights sum to 1
  // and every weighted sample needs a strike faster than walking pace and below 60 km/h.
  double total = 0.0;
  for (const auto& row : rows) {
    ASSERT_GE(row.size(), 18u);
    total += std::stod(row[2]);
    if (row[1] != "true") continue;
    EXPECT_GT(std::stod(row[17]), 0.1);
    EXPECT_LT(std::stod(row[17]), 60.0 / 3.6);
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  // The former unweighted solutions: column 13 is the closing speed.
  ASSERT_EQ(Run("reconstruct " + ShippedScene("O3") +
                " --method pushforward --samples 12 --threads 1 --out '" + Out().string() + "'"),
            0)
      << err_;
  for (const auto& row : CsvRows(Read(Out() / "samples.csv"))) {
    ASSERT_GE(row.size(), 14u);
    if (row[1] != "true") continue;
    EXPECT_GT(std::stod(row[13]), 0.1);
    EXPECT_LT(std::stod(row[13]), 60.0 / 3.6);
  }
}

TEST_F(SideswipeCliTest, RenderWritesOneFramePerStepOfTheFrameRate) {
  ASSERT_EQ(Run("render " + ShippedScene("O3") +
                " --model smac --size 160x96 --fps 10 --end-s 0.3 --out '" + Out().string() + "/'"),
            0)
      << err_;
  // 0, 0.1, 0.2 and 0.3 s.
  EXPECT_TRUE(fs::exists(Out() / "frame_00003.png"));
  EXPECT_FALSE(fs::exists(Out() / "frame_00004.png"));
  EXPECT_TRUE(fs::exists(Out() / "poster.png"));
}

TEST_F(SideswipeCliTest, DigitizeFindsBothCarsInEveryRenderedFrame) {
  const fs::path frames = dir_ / "frames";
  ASSERT_EQ(Run("render " + ShippedScene("O3") +
                " --size 320x180 --fps 20 --end-s 0.3 --scale-mm-per-px 32 --out '" +
                frames.string() + "/'"),
            0)
      << err_;
  ASSERT_EQ(Run("simulate " + ShippedScene("O3") + " --out '" + Out().string() + "'"), 0) << err_;
  ASSERT_EQ(Run("digitize '" + frames.string() + "' --scale-mm-per-px 32 --fps 20 --compare '" +
                (Out() / "timeseries.csv").string() + "'"),
            0)
      << err_;
  EXPECT_NE(out_.find("bullet markers in 7, target in 7"), std::string::npos) << out_;
  EXPECT_EQ(CsvRows(Read(frames / "digitized" / "digitized.csv")).size(), 7u);
}

TEST_F(SideswipeCliTest, DigitizeFindsBothCarsInFramesRenderedWithoutAntialiasing) {
  // --samples 1, the setting docs/rendering.md names for digitising folders.
  const fs::path frames = dir_ / "frames";
  ASSERT_EQ(Run("render " + ShippedScene("O3") +
                " --size 320x180 --fps 20 --end-s 0.3 --scale-mm-per-px 32 --samples 1 --out '" +
                frames.string() + "/'"),
            0)
      << err_;
  ASSERT_EQ(Run("digitize '" + frames.string() + "' --scale-mm-per-px 32 --fps 20"), 0) << err_;
  EXPECT_NE(out_.find("bullet markers in 7, target in 7"), std::string::npos) << out_;
  // Only 1, 2 and 4 samples exist: anything else is refused, naming the option and the value.
  EXPECT_EQ(Run("render " + ShippedScene("O3") + " --samples 3 --out '" + frames.string() + "/'"),
            2);
  EXPECT_NE(err_.find("--samples: got 3, expected 1, 2 or 4"), std::string::npos) << err_;
}

TEST_F(SideswipeCliTest, SynthWithoutNoiseIsTheModelsFilteredChannel) {
  ASSERT_EQ(Run("simulate " + ShippedScene("O3") + " --out '" + Out().string() + "'"), 0) << err_;
  const double peak_g = json::parse(Read(Out() / "summary.json"))["target"]["peak_ax_g"];
  const fs::path csv = dir_ / "o3.csv";
  ASSERT_EQ(Run("synth " + ShippedScene("O3") + " --noise-scale 0 --no-offset --out '" +
                csv.string() + "'"),
            0)
      << err_;
  double synth_peak_g = 0.0;
  for (const auto& row : CsvRows(Read(csv))) {
    ASSERT_GE(row.size(), 2u);  // t_s, target_ax_g, ...
    if (!row[1].empty() && std::abs(std::stod(row[1])) > std::abs(synth_peak_g)) {
      synth_peak_g = std::stod(row[1]);
    }
  }
  // Both are the planar run filtered at 40 Hz; the CSV keeps 8 significant digits.
  EXPECT_NEAR(synth_peak_g, peak_g, 1e-6);
}

TEST_F(SideswipeCliTest, DiagnoseNamesNoEffectInDataOfTheBaseModel) {
  const std::string short_run = " --set solver.end_time_s=1.6";  // the gap's window is 1.5 s
  const fs::path csv = dir_ / "o3.csv";
  ASSERT_EQ(
      Run("synth " + ShippedScene("O3") + short_run + " --seed 4 --out '" + csv.string() + "'"), 0)
      << err_;
  ASSERT_EQ(Run("diagnose " + ShippedScene("O3") + short_run + " --measured '" + csv.string() +
                "' --max-rounds 1 --serial --out '" + Out().string() + "'"),
            0)
      << err_;
  const json diagnosis = json::parse(Read(Out() / "diagnosis.json"));
  EXPECT_EQ(diagnosis["effect"], "none") << "the data hold no effect beyond noise";
}

TEST_F(SideswipeCliTest, ReproduceRefusesADataFolderWithoutTests) {
  fs::create_directories(dir_ / "data");
  EXPECT_EQ(
      Run("reproduce --data '" + (dir_ / "data").string() + "' --out '" + Out().string() + "'"), 2);
  EXPECT_NE(err_.find("--data " + (dir_ / "data").string()), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Out()));
}

}  // namespace
