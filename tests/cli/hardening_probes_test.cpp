// The hardening probes of the "hardening round two" issue, run as a user would: each bad input is
// exit 2 with a message that names the file, the key, the value and what was expected, and
// nothing is written; a run that cannot finish is exit 3 naming the time and the quantity, never
// exit 0 with a partial result.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/cli/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;

class HardeningProbesTest : public sideswipe::testing::CliTest {
 protected:
  /// `simulate` of the shipped O3 with one override; returns the exit code.
  int SimulateO3(const std::string& set, const std::string& model = "spring") {
    return Run("simulate " + ShippedScene("O3") + " --model " + model + " --set " + set +
               " --out '" + Out().string() + "'");
  }
  fs::path Out() const { return dir_ / "out"; }
  void ExpectMessage(const std::string& part) const {
    EXPECT_NE(err_.find(part), std::string::npos) << "missing \"" << part << "\" in: " << err_;
  }
};

// Before: std::bad_alloc (exit 1) while reserving 1e12 samples.
TEST_F(HardeningProbesTest, HugeEndTimeIsAnInputError) {
  EXPECT_EQ(SimulateO3("solver.end_time_s=1e9"), 2);
  ExpectMessage("--set: solver.end_time_s");
  ExpectMessage("got 1000000000");
  ExpectMessage("a time in (0, 600) s");
  EXPECT_FALSE(fs::exists(Out()));
}

// The number of recorded samples (memory grows with end time times output rate) is bounded.
TEST_F(HardeningProbesTest, TooManySamplesIsAnInputError) {
  EXPECT_EQ(SimulateO3("solver.end_time_s=100 --set solver.output_hz=10000"), 2);
  ExpectMessage("solver.output_hz");
  ExpectMessage("recorded samples");
  EXPECT_FALSE(fs::exists(Out()));
}

// Before: reached the integrator and ended as a non-finite state (exit 3).
TEST_F(HardeningProbesTest, AbsurdApproachSpeedIsAnInputError) {
  EXPECT_EQ(SimulateO3("impact.approach_speed_kph=1e308"), 2);
  ExpectMessage("--set: impact.approach_speed_kph: got 1e+308");
  ExpectMessage("a speed in (0, 250) kph");
  EXPECT_FALSE(fs::exists(Out()));
}

// A closing speed beyond the low-speed models is refused; an overtaking sideswipe at road speed
// (both cars at 100 km/h, 8 km/h apart) is a valid scene.
TEST_F(HardeningProbesTest, ClosingSpeedNotEachCarsSpeedIsBounded) {
  EXPECT_EQ(SimulateO3("impact.approach_speed_kph=90"), 2);
  ExpectMessage("closing speed");
  EXPECT_EQ(Run("simulate " + ShippedScene("O3") +
                " --set impact.approach_speed_kph=108 --set impact.target_speed_kph=100"
                " --set impact.approach_angle_deg=2 --set solver.end_time_s=1 --out '" +
                Out().string() + "'"),
            0)
      << err_;
}

// Before: accepted.
TEST_F(HardeningProbesTest, HundredMetreWideBulletIsAnInputError) {
  EXPECT_EQ(SimulateO3("bullet.width_m=100"), 2);
  ExpectMessage("bullet.width_m");
  ExpectMessage("100");
  ExpectMessage("[1, 2.6]");
  EXPECT_FALSE(fs::exists(Out()));
}

// Before: a planar run at 1e7 Hz was refused with a message about scene3d.time_step_s. A planar
// run may sample at any rate within the sample bound; the 3-D scene keeps its own requirement.
TEST_F(HardeningProbesTest, OutputRateIsTheSceneThreeDsConcernOnlyThere) {
  EXPECT_EQ(SimulateO3("solver.output_hz=1e7"), 2);  // 6 s * 1e7 Hz: the sample bound
  ExpectMessage("recorded samples");
  EXPECT_EQ(err_.find("scene3d"), std::string::npos) << err_;
  EXPECT_EQ(SimulateO3("solver.output_hz=3000 --set solver.end_time_s=0.5"), 0) << err_;
  EXPECT_EQ(SimulateO3("solver.output_hz=3000 --set solver.end_time_s=0.5", "scene3d"), 2);
  ExpectMessage("scene3d.time_step_s");
}

