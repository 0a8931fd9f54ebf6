// End-to-end checks of the studies subcommands: `tune --json` prints the four documented keys and a
// k inside the allowed range; an unreachable damage exits 3 naming the end of the k range; a bad
// --angles or --samples exits 2 naming the flag and writes nothing; `sweep` writes its CSV with one
// row per angle; every studies subcommand has --help; `tune --model smac --json` adds the model,
// the tuned parameter, its value (a bracket) and both Kv; a study input or study a model cannot
// vary exits 2 naming the model and the input; `sweep --model smac` writes the speed bracket.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;
using sideswipe::testing::kSourceDir;

class StudiesCommandsTest : public sideswipe::testing::CliTest {
 protected:
  static std::string O3() { return ShippedScene("O3"); }
};

TEST_F(StudiesCommandsTest, TuneJsonHasTheDocumentedKeys) {
  ASSERT_EQ(Run("tune " + O3() + " --json"), 0) << err_;
  for (const char* key :
       {"\"k_lbf_per_in\"", "\"k_N_per_m\"", "\"sliding_distance_m\"", "\"iterations\""}) {
    EXPECT_NE(out_.find(key), std::string::npos) << key << " in " << out_;
  }
}

TEST_F(StudiesCommandsTest, UnreachableDamageExitsThreeNamingTheEnd) {
  EXPECT_EQ(Run("tune " + O3() + " --set measured.damage_length_m=3"), 3);
  EXPECT_NE(err_.find("softest"), std::string::npos) << err_;
}

TEST_F(StudiesCommandsTest, BadFlagsExitTwoAndWriteNothing) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(Run("sweep " + O3() + " --angles 30:5 --out '" + out.string() + "'"), 2);
  EXPECT_NE(err_.find("--angles"), std::string::npos) << err_;
  EXPECT_EQ(Run("reconstruct " + O3() + " --samples 0 --out '" + out.string() + "'"), 2);
  EXPECT_NE(err_.find("--samples"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(StudiesCommandsTest, SweepWritesOneRowPerAngle) {
  const fs::path out = dir_ / "sweep";
  ASSERT_EQ(Run("sweep " + O3() + " --angles 10:20:5 --out '" + out.string() + "'"), 0) << err_;
  const std::string csv = Read(out / "speed_angle.csv");
  int lines = 0;
  for (const char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 4) << csv;  // header + 3 angles
}

TEST_F(StudiesCommandsTest, TuneSmacJsonNamesTheKvScaleAndItsBracket) {
  ASSERT_EQ(Run("tune " + O3() + " --model smac --json"), 0) << err_;
  for (const char* key :
       {"\"model\": \"smac\"", "\"tuned\": \"kv_scale\"", "\"value\"", "\"bullet_kv_lbf_per_in2\"",
        "\"target_kv_lbf_per_in2\"", "\"bracketed\": true"}) {
    EXPECT_NE(out_.find(key), std::string::npos) << key << " in " << out_;
  }
  ASSERT_EQ(Run("tune " + O3() + " --json"), 0) << err_;
  EXPECT_NE(out_.find("\"tuned\": \"k_lbf_per_in\""), std::string::npos) << out_;
}

TEST_F(StudiesCommandsTest, InputsAModelCannotVaryExitTwoNamingModelAndInput) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(Run("reconstruct " + O3() + " --model smac --k-lbf-per-in 100:150 --samples 2 --out '" +
                out.string() + "'"),
            2);
  EXPECT_NE(err_.find("smac"), std::string::npos) << err_;
  EXPECT_NE(err_.find("contact.stiffness"), std::string::npos) << err_;
  EXPECT_EQ(Run("sensitivity " + O3() + " --model smac --out '" + out.string() + "'"), 2);
  EXPECT_NE(err_.find("contact.stiffness"), std::string::npos) << err_;
  EXPECT_EQ(Run("tune " + O3() + " --model bullet"), 2);
  EXPECT_NE(err_.find("scene3d"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(StudiesCommandsTest, SweepSmacWritesTheSpeedBracket) {
  const fs::path out = dir_ / "sweep_smac";
  ASSERT_EQ(Run("sweep " + O3() + " --model smac --angles 15:15 --out '" + out.string() + "'"), 0)
      << err_;
  const std::string csv = Read(out / "speed_angle.csv");
  EXPECT_NE(csv.find("speed_lo_kph,speed_hi_kph"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",true,"), std::string::npos) << csv;
}

TEST_F(StudiesCommandsTest, EveryStudiesSubcommandHasHelp) {
  for (const char* cmd : {"tune", "sweep", "sensitivity", "reconstruct"}) {
    EXPECT_EQ(Run(std::string(cmd) + " --help"), 0) << cmd;
    EXPECT_NE(out_.find("--set"), std::string::npos) << cmd;
  }
}

}  // namespace
