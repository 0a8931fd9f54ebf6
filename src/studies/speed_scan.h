// The damage measure scanned against the approach speed, and the density over speed built from it
// (docs/reconstruction.md "Quadrature on a speed scan"; issue 25). The damage need not rise with
// speed: a slower striker merging beside the struck car can give less damage at a higher speed,
// so a draw may have several roots, and two of them merge at a fold where d damage / d v = 0.
// Instead of solving for a root, the posterior evaluates the integrand
//   f(v) = prior(v) * L(damage(v))
// at every point of a scan over the prior's whole range and integrates it by the trapezoid rule.
//
// The scan: a uniform grid of `intervals` intervals, then each interval whose ends' damage differ
// by more than `refine_m` (the damage's sd) is halved, recursively, down to `min_step_mps`, where
// the measured value could lie within the interval's reach (its ends' damage range widened by
// `reach_m` and by the change across it, so a bulge between the ends is not ruled out). An
// interval far from the measured value is left coarse: its likelihood is nil at either end.
//
// ScanDensity is the piecewise-linear interpolant of f on the scan's points: its integral (the
// trapezoid rule), its value anywhere in the range, and draws from it by the inverse of its
// cumulative (exact for a piecewise-linear density: a quadratic per interval).
#pragma once

#include <functional>
#include <vector>

namespace sideswipe::studies {

/// Settings of a damage scan.
struct SpeedScanSettings {
  /// Intervals of the base grid, >= 1 (a grid of half as many, with the threshold and smallest
  /// step doubled, gives a subset of this one's points: the half-resolution check).
  int intervals = 0;
  double min_step_mps = 0.0;  ///< Refinement stops at intervals this narrow [m/s], > 0.
  double refine_m = 0.0;      ///< An interval whose damage changes more than this is halved [m].
  double reach_m = 0.0;       ///< ... when the measured value lies within this of it [m], >= 0.
  int max_points = 4000;      ///< Largest number of runs of one scan, >= 2.
  /// Throws std::invalid_argument when a setting is out of its range.
  void Validate() const;
};

/// One point of a scan.
struct ScanPoint {
  double speed_mps = 0.0;  ///< Approach speed [m/s].
  double damage_m = 0.0;   ///< The model's damage measure there [m].
};

/// Scans `damage_m(v)` on [lo_mps, hi_mps] (lo < hi) for the measured value `target_m`; the
/// points come sorted by speed, both ends included.
std::vector<ScanPoint> ScanDamage(const std::function<double(double)>& damage_m, double lo_mps,
                                  double hi_mps, double target_m, const SpeedScanSettings& s);

/// A piecewise-linear density on the scan's speeds, from the integrand's value at each.
class ScanDensity {
 public:
  /// `speeds_mps` strictly increasing, `values` >= 0 and finite, the same size (>= 2).
  ScanDensity(std::vector<double> speeds_mps, std::vector<double> values);
  /// The trapezoid rule's integral [value unit * m/s].
  double Integral() const { return cumulative_.back(); }
  /// The linear interpolant at `v_mps` (0 outside the range).
  double At(double v_mps) const;
  /// The speed at which the interpolant's cumulative share is `u` in [0, 1) [m/s]; needs a
  /// positive integral.
  double Draw(double u) const;

 private:
  std::vector<double> v_;
  std::vector<double> f_;
  std::vector<double> cumulative_;  ///< Integral from v_[0] to v_[i].
};

}  // namespace sideswipe::studies
