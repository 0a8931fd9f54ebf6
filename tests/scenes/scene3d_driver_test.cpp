// Verifies the driver inputs in the 3-D scene's own wheel-force solve
// (scenes/lateral_tire_solver.h, docs/driver-inputs.md): a braked target (O6 at 0.15 g, pushed into
// sliding) agrees with the planar model within the cross-validation tolerances
// (scenes/cross_validation_tolerances.h); a target held by its brakes (O3 at 0.5 g) stays where it
// is; a drive force accelerates a car at F/m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "tests/scenes/cross_validation.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::scenes {
namespace {

using testing::LoadTest;

TEST(Scene3dDriverTest, BrakedTargetMatchesThePlanarModel) {
  const core::Scenario s = LoadTest("O6", {"target.driver.brake_g=0.15"});
  const CrossValidation cv = CrossValidate(s);
  ExpectWithinTolerances(cv);
  // The brakes show: the free target gains more delta-V in both models.
  const core::Scenario free = LoadTest("O6");
  const core::Summary free3d = core::Summarize(SimulateScene3d(free), free);
  EXPECT_LT(cv.scene3d.target.delta_v_mps, free3d.target.delta_v_mps);
}

TEST(Scene3dDriverTest, TargetHeldByItsBrakesStaysPut) {
  const core::Scenario s = LoadTest("O3", {"target.driver.brake_g=0.5"});
  const core::Trajectory t = SimulateScene3d(s);
  // The raycast suspension's jitter and the regularised stick allow a creep far below 1 mm.
  double travel_m = 0.0;
  for (const core::Sample& sample : t.samples) {
    travel_m = std::max(travel_m, std::abs(sample.target.x_m));
  }
  EXPECT_LT(travel_m, 1e-3);
}

TEST(Scene3dDriverTest, DriveForceGivesFOverM) {
  // The target alone for its first 20 ms: the contact force is still small at O3's first
  // contact; compare against the free run, which it adds F/m to.
  const double drive_N = 3000.0;
  const core::Scenario free = LoadTest("O3");
  const core::Scenario driven = LoadTest("O3", {"target.driver.drive_force_N=3000"});
  const core::Trajectory a = SimulateScene3d(free), b = SimulateScene3d(driven);
  const std::size_t i = 10;  // 10 ms
  // Central differences of the recorded speeds: within 5 %.
  EXPECT_NEAR(b.samples[i].target.ax_mps2 - a.samples[i].target.ax_mps2,
              drive_N / free.target.mass_kg, 0.05 * drive_N / free.target.mass_kg);
}

}  // namespace
}  // namespace sideswipe::scenes