// Before: exit 0 with a partial result. Now exit 3 naming the limit and the time.
TEST_F(HardeningProbesTest, StepLimitIsAModelFailure) {
  EXPECT_EQ(SimulateO3("solver.max_steps=20"), 3);
  ExpectMessage("solver.max_steps");
  ExpectMessage("t = ");
  EXPECT_FALSE(fs::exists(Out() / "summary.json"));
}

// Before: accepted, and a 3-D run of 6e11 steps (1e-9 s for 600 s) ran for weeks without a word.
// A step of 1e-9 s is now outside the key's range; one inside it, 1e-5 s, for 100 s, is 1e7 steps.
TEST_F(HardeningProbesTest, Scene3dStepCountIsBoundedBeforeTheRun) {
  EXPECT_EQ(SimulateO3("scene3d.time_step_s=1e-5 --set solver.end_time_s=100", "scene3d"), 2);
  ExpectMessage("scene3d.time_step_s");
  ExpectMessage("steps of the 3-D scene");
  EXPECT_FALSE(fs::exists(Out()));
}

// Study sizes have stated upper bounds, in the message.
TEST_F(HardeningProbesTest, SampleAndAngleCountsAreBounded) {
  EXPECT_EQ(Run("reconstruct " + ShippedScene("O4") + " --samples 2000000 --out '" +
                Out().string() + "'"),
            2);
  ExpectMessage("--samples: got 2000000, expected 1 to 1000000 samples");
  EXPECT_EQ(
      Run("sweep " + ShippedScene("O3") + " --angles 1:179:0.001 --out '" + Out().string() + "'"),
      2);
  ExpectMessage("at most 10000 angles");
  EXPECT_FALSE(fs::exists(Out()));
}

// Before: tune, sensitivity and reconstruct ran the impulse model and failed with exit 3, sweep
// reported "needs more than 60 km/h" at every angle with exit 0: the impulse model has no damage
// to match (docs/impulse-model.md). Now each refuses it before any run.
TEST_F(HardeningProbesTest, StudiesRefuseTheImpulseModelUpFront) {
  for (const std::string command : {"tune", "sweep", "sensitivity", "reconstruct"}) {
    const std::string out = command == "tune" ? "" : " --out '" + Out().string() + "'";
    EXPECT_EQ(Run(command + " " + ShippedScene("O3") + " --model impulse" + out), 2) << command;
    ExpectMessage("--model: got impulse, expected a model with a damage to match");
    ExpectMessage("`" + command + "`");
  }
  EXPECT_FALSE(fs::exists(Out()));
}

// Before: a prior up to 1e308 km/h ran and failed as "no approach speed in 9.0-1000...0 km/h"
// (exit 3); a stiffness range up to 1e308 lbf/in was searched. Both are bounded like the scene's
// own keys.
TEST_F(HardeningProbesTest, StudyRangesAreBoundedLikeTheKeys) {
  EXPECT_EQ(Run("reconstruct " + ShippedScene("O4") + " --speed-prior-kph 9:1e308 --out '" +
                Out().string() + "'"),
            2);
  ExpectMessage("--speed-prior-kph: got \"9:1e308\", expected lo:hi with 0 <= lo < hi <= 250");
  EXPECT_EQ(Run("tune " + ShippedScene("O3") + " --k-max-lbf-per-in 1e308"), 2);
  ExpectMessage("k-min < k-max <= 57101.5 [lbf/in]");
  EXPECT_FALSE(fs::exists(Out()));
}

}  // namespace
