// End-to-end checks of the `sideswipe` executable: bad scenes and bad options exit with code 2, the
// message on stderr names the file, key and value, and no output folder or file is created; a good
// scene exits 0 and writes timeseries.csv and summary.json; every subcommand has --help.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;
using sideswipe::testing::kSourceDir;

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
  EXPECT_NE(err_.find(scene + ": contact.stiffness_lbf_per_in: got -3, expected a positive "
                              "stiffness"),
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
  EXPECT_NE(err_.find("--model: got \"edsmac\", expected spring, smac or scene3d"),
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
  EXPECT_EQ(Run("--help"), 0);
  EXPECT_EQ(Run("simulate --help"), 0);
  EXPECT_EQ(Run("reproduce --help"), 0);
}

TEST_F(SideswipeCliTest, GoodSceneWritesOutputs) {
  ASSERT_EQ(Run("simulate '" + Scene() + "' --out '" + Out().string() + "'"), 0) << err_;
  EXPECT_TRUE(fs::exists(Out() / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(Out() / "summary.json"));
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

}  // namespace
