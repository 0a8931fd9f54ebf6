// The cross-validation of the scene3d model against the planar spring model (rigid mode, the same
// scene and k; docs/model.md "Cross-validation"): how far apart the two may be, relative to the
// planar value. The one place these live: the scenes tests and the report's cross-validation table
// both read them.
#pragma once

#include <cmath>

namespace sideswipe::scenes {

/// Relative tolerances of scene3d against planar [-].
struct CrossValidationTolerances {
  double peak_ax = 0.05;               ///< Peak target a_x, filtered.
  double delta_v = 0.03;               ///< Delta-V of each vehicle.
  double sliding_distance = 0.05;      ///< Sliding distance.
  double common_velocity_time = 0.10;  ///< Time to common velocity.
};

inline constexpr CrossValidationTolerances kCrossValidation{};

/// Tolerances of the planar body roll (analytic/body_roll.h) against the 3-D scene in suspension
/// mode, the same scene and k (issue 16; docs/body-roll.md): relative to the 3-D value, except the
/// trace drop.
struct RollCrossValidationTolerances {
  double peak_ax = 0.05;               ///< Peak target a_x, filtered.
  double peak_roll = 0.10;             ///< Peak target roll.
  double common_velocity_time = 0.05;  ///< Time to common velocity.
  double sliding_distance = 0.05;      ///< Sliding distance.
  double trace_drop_m = 0.003;         ///< Largest trace drop, absolute [m].
};

inline constexpr RollCrossValidationTolerances kRollCrossValidation{};

/// |scene3d - planar| / |planar| [-].
inline double RelativeDifference(double planar, double scene3d) {
  return std::abs(scene3d - planar) / std::abs(planar);
}

}  // namespace sideswipe::scenes
