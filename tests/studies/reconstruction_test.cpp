// Verifies the Monte Carlo reconstruction: the same seed gives bit-identical samples and
// percentiles on 1 and 2 threads (each sample seeded from (seed, index)); another seed gives
// other samples; the 5-95 % closing-speed interval of O4 brackets the test's true speed; the
// percentile rule is Hyndman-Fan type 7; a scene without damage length is an input error; on
// smac the spring stiffness and the patch width (defaults it has no use for) are not drawn, a k
// range asked for explicitly is refused naming the model and the input, and the samples solve.
#include "studies/reconstruction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "core/uncertainty_section.h"
#include "report/reconstruction_tables.h"
#include "studies/study_run.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

/// Samples of the determinism tests: enough to cover many draws, few enough to be quick.
constexpr int kDeterminismSamples = 24;
/// Samples of the bracketing test: the 5 and 95 % points settle to a few per cent by then.
constexpr int kBracketSamples = 300;

bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Reconstruction, BitIdenticalForOneAndTwoThreads) {
  const core::Scenario o4 = testing::LoadTest("O4");
  ReconstructOptions options;
  options.samples = kDeterminismSamples;
  options.seed = 42;
  options.threads = 1;
  const ReconstructResult one = Reconstruct(o4, options);
  options.threads = 2;
  const ReconstructResult two = Reconstruct(o4, options);
  ASSERT_EQ(one.samples.size(), two.samples.size());
  for (std::size_t i = 0; i < one.samples.size(); ++i) {
    const ReconstructSample& a = one.samples[i];
    const ReconstructSample& b = two.samples[i];
    EXPECT_EQ(a.solved, b.solved) << i;
    EXPECT_TRUE(BitEqual(a.k_N_per_m, b.k_N_per_m)) << i;
    EXPECT_TRUE(BitEqual(a.angle_rad, b.angle_rad)) << i;
    EXPECT_TRUE(BitEqual(a.closing_speed_mps, b.closing_speed_mps)) << i;
    EXPECT_TRUE(BitEqual(a.target_delta_v_mps, b.target_delta_v_mps)) << i;
    EXPECT_TRUE(BitEqual(a.peak_target_ax_mps2, b.peak_target_ax_mps2)) << i;
  }
  EXPECT_TRUE(BitEqual(one.closing_speed_mps.p50, two.closing_speed_mps.p50));
  EXPECT_EQ(report::ReconstructSamplesCsv(one), report::ReconstructSamplesCsv(two));
}

TEST(Reconstruction, AnotherSeedDrawsOtherSamples) {
  const core::Scenario o4 = testing::LoadTest("O4");
  ReconstructOptions options;
  options.samples = 4;
  options.seed = 1;
  const ReconstructResult a = Reconstruct(o4, options);
  options.seed = 2;
  const ReconstructResult b = Reconstruct(o4, options);
  EXPECT_FALSE(BitEqual(a.samples[0].k_N_per_m, b.samples[0].k_N_per_m));
}

TEST(Reconstruction, PercentilesBracketTheTrueSpeedOfO4) {
  const core::Scenario o4 = testing::LoadTest("O4");
  ReconstructOptions options;
  options.samples = kBracketSamples;
  const ReconstructResult r = Reconstruct(o4, options);
  EXPECT_EQ(r.solved, kBracketSamples);
  const double truth_mps = ClosingSpeed_mps(o4);
  EXPECT_LT(r.closing_speed_mps.p5, truth_mps);
  EXPECT_GT(r.closing_speed_mps.p95, truth_mps);
  EXPECT_LT(r.closing_speed_mps.p5, r.closing_speed_mps.p50);
  EXPECT_LT(r.closing_speed_mps.p50, r.closing_speed_mps.p95);
}

TEST(Reconstruction, PercentileIsTypeSeven) {
  EXPECT_DOUBLE_EQ(Percentile({4.0, 1.0, 3.0, 2.0}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Percentile({1.0, 2.0, 3.0, 4.0, 5.0}, 0.05), 1.2);
  EXPECT_DOUBLE_EQ(Percentile({7.0}, 0.95), 7.0);
  EXPECT_TRUE(std::isnan(Percentile({}, 0.5)));
}

TEST(Reconstruction, MissingDamageLengthIsAnInputError) {
  core::Scenario o4 = testing::LoadTest("O4");
  o4.measured.damage_length_m.reset();
  EXPECT_THROW(Reconstruct(o4, ReconstructOptions{}), core::InputError);
}

TEST(Reconstruction, BadOptionsAreInputErrors) {
  const core::Scenario o4 = testing::LoadTest("O4");
  ReconstructOptions options;
  options.samples = 0;
  EXPECT_THROW(Reconstruct(o4, options), core::InputError);
  options = ReconstructOptions{};
  options.threads = 0;
  EXPECT_THROW(Reconstruct(o4, options), core::InputError);
}

/// Samples of the smac reconstruction (each about 15 crush-model runs).
constexpr int kSmacSamples = 4;

TEST(Reconstruction, SmacDrawsOnlyItsOwnInputsAndSolves) {
  const core::Scenario o4 = testing::LoadTest("O4");
  ReconstructOptions options;
  options.samples = kSmacSamples;
  options.solve.model = models::ModelKind::kSmac;
  const ReconstructResult r = Reconstruct(o4, options);
  for (const StudyInput& input : r.inputs) {
    EXPECT_NE(input.path, "contact.stiffness");
    EXPECT_NE(input.path, "measured.patch_width");
  }
  EXPECT_GE(r.solved, 1);
  for (const ReconstructSample& s : r.samples) {
    EXPECT_DOUBLE_EQ(s.k_N_per_m, o4.contact.law.stiffness_N_per_m);
    EXPECT_DOUBLE_EQ(s.patch_width_m, *o4.measured.patch_width_m);
    if (!s.solved) continue;
    EXPECT_GE(s.approach_speed_mps, options.solve.speed_min_mps);
    EXPECT_LE(s.approach_speed_mps, options.solve.speed_max_mps);
  }
  options.ranges.insert(core::MakeUncertainRange(
      "contact.stiffness_lbf_per_in", core::UncertainRange::Form::kInterval, 90, 120, "--k"));
  try {
    Reconstruct(o4, options);
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("smac"), std::string::npos) << text;
    EXPECT_NE(text.find("contact.stiffness"), std::string::npos) << text;
  }
}

TEST(Reconstruction, FlagRangeReplacesTheScenes) {
  const core::Scenario o4 = testing::LoadTest("O4");
  ReconstructOptions options;
  options.samples = kDeterminismSamples;
  options.ranges.insert(core::MakeUncertainRange(
      "impact.approach_angle_deg", core::UncertainRange::Form::kInterval, 12.0, 12.0, "--a"));
  const ReconstructResult r = Reconstruct(o4, options);
  for (const ReconstructSample& s : r.samples) {
    EXPECT_NEAR(s.angle_rad, 12.0 * core::units::kDeg_rad, 1e-15);
  }
}

}  // namespace
}  // namespace sideswipe::studies
