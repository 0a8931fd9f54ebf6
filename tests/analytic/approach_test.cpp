// Verifies the approach (analytic/approach.h, docs/model.md "The approach"): driving straight it is
// the stated placement moved back along the velocity; rolling resistance and braking before the
// contact start the car faster by exactly what they take off; a steered lane change arrives at the
// stated pose and speed and hands its yaw rate to the contact run; without inputs before the
// contact the contact run is the one that starts at first contact; an approach through the other
// car and inputs before the start of the run are refused.
#include "analytic/approach.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "analytic/impact_setup.h"
#include "analytic/planar_model.h"
#include "core/body_velocity.h"
#include "core/errors.h"
#include "core/scenario_loader.h"
#include "core/units.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using testing::LoadTest;
constexpr double kG = core::units::kG_mps2;
/// The root finder's accepted end-speed residual (approach.cpp) with room for the integrator's
/// 1e-7 relative error over the run [m/s].
constexpr double kSpeedTolerance_mps = 2e-5;

core::Scenario LaneChange(std::vector<std::string> set) {
  return core::LoadScenario(
      std::string(SIDESWIPE_SOURCE_DIR) + "/data/cases/lane_change_f150_corolla.toml", set);
}

TEST(Approach, StraightIsTheStatedPlacementMovedBackAlongTheVelocity) {
  // O3 on the paper's tires, no driver: nothing acts before the contact, so the bullet moved
  // in a straight line at its stated velocity for the whole second.
  const core::Scenario s = LoadTest("O3", {"solver.start_before_contact_s=1.0"});
  const ImpactSetup placed = PlaceVehicles(s);
  EXPECT_FALSE(InputsBeforeContact(s));
  const Approach a = ApproachToContact(s, /*want_samples=*/true);
  ASSERT_EQ(a.samples.size(), 1000u);  // 1 s at 1000 Hz, t = -1 up to -0.001 s
  EXPECT_DOUBLE_EQ(a.samples.front().t_s, -1.0);
  EXPECT_NEAR(a.samples.back().t_s, -0.001, 1e-12);
  const core::VehicleSample& b0 = a.samples.front().bullet;
  const double u = placed.bullet.u_mps, psi = placed.bullet.psi_rad;
  // Constant velocity is integrated exactly: round-off only.
  EXPECT_NEAR(b0.x_m, placed.bullet.x_m - u * std::cos(psi), 1e-9);
  EXPECT_NEAR(b0.y_m, placed.bullet.y_m - u * std::sin(psi), 1e-9);
  EXPECT_NEAR(b0.psi_rad, psi, 1e-12);
  EXPECT_NEAR(b0.u_mps, u, 1e-12);
  // The parked target stays where it is.
  EXPECT_NEAR(a.samples.front().target.x_m, placed.target.x_m, 1e-12);
  // The contact starts from the stated placement, unchanged.
  EXPECT_EQ(a.start.bullet.v_mps, 0.0);
  EXPECT_EQ(a.start.bullet.r_radps, 0.0);
}

TEST(Approach, CoastingCarStartsFasterByItsRollingResistance) {
  // A run to rest gives coasting cars rolling resistance c_rr = 0.012: the bullet lost
  // c_rr g T = 0.1766 m/s over the 1.5 s before the contact.
  const core::Scenario s =
      LoadTest("O3", {"solver.run_to_rest=true", "solver.start_before_contact_s=1.5"});
  const Approach a = ApproachToContact(s, true);
  const double u_contact = PlaceVehicles(s).bullet.u_mps;
  EXPECT_NEAR(a.samples.front().bullet.u_mps, u_contact + 0.012 * kG * 1.5, kSpeedTolerance_mps);
}

TEST(Approach, BrakingBeforeContactStartsFasterByTheDemand) {
  // The bullet braked at 0.2 g (below its tires' 0.6) from 1.0 s before the contact: it started
  // 0.2 g * 1.0 s = 1.961 m/s faster, and it reaches the contact at exactly the stated speed.
  const core::Scenario s =
      LoadTest("O3", {"solver.start_before_contact_s=1.5", "bullet.driver.brake_g=0.2",
                      "bullet.driver.start_s=-1.0"});
  EXPECT_TRUE(InputsBeforeContact(s));
  const Approach a = ApproachToContact(s, true);
  const double u_contact = PlaceVehicles(s).bullet.u_mps;
  EXPECT_NEAR(a.samples.front().bullet.u_mps, u_contact + 0.2 * kG * 1.0, kSpeedTolerance_mps);
  EXPECT_NEAR(a.samples.back().bullet.u_mps, u_contact + 0.2 * kG * 0.001, kSpeedTolerance_mps);
  EXPECT_EQ(a.start.bullet.u_mps, u_contact);
  // Without samples the same start is found (studies that keep only the summary).
  const Approach quiet = ApproachToContact(s, false);
  EXPECT_TRUE(quiet.samples.empty());
  EXPECT_EQ(quiet.start.bullet.u_mps, a.start.bullet.u_mps);
  EXPECT_EQ(quiet.start.bullet.r_radps, a.start.bullet.r_radps);
}

