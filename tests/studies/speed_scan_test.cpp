// Verifies the damage scan and its density (studies/speed_scan.h): the trapezoid integral and the
// interpolant of a piecewise-linear density, draws that invert its cumulative, and the quadrature
// of a Gaussian likelihood over a damage that is not monotone in speed: with four roots it matches
// the sum over the roots of sd sqrt(2 pi) / |d damage / d v| (what a root solve would weigh, had it
// found every root), and at a fold, where two roots merge and that sum diverges, it matches the
// fold's own finite integral.
#include "studies/speed_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace sideswipe::studies {
namespace {

/// A damage that rises and falls with speed: 1 + 0.5 sin(v) [m], v in [m/s].
double WavyDamage_m(double v_mps) { return 1.0 + 0.5 * std::sin(v_mps); }

/// The damage's sd in these tests [m]: narrow against the wave's 0.5 m amplitude, so that each
/// root's likelihood is a clean Gaussian in speed.
constexpr double kSd_m = 0.01;

SpeedScanSettings Settings() {
  SpeedScanSettings s;
  s.intervals = 10;  // 1 m/s base steps on [0, 10] m/s
  s.min_step_mps = 1e-4;
  s.refine_m = kSd_m;
  s.reach_m = 2.0 * kSd_m;
  return s;
}

/// The trapezoid integral over the scan of exp(-z^2 / 2), z = (damage - target) / sd [m/s].
double LikelihoodIntegral(double target_m, int* points) {
  const std::vector<ScanPoint> scan = ScanDamage(WavyDamage_m, 0.0, 10.0, target_m, Settings());
  std::vector<double> v, f;
  for (const ScanPoint& p : scan) {
    v.push_back(p.speed_mps);
    const double z = (p.damage_m - target_m) / kSd_m;
    f.push_back(std::exp(-0.5 * z * z));
  }
  *points = static_cast<int>(scan.size());
  return ScanDensity(v, f).Integral();
}

TEST(ScanDensity, TrapezoidIntegralAndInterpolation) {
  const ScanDensity d({0.0, 1.0, 3.0}, {0.0, 2.0, 2.0});
  EXPECT_DOUBLE_EQ(d.Integral(), 1.0 + 4.0);
  EXPECT_DOUBLE_EQ(d.At(0.5), 1.0);
  EXPECT_DOUBLE_EQ(d.At(2.0), 2.0);
  EXPECT_DOUBLE_EQ(d.At(3.5), 0.0) << "outside the range";
}

TEST(ScanDensity, DrawInvertsTheCumulative) {
  // A rising then falling density: the cumulative of the interpolant at the drawn speed is u.
  const ScanDensity d({0.0, 1.0, 2.5, 4.0}, {0.5, 3.0, 1.0, 0.0});
  // Exact to round-off: the inverse of a quadratic per interval, in closed form [-].
  constexpr double kRoundOff = 1e-12;
  for (const double u : {0.0, 0.05, 0.3, 0.5, 0.77, 0.999}) {
    const double v = d.Draw(u);
    double mass = 0.0;  // the interpolant's integral from 0 to v, by a fine midpoint rule
    const int n = 200000;
    for (int i = 0; i < n; ++i) mass += d.At((i + 0.5) * v / n) * v / n;
    EXPECT_NEAR(mass / d.Integral(), u, 1e-6 + kRoundOff) << "u " << u << " v " << v;
  }
}

TEST(SpeedScan, QuadratureMatchesEveryRootOfANonMonotoneDamage) {
  // 1.2 m of damage: sin v = 0.4 at four speeds in [0, 10] m/s, each with |d damage / d v| =
  // 0.5 sqrt(1 - 0.16).
  const double slope_s = 0.5 * std::sqrt(1.0 - 0.16);
  const double expected_mps = 4.0 * kSd_m * std::sqrt(2.0 * std::numbers::pi) / slope_s;
  int points = 0;
  const double integral_mps = LikelihoodIntegral(1.2, &points);
  // The Laplace sum is exact up to (sd / slope)^2 terms of the sine's curvature (below 1e-3); the
  // trapezoid on points no more than one sd of damage apart adds less than 1 % [-].
  constexpr double kRelativeTolerance = 0.01;
  EXPECT_NEAR(integral_mps, expected_mps, kRelativeTolerance * expected_mps) << points << " points";
  // One root alone (what a monotone solve finds) carries a quarter of it.
  EXPECT_GT(integral_mps, 3.5 * expected_mps / 4.0);
}

TEST(SpeedScan, QuadratureHoldsAtAFoldWhereTwoRootsMerge) {
  // 1.5 m of damage is the wave's crest, at v = pi / 2 and 5 pi / 2: there d damage / d v = 0
  // and a root's weight sd sqrt(2 pi) / |slope| diverges. Near a crest damage - 1.5 = -u^2 / 4,
  // so each crest gives the integral of exp(-u^4 / (32 sd^2)) du = 2 Gamma(5/4) (32 sd^2)^(1/4).
  const double per_crest_mps = 2.0 * std::tgamma(1.25) * std::pow(32.0 * kSd_m * kSd_m, 0.25);
  int points = 0;
  const double integral_mps = LikelihoodIntegral(1.5, &points);
  // The sine's u^4 / 48 term shifts each crest's integral by about 0.3 %; the scan halves its
  // intervals until neighbours differ by one sd of damage, which leaves a few points across the
  // crest's flat top, a trapezoid error of a few per cent [-].
  constexpr double kRelativeTolerance = 0.05;
  EXPECT_NEAR(integral_mps, 2.0 * per_crest_mps, kRelativeTolerance * 2.0 * per_crest_mps)
      << points << " points";
}

TEST(SpeedScan, FarFromTheMeasuredValueTheGridStaysCoarse) {
  // 3 m of damage is beyond the wave (at most 1.5 m): no interval is within reach of it.
  const std::vector<ScanPoint> scan = ScanDamage(WavyDamage_m, 0.0, 10.0, 3.0, Settings());
  EXPECT_EQ(scan.size(), 11u);
  EXPECT_DOUBLE_EQ(scan.front().speed_mps, 0.0);
  EXPECT_DOUBLE_EQ(scan.back().speed_mps, 10.0);
}

}  // namespace
}  // namespace sideswipe::studies
