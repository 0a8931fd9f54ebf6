// Shared by the scenes tests: one scene through the planar model and the Bullet scene (rigid
// mode), the issue-5 tolerances and their check.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/planar_model.h"
#include "core/scenario.h"
#include "core/trajectory_summary.h"
#include "scenes/bullet_model.h"

namespace sideswipe::scenes {

/// Issue 5 cross-validation tolerances (relative, Bullet against planar) [-].
inline constexpr double kPeakAxTolerance = 0.05;          ///< peak target a_x, 40 Hz filtered
inline constexpr double kDeltaVTolerance = 0.03;          ///< delta-V of each vehicle
inline constexpr double kSlidingTolerance = 0.05;         ///< sliding distance
inline constexpr double kCommonVelocityTolerance = 0.10;  ///< time to common velocity

struct CrossValidation {
  core::Summary planar;
  core::Summary bullet;
};

inline CrossValidation CrossValidate(const core::Scenario& s) {
  return {core::Summarize(analytic::SimulatePlanar(s), s), core::Summarize(SimulateBullet(s), s)};
}

inline double Relative(double planar, double bullet) {
  return std::abs(bullet - planar) / std::abs(planar);
}

inline void ExpectWithinTolerances(const CrossValidation& cv) {
  EXPECT_LT(Relative(cv.planar.target.peak_ax_mps2, cv.bullet.target.peak_ax_mps2),
            kPeakAxTolerance);
  EXPECT_LT(Relative(cv.planar.target.delta_v_mps, cv.bullet.target.delta_v_mps), kDeltaVTolerance);
  EXPECT_LT(Relative(cv.planar.bullet.delta_v_mps, cv.bullet.bullet.delta_v_mps), kDeltaVTolerance);
  EXPECT_LT(Relative(cv.planar.contact.sliding_distance_m, cv.bullet.contact.sliding_distance_m),
            kSlidingTolerance);
  EXPECT_LT(Relative(cv.planar.contact.time_to_common_velocity_s,
                     cv.bullet.contact.time_to_common_velocity_s),
            kCommonVelocityTolerance);
  EXPECT_TRUE(cv.bullet.contact.reached_common_velocity);
}

}  // namespace sideswipe::scenes