TEST(Approach, SteeredLaneChangeArrivesAtTheStatedPoseWithItsYawRate) {
  // The F-150 steers right 1.0 deg for most of the approach and back to straight at the contact.
  const core::Scenario s = LaneChange(
      {"bullet.driver.steer_deg_table=[[-1.5, 0.0], [-1.2, 1.0], [-0.3, 1.0], [0.0, 0.0], "
       "[0.5, 0.0], [1.0, -3.0], [2.0, 0.0]]"});
  EXPECT_TRUE(InputsBeforeContact(s));
  const ImpactSetup placed = PlaceVehicles(s);
  const Approach a = ApproachToContact(s, true);
  ASSERT_EQ(a.samples.size(), 1500u);
  // The last sample, 1 ms before the contact, carried on by its velocity lands on the stated
  // pose: the rest is half the acceleration times (1 ms)^2 and the end-speed tolerance.
  const core::VehicleSample& last = a.samples.back().bullet;
  const core::PlanarVector vel = core::BodyToInertial(last.psi_rad, last.u_mps, last.v_mps);
  EXPECT_NEAR(last.x_m + 0.001 * vel.x, placed.bullet.x_m, 1e-4);
  EXPECT_NEAR(last.y_m + 0.001 * vel.y, placed.bullet.y_m, 1e-4);
  EXPECT_NEAR(last.psi_rad + 0.001 * last.r_radps, placed.bullet.psi_rad, 1e-6);
  EXPECT_NEAR(last.u_mps, placed.bullet.u_mps, 1e-3);
  // The lane change turned it: it started headed more to the left than at the contact, and it
  // arrives still turning right, which the contact run starts with.
  EXPECT_LT(a.samples.front().bullet.psi_rad, placed.bullet.psi_rad - 0.02);
  EXPECT_GT(a.start.bullet.r_radps, 1e-3);
  EXPECT_NEAR(a.start.bullet.r_radps, last.r_radps, 2e-3);
  // Brush tires: the front tire arrives deflected.
  EXPECT_NE(a.start.compliance_state[4], 0.0);
  core::Trajectory t;
  SimulatePlanarFromInto(s, a.start, {}, t);
  EXPECT_EQ(t.samples.front().bullet.r_radps, a.start.bullet.r_radps);
  EXPECT_EQ(t.samples.front().bullet.x_m, placed.bullet.x_m);
}

TEST(Approach, WithoutInputsBeforeContactTheContactRunIsUnchanged) {
  // The overtaking case's approach: both cars coast straight, so the contact starts from the
  // stated placement and the run after it is the one without an approach, to the last bit.
  const core::Scenario with = core::LoadScenario(
      std::string(SIDESWIPE_SOURCE_DIR) + "/data/cases/overtaking_camry_civic.toml",
      {"solver.start_before_contact_s=1.5"});
  core::Scenario without = with;
  without.solver.start_before_contact_s = 0.0;
  core::Trajectory a, b;
  SimulatePlanarFromInto(with, ApproachToContact(with, true).start, {}, a);
  SimulatePlanarInto(without, {}, b);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_EQ(a.samples.back().target.x_m, b.samples.back().target.x_m);
  EXPECT_EQ(a.samples.back().bullet.psi_rad, b.samples.back().bullet.psi_rad);
}

TEST(Approach, ThroughTheOtherCarIsRefused) {
  // A swerve right and back that puts the F-150's side into the Corolla a second before the
  // stated first contact.
  const core::Scenario s =
      LaneChange({"bullet.driver.steer_deg_table=[[-1.5, -8.0], [-0.8, 8.0], [0.0, 0.0]]"});
  try {
    ApproachToContact(s, false);
    FAIL() << "an approach through the target was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("solver.start_before_contact_s"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos);
  }
}

TEST(Approach, InputsBeforeTheStartOfTheRunAreRefused) {
  EXPECT_THROW(LaneChange({"bullet.driver.start_s=-2.0"}), core::InputError);
  EXPECT_THROW(LaneChange({"bullet.driver.steer_deg_table=[[-1.6, 0.0], [0.0, 1.0]]"}),
               core::InputError);
  // The same inputs inside a longer approach are taken.
  EXPECT_NO_THROW(LaneChange({"solver.start_before_contact_s=2.0", "bullet.driver.start_s=-2.0"}));
  // The paper's tests start at first contact: any input before it is outside their run.
  EXPECT_THROW(LoadTest("O3", {"bullet.driver.brake_g=0.2", "bullet.driver.start_s=-0.5"}),
               core::InputError);
}

}  // namespace
}  // namespace sideswipe::analytic
