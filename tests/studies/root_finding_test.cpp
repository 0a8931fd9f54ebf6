// Verifies the bracketing + Illinois root finder on functions with known roots: rising and
// falling functions converge to the root within the residual tolerance, a root outside the range
// is reported with the range end and the residual there, a jump in the function collapses the
// bracket instead of looping, and a malformed problem is rejected.
#include "studies/root_finding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sideswipe::studies {
namespace {

/// Residual tolerance of the problems below [f units]; tight so that x is checked closely.
constexpr double kFTolerance = 1e-10;
/// x accuracy that kFTolerance implies for slopes of order one or more [x units].
constexpr double kXAccuracy = 1e-9;

MonotoneRootProblem Problem(std::function<double(double)> f, bool increasing, double guess) {
  MonotoneRootProblem p;
  p.f = std::move(f);
  p.increasing = increasing;
  p.x_min = 0.1;
  p.x_max = 100.0;
  p.x_guess = guess;
  p.f_tolerance = kFTolerance;
  p.x_tolerance = 1e-12;
  return p;
}

TEST(RootFinding, RisingQuadraticConvergesToSqrtTwo) {
  const RootResult r = SolveMonotoneRoot(Problem([](double x) { return x * x - 2.0; }, true, 5.0));
  ASSERT_TRUE(r.converged()) << StatusName(r.status);
  EXPECT_NEAR(r.x, std::sqrt(2.0), kXAccuracy);
  EXPECT_LE(std::abs(r.f), kFTolerance);
}

TEST(RootFinding, FallingFunctionLikeSlidingAgainstStiffness) {
  // f falls as x rises, as the sliding distance does with k: root at x = 2.
  const RootResult r =
      SolveMonotoneRoot(Problem([](double x) { return 1.0 / x - 0.5; }, false, 30.0));
  ASSERT_TRUE(r.converged()) << StatusName(r.status);
  EXPECT_NEAR(r.x, 2.0, kXAccuracy);
}

TEST(RootFinding, IllinoisAvoidsTheStallOfPlainRegulaFalsi) {
  // exp(x) - 10 is strongly convex: plain regula falsi keeps one end and needs hundreds of steps
  // for this tolerance; Illinois needs a few tens at most.
  constexpr int kIllinoisBudget = 30;
  MonotoneRootProblem p = Problem([](double x) { return std::exp(x) - 10.0; }, true, 0.2);
  p.max_evaluations = kIllinoisBudget;
  const RootResult r = SolveMonotoneRoot(p);
  ASSERT_TRUE(r.converged()) << StatusName(r.status) << " after " << r.evaluations;
  EXPECT_NEAR(r.x, std::log(10.0), kXAccuracy);
}

TEST(RootFinding, RootAboveTheRangeNamesTheUpperEnd) {
  const RootResult r = SolveMonotoneRoot(Problem([](double x) { return x - 500.0; }, true, 1.0));
  EXPECT_EQ(r.status, RootResult::Status::kAboveRange);
  EXPECT_DOUBLE_EQ(r.x, 100.0);
  EXPECT_DOUBLE_EQ(r.f, -400.0);
}

TEST(RootFinding, RootBelowTheRangeNamesTheLowerEnd) {
  const RootResult r = SolveMonotoneRoot(Problem([](double x) { return x - 0.01; }, true, 10.0));
  EXPECT_EQ(r.status, RootResult::Status::kBelowRange);
  EXPECT_DOUBLE_EQ(r.x, 0.1);
  EXPECT_NEAR(r.f, 0.09, 1e-15);
}

TEST(RootFinding, JumpAcrossZeroCollapsesTheBracket) {
  MonotoneRootProblem p = Problem([](double x) { return x < 3.0 ? -1.0 : 1.0; }, true, 1.0);
  p.x_tolerance = 1e-6;
  const RootResult r = SolveMonotoneRoot(p);
  EXPECT_EQ(r.status, RootResult::Status::kBracketCollapsed);
  EXPECT_NEAR(r.x, 3.0, 1e-5);
}

TEST(RootFinding, RejectsMalformedProblems) {
  MonotoneRootProblem p = Problem([](double x) { return x; }, true, 1.0);
  p.x_min = 0.0;
  EXPECT_THROW(SolveMonotoneRoot(p), std::invalid_argument);
  p = Problem([](double x) { return x; }, true, 1.0);
  p.f_tolerance = 0.0;
  EXPECT_THROW(SolveMonotoneRoot(p), std::invalid_argument);
  p = Problem(nullptr, true, 1.0);
  EXPECT_THROW(SolveMonotoneRoot(p), std::invalid_argument);
}

}  // namespace
}  // namespace sideswipe::studies
