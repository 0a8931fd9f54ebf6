// Verifies the staircase solve on known staircases: a staircase measure with steps of 30 mm around
// a 1 mm-free target gives the window of x whose value is within half a step, its edges at the
// steps to the resolution; a target a step lands on within 1 mm is a root; a non-monotone glitch
// next to the step (two patterns alternating) is left out of the window; a step larger than the
// window is reported as jumping over it, located to the resolution, and the target is met within
// it by interpolation; a target beyond the range names the range end.
#include "studies/staircase_root.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sideswipe::studies {
namespace {

/// Step height of the test staircases [m] (about one 2 deg ray at 0.86 m).
constexpr double kStep_m = 0.03;
/// Resolution of x the steps are located to [x units].
constexpr double kResolution = 1e-4;

/// measure(x) = 30 mm * floor(x), rising.
StaircaseProblem Floors(double target_m) {
  StaircaseProblem p;
  p.measure_m = [](double x) { return kStep_m * std::floor(x); };
  p.target_m = target_m;
  p.x_min = 0.5;
  p.x_max = 40.0;
  p.x_guess = 3.3;
  p.x_resolution = kResolution;
  p.half_window_m = 0.5 * kStep_m + 1e-6;
  return p;
}

TEST(Staircase, WindowIsTheStepWithinHalfAStep) {
  // 0.31 m: floor(x) = 10 gives 0.30 m, 10 mm off: inside; 9 and 11 are 20 mm off: outside.
  const StaircaseResult r = SolveStaircase(Floors(0.31));
  ASSERT_EQ(r.status, StaircaseResult::Status::kWindow) << StaircaseStatusName(r.status);
  EXPECT_NEAR(r.x_lo, 10.0, 2 * kResolution);
  EXPECT_NEAR(r.x_hi, 11.0, 2 * kResolution);
  EXPECT_GE(r.x, r.x_lo);
  EXPECT_LE(r.x, r.x_hi);
  EXPECT_NEAR(r.measure_m, 0.30, 1e-12);
  EXPECT_TRUE(r.solved());
}

TEST(Staircase, ATreadWithinOneMillimetreIsARoot) {
  const StaircaseResult r = SolveStaircase(Floors(0.3005));
  ASSERT_EQ(r.status, StaircaseResult::Status::kRoot);
  EXPECT_NEAR(r.measure_m, 0.30, 1e-12);
  EXPECT_EQ(r.x_lo, r.x_hi);
}

TEST(Staircase, FallingStaircaseGivesTheSameWindow) {
  StaircaseProblem p = Floors(0.31);
  p.measure_m = [](double x) { return kStep_m * std::floor(40.0 - x); };
  p.increasing = false;
  const StaircaseResult r = SolveStaircase(p);
  ASSERT_EQ(r.status, StaircaseResult::Status::kWindow);
  // floor(40 - x) = 10 for x in (29, 30].
  EXPECT_NEAR(r.x_lo, 29.0, 2 * kResolution);
  EXPECT_NEAR(r.x_hi, 30.0, 2 * kResolution);
}

TEST(Staircase, GlitchBesideTheStepIsLeftOutOfTheWindow) {
  // The tread of 10 holds a 0.2-wide strip that reads 11 (two crush patterns alternating).
  StaircaseProblem p = Floors(0.31);
  p.measure_m = [](double x) {
    const double level = (x >= 10.5 && x < 10.7) ? 11.0 : std::floor(x);
    return kStep_m * level;
  };
  const StaircaseResult r = SolveStaircase(p);
  ASSERT_TRUE(r.solved());
  // Whatever part of the tread is reported, every point of it reads within the window.
  for (double x = r.x_lo; x <= r.x_hi; x += 0.01) {
    EXPECT_LE(std::abs(p.measure_m(x) - p.target_m), p.half_window_m) << x;
  }
  EXPECT_LE(std::abs(p.measure_m(r.x) - p.target_m), p.half_window_m);
}

TEST(Staircase, AStepLargerThanTheWindowJumpsOverIt) {
  StaircaseProblem p = Floors(0.31);
  p.measure_m = [](double x) { return 3.0 * kStep_m * std::floor(x / 3.0); };  // 90 mm steps
  p.target_m = 0.315;  // 45 mm from both neighbours 0.27 and 0.36: outside both windows
  const StaircaseResult r = SolveStaircase(p);
  EXPECT_EQ(r.status, StaircaseResult::Status::kJumpsOver);
  EXPECT_FALSE(r.solved());
  EXPECT_NEAR(r.below_m, 0.27, 1e-12);
  EXPECT_NEAR(r.above_m, 0.36, 1e-12);
  // The step at x = 12 is located to the resolution, and the target, halfway up it, is met
  // halfway across it.
  EXPECT_NEAR(r.x_lo, 12.0, 2 * kResolution);
  EXPECT_NEAR(r.x_hi, 12.0, 2 * kResolution);
  const double x = InterpolateWithinStep(r, p.target_m);
  EXPECT_NEAR(x, 0.5 * (r.x_lo + r.x_hi), 1e-12);
  EXPECT_DOUBLE_EQ(InterpolateWithinStep(r, 0.27), r.x_lo);
  EXPECT_DOUBLE_EQ(InterpolateWithinStep(r, 0.40), r.x_hi);  // clamped to the step
}

TEST(Staircase, InterpolationWithinAStepLeavesOtherResultsAlone) {
  const StaircaseResult r = SolveStaircase(Floors(0.31));
  ASSERT_EQ(r.status, StaircaseResult::Status::kWindow);
  EXPECT_EQ(InterpolateWithinStep(r, 0.31), r.x);
}

TEST(Staircase, TargetBeyondTheRangeNamesTheEnd) {
  const StaircaseResult r = SolveStaircase(Floors(5.0));  // needs floor(x) = 166 > 40
  EXPECT_EQ(r.status, StaircaseResult::Status::kAboveRange);
  EXPECT_DOUBLE_EQ(r.x, 40.0);
}

}  // namespace
}  // namespace sideswipe::studies
