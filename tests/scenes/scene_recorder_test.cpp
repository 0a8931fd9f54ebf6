// Verifies the recording of the 3-D scene (scenes/scene_recorder.h): samples at the output rate
// from t = 0, the first one the starting state; accelerations from the recorded velocities that
// obey Newton's third law between the two bodies when the tires are off (the contact's forces
// are equal and opposite, so m_b a_b + m_t a_t = 0 in the inertial frame); the key instants agree
// with the samples; events in time order.
#include "scenes/scene_recorder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic/impact_setup.h"
#include "core/body_velocity.h"
#include "scenes/scene3d_model.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::scenes {
namespace {

using testing::LoadTest;

/// Sample times are multiples of the fixed step, exact up to rounding [s].
constexpr double kTime_s = 1e-9;

TEST(SceneRecorderTest, SamplesAtTheOutputRateFromTheStartingState) {
  for (double hz : {1000.0, 500.0, 250.0}) {
    SCOPED_TRACE(hz);
    const core::Scenario s =
        LoadTest("O3", {"solver.output_hz=" + std::to_string(hz), "solver.end_time_s=0.5"});
    const core::Trajectory t = SimulateScene3d(s);
    EXPECT_EQ(t.model, "scene3d");
    EXPECT_EQ(t.sample_hz, hz);
    ASSERT_GE(t.samples.size(), static_cast<std::size_t>(0.5 * hz));
    for (std::size_t i = 0; i < t.samples.size(); ++i) {
      ASSERT_NEAR(t.samples[i].t_s, static_cast<double>(i) / hz, kTime_s);
    }
    const analytic::ImpactSetup setup = analytic::PlaceVehicles(s);
    const core::VehicleSample& b0 = t.samples.front().bullet;
    EXPECT_NEAR(b0.x_m, setup.bullet.x_m, 1e-9);
    EXPECT_NEAR(b0.u_mps, setup.bullet.u_mps, 1e-9);
    EXPECT_NEAR(t.samples.front().target.u_mps, setup.target.u_mps, 1e-9);
    EXPECT_EQ(t.samples.front().contact.state, core::ContactState::kOpen);
  }
}

TEST(SceneRecorderTest, AccelerationsObeyTheThirdLawWithTiresOff) {
  const core::Scenario s = LoadTest("O3", {"tires.mu=0", "solver.end_time_s=1"});
  const core::Trajectory t = SimulateScene3d(s);
  const double mb = s.bullet.mass_kg, mt = s.target.mass_kg;
  double largest_N = 0.0, largest_residual_N = 0.0;
  int checked = 0;
  for (std::size_t i = 1; i + 1 < t.samples.size(); ++i) {
    const core::Sample& x = t.samples[i];
    const core::PlanarVector ab =
        core::BodyToInertial(x.bullet.psi_rad, x.bullet.ax_mps2, x.bullet.ay_mps2);
    const core::PlanarVector at =
        core::BodyToInertial(x.target.psi_rad, x.target.ax_mps2, x.target.ay_mps2);
    largest_N = std::max(largest_N, std::hypot(mt * at.x, mt * at.y));
    largest_residual_N =
        std::max(largest_residual_N, std::hypot(mb * ab.x + mt * at.x, mb * ab.y + mt * at.y));
    ++checked;
  }
  ASSERT_GT(checked, 500);
  EXPECT_GT(largest_N, 1000.0);  // the contact pushed
  // Central differences of velocities that conserve momentum to round-off: the residual is
  // round-off of the differences, far below a millionth of the contact force.
  EXPECT_LT(largest_residual_N, 1e-6 * largest_N);
}

TEST(SceneRecorderTest, KeyInstantsAgreeWithTheSamplesAndEventsAreInOrder) {
  const core::Scenario s = LoadTest("O3");
  const core::Trajectory t = SimulateScene3d(s);
  double peak_sampled_N = 0.0, min_position_m = 1e9, max_position_m = -1e9;
  int active = 0;
  for (const core::Sample& x : t.samples) {
    if (x.contact.state == core::ContactState::kOpen) continue;
    ++active;
    peak_sampled_N = std::max(peak_sampled_N, x.contact.normal_force_N);
    min_position_m = std::min(min_position_m, x.contact.position_m);
    max_position_m = std::max(max_position_m, x.contact.position_m);
  }
  ASSERT_GT(active, 500);
  // The key instants see every step, the samples every second one: at least the sampled extremes.
  EXPECT_GE(t.key.peak_normal_force_N, peak_sampled_N);
  EXPECT_LT(t.key.peak_normal_force_N, 1.01 * peak_sampled_N);
  EXPECT_LE(t.key.min_position_m, min_position_m);
  EXPECT_GE(t.key.max_position_m, max_position_m);
  EXPECT_GT(t.key.steps, static_cast<int>(t.samples.size()));
  EXPECT_FALSE(t.key.end_reason.empty());
  ASSERT_FALSE(t.events.empty());
  EXPECT_TRUE(std::is_sorted(t.events.begin(), t.events.end(),
                             [](const auto& a, const auto& b) { return a.t_s < b.t_s; }));
}

TEST(SceneRecorderTest, ASecondRunIntoTheSameTrajectoryRecordsTheSame) {
  const core::Scenario s = LoadTest("O3", {"solver.end_time_s=0.5"});
  core::Trajectory t;
  SimulateScene3dInto(s, t);
  const core::Trajectory first = t;
  SimulateScene3dInto(s, t);
  ASSERT_EQ(t.samples.size(), first.samples.size());
  EXPECT_EQ(t.events.size(), first.events.size());
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    ASSERT_EQ(t.samples[i].target.ax_mps2, first.samples[i].target.ax_mps2) << i;
    ASSERT_EQ(t.samples[i].contact.normal_force_N, first.samples[i].contact.normal_force_N) << i;
  }
}

}  // namespace
}  // namespace sideswipe::scenes
