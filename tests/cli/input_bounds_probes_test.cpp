// The probes of "bad input round three", run as a user would: absurd finite values (a stiffness of
// 1e307 lbf/in that is infinite in SI, a peak of 1e308 g, a damping of 1e307, a tolerance of
// 1e-300, a corner offset of 1e300 m, a frequency of 1e300 Hz, an evidence sd of 1e308) are exit 2
// naming the file or --set, the key, the value and the range in the user's unit, before any run
// and with nothing written; ids that are paths are exit 2 naming `id`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_test_fixture.h"
#include "tests/cli/edited_case.h"

namespace {

namespace fs = std::filesystem;
using sideswipe::testing::kSourceDir;

class InputBoundsProbesTest : public sideswipe::testing::CliTest {
 protected:
  /// `simulate` of the shipped O3 with one override; returns the exit code.
  int SimulateO3(const std::string& set) {
    return Run("simulate " + ShippedScene("O3") + " --set '" + set + "' --out '" + Out().string() +
               "'");
  }
  fs::path Out() const { return dir_ / "out"; }
  void ExpectMessage(const std::string& part) const {
    EXPECT_NE(err_.find(part), std::string::npos) << "missing \"" << part << "\" in: " << err_;
  }
};

TEST_F(InputBoundsProbesTest, AbsurdValuesExitTwoNamingTheKey) {
  struct Probe {
    const char* set;
    const char* expected;
  };
  for (const Probe& p : {
           Probe{"contact.stiffness_lbf_per_in=1e307",
                 "a stiffness in [0.571015, 57101.5] lbf_per_in"},
           Probe{"measured.peak_ax_g=1e308", "an acceleration in [-100, 100] g"},
           Probe{"contact.damping_N_s_per_m=1e307", "a damping in [0, 1e+06] N_s_per_m"},
           Probe{"solver.rel_tolerance=1e-300", "a number in [1e-15, 0.01]"},
           Probe{"bullet.corner_offset_m=[1e300, 0]", "[-2.6, 2.6] m"},
           Probe{"suspension.ride_frequency_hz=1e300", "a frequency in [0.01, 10000] hz"},
       }) {
    SCOPED_TRACE(p.set);
    EXPECT_EQ(SimulateO3(p.set), 2) << err_;
    const std::string set = p.set;
    ExpectMessage("--set: " + set.substr(0, set.find('=')) + ": got");
    ExpectMessage(p.expected);
    EXPECT_FALSE(fs::exists(Out()));
  }
}

TEST_F(InputBoundsProbesTest, AnEvidenceSdOf1e308ExitsTwoNamingTheFileAndKey) {
  // The overtaking case with its evidence's delta-V sd made absurd.
  const fs::path file = sideswipe::testing::EditedCase(
      dir_, "overtaking_camry_civic.toml", "overtaking.toml",
      {{"target_delta_v_kph", "target_delta_v_kph = { value = 5.0, sd = 1e308 }"}});
  EXPECT_EQ(Run("simulate '" + file.string() + "' --out '" + Out().string() + "'"), 2) << err_;
  ExpectMessage(file.string() + ": evidence.target_delta_v_kph");
  ExpectMessage("1e+308");
  ExpectMessage("an sd in (0, 250] kph");
  EXPECT_FALSE(fs::exists(Out()));
}

TEST_F(InputBoundsProbesTest, AnIdThatIsAPathExitsTwoNamingId) {
  EXPECT_EQ(SimulateO3("id=../../x"), 2) << err_;
  ExpectMessage("--set: id: got \"../../x\"");
  EXPECT_FALSE(fs::exists(Out()));
}

}  // namespace
