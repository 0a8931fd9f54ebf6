// End-to-end checks of `synth` and `diagnose`: synth writes a measured-data CSV with pre-contact
// samples; diagnose on a file it has never seen writes diagnosis.json with the documented keys
// ("effect", "effects", "parameters", "gap_before", "gap_after", "candidates") and REPORT.md with
// the candidate table; a bad effect or parameter exits 2 naming it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;

class DiagnoseCommandsTest : public sideswipe::testing::CliTest {
 protected:
  static std::string Scene(const std::string& id) { return ShippedScene(id); }
};

TEST_F(DiagnoseCommandsTest, SynthThenDiagnoseWritesJsonAndReport) {
  const fs::path csv = dir_ / "m6_damping.csv";
  ASSERT_EQ(Run("synth " + Scene("M6") +
                " --effect contact_damping --param c_N_s_per_m=2000 --seed 9 --out '" +
                csv.string() + "'"),
            0)
      << err_;
  const std::string text = Read(csv);
  EXPECT_EQ(text.rfind("# sideswipe synth", 0), 0u);
  EXPECT_NE(text.find("\nt_s,target_ax_g"), std::string::npos);
  EXPECT_NE(text.find("\n-0.2,"), std::string::npos);  // pre-contact samples
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Run("diagnose " + Scene("M6") + " --measured '" + csv.string() + "' --out '" +
                out.string() + "'"),
            0)
      << err_;
  const std::string json = Read(out / "diagnosis.json");
  for (const char* key : {"\"effect\": \"contact_damping\"", "\"effects\": [", "\"parameters\": {",
                          "\"gap_before\": ", "\"gap_after\": ", "\"candidates\": ["}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  const std::string report = Read(out / "REPORT.md");
  EXPECT_NE(report.find("## Candidates"), std::string::npos);
  EXPECT_NE(report.find("## Windows where the residual"), std::string::npos);
  // A run of seconds shows its stages on stderr, with the model runs so far.
  for (const char* stage : {"diagnose M6: calibrating the base model (", "library round 1: "}) {
    EXPECT_NE(err_.find(stage), std::string::npos) << stage << " missing in: " << err_;
  }
}

TEST_F(DiagnoseCommandsTest, OutputPlaceIsCheckedBeforeTheRun) {
  // A folder that cannot be made (a file is in its way): exit 2 at once, not after the run.
  std::ofstream(dir_ / "a_file") << "x";
  EXPECT_EQ(Run("diagnose " + Scene("O3") + " --out '" + (dir_ / "a_file" / "d").string() + "'"),
            2);
  EXPECT_NE(err_.find("a place where a folder can be created (Not a directory)"),
            std::string::npos)
      << err_;
  EXPECT_EQ(err_.find("calibrating"), std::string::npos) << "the run started: " << err_;
}

TEST_F(DiagnoseCommandsTest, BadEffectOrParameterExitsTwo) {
  const std::string out = " --out '" + (dir_ / "x.csv").string() + "'";
  EXPECT_EQ(Run("synth " + Scene("O3") + " --effect tire_wear" + out), 2);
  EXPECT_NE(err_.find("tire_wear"), std::string::npos);
  EXPECT_EQ(Run("synth " + Scene("O3") + " --effect contact_damping --param c=3" + out), 2);
  EXPECT_NE(err_.find("c_N_s_per_m"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "x.csv"));
}

}  // namespace
