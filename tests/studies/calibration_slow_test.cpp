// Simulation-based calibration of the posterior reconstruction on O4 (docs/reconstruction.md "Does
// a 90 % interval hold 90 %?"): 200 cases drawn from the prior (approach speed uniform in 4-9 km/h,
// the inputs from data/uncertainty/defaults.toml, a 2 cm normal noise on the damage length), each
// reconstructed from its noisy damage alone with a fixed seed. The 5-95 % interval must hold the
// truth in 172-188 of 200 cases (180 +/- 2 binomial standard deviations of p = 0.9) and the misses
// must be balanced (the cases below the interval within the 95 % binomial band of p = 0.5 over the
// misses). The misspecified set (truths with a hidden braked target, mu_b 0.3) is run and
// reported; a braked target resists the push, so the true damage of a speed differs from the
// spring model's and the interval is expected to lose coverage: the test checks it is computed
// for every case and prints both tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "studies/calibration.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

/// Cases and samples per reconstruction: enough for the binomial band of 200 and for the
/// weighted 5 and 95 % points of each posterior (about 100 weighted samples).
constexpr int kCases = 200;
constexpr int kSamplesPerCase = 100;
/// The fixed seed of the calibration.
constexpr std::uint64_t kSeed = 2026;

TEST(CalibrationSlow, NinetyPercentIntervalsHoldNinetyPercentOnO4) {
  const core::Scenario o4 = testing::LoadTest("O4");
  CalibrationOptions options;
  options.cases = kCases;
  options.samples_per_case = kSamplesPerCase;
  options.seed = kSeed;
  const CalibrationResult cal = RunCalibration(o4, options);
  std::cout << CalibrationMarkdown({cal});
  // A truth near the prior's 9 km/h edge with a positive noise leaves most roots outside the
  // prior, so a few cases are refused (3 of 200 at this seed, by the ESS floor or no root).
  EXPECT_GE(cal.reconstructed, kCases - 5);
  // The exact equal-tailed 95 % band of Binomial(200, 0.9) is 171-188; the test asks for the
  // slightly stricter 172-188 (180 +/- 2 standard deviations).
  const std::array<int, 2> band = BinomialBand(kCases, 0.9, 0.95);  // 171-188
  EXPECT_EQ(band[0], 171);
  EXPECT_EQ(band[1], 188);
  EXPECT_GE(cal.covered, 172);
  EXPECT_LE(cal.covered, 188);
  const int misses = cal.below + cal.above;
  const std::array<int, 2> sides = BinomialBand(misses, 0.5, 0.95);
  EXPECT_GE(cal.below, sides[0]) << cal.below << " below, " << cal.above << " above";
  EXPECT_LE(cal.below, sides[1]) << cal.below << " below, " << cal.above << " above";

  options.truth = CalibrationTruth::kHiddenBrakedTarget;
  const CalibrationResult mis = RunCalibration(o4, options);
  EXPECT_EQ(mis.reconstructed + static_cast<int>(std::count_if(
                                    mis.cases.begin(), mis.cases.end(),
                                    [](const CalibrationCase& c) { return !c.note.empty(); })),
            kCases);
  EXPECT_GT(mis.median_width_mps, 0.0);
  std::cout << CalibrationMarkdown({cal, mis});
}

}  // namespace
}  // namespace sideswipe::studies
