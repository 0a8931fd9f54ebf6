// Shared by the scenes tests: one scene through the planar model and the scene3d model (rigid
// mode) and the check against scenes/cross_validation_tolerances.h.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/planar_model.h"
#include "core/scenario.h"
#include "core/trajectory_summary.h"
#include "scenes/cross_validation_tolerances.h"
#include "scenes/scene3d_model.h"

namespace sideswipe::scenes {

struct CrossValidation {
  core::Summary planar;
  core::Summary scene3d;
};

inline CrossValidation CrossValidate(const core::Scenario& s) {
  return {core::Summarize(analytic::SimulatePlanar(s), s), core::Summarize(SimulateScene3d(s), s)};
}

inline void ExpectWithinTolerances(const CrossValidation& cv) {
  EXPECT_LT(RelativeDifference(cv.planar.target.peak_ax_mps2, cv.scene3d.target.peak_ax_mps2),
            kCrossValidation.peak_ax);
  EXPECT_LT(RelativeDifference(cv.planar.target.delta_v_mps, cv.scene3d.target.delta_v_mps),
            kCrossValidation.delta_v);
  EXPECT_LT(RelativeDifference(cv.planar.bullet.delta_v_mps, cv.scene3d.bullet.delta_v_mps),
            kCrossValidation.delta_v);
  EXPECT_LT(RelativeDifference(cv.planar.contact.sliding_distance_m,
                               cv.scene3d.contact.sliding_distance_m),
            kCrossValidation.sliding_distance);
  EXPECT_LT(RelativeDifference(cv.planar.contact.time_to_common_velocity_s,
                               cv.scene3d.contact.time_to_common_velocity_s),
            kCrossValidation.common_velocity_time);
  EXPECT_TRUE(cv.scene3d.contact.reached_common_velocity);
}

}  // namespace sideswipe::scenes
