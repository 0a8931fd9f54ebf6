// Verifies the run to rest (docs/model.md "Run to rest"): a braked car alone stops where
// u^2/(2a) puts it, and its rest pose and time are the summary's; a road-speed sideswipe with
// both cars braking after a reaction time ends with both at rest, each rest pose the car's last;
// coasting cars that cannot stop within the rest time limit end with "time limit" and no rest; the
// accelerometers' contact time delta_t_s of every staged test is positive and within the run.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analytic/impact_setup.h"
#include "analytic/planar_model.h"
#include "core/scenario_loader.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using testing::LoadTest;
constexpr double kG = core::units::kG_mps2;

core::Scenario Overtaking(std::vector<std::string> set) {
  set.push_back("tires.model=brush");
  set.push_back("solver.run_to_rest=true");
  return core::LoadScenario(
      std::string(SIDESWIPE_SOURCE_DIR) + "/data/cases/overtaking_camry_civic.toml", set);
}

TEST(RunToRest, BrakedCarStopsAtTheStoppingDistance) {
  // The target alone at 20 m/s braked at 0.5 g from t = 0, below its tires' 0.6 g: it stops after
  // u^2/(2a) = 40.77 m and u/a = 4.08 s.
  for (const char* tires : {"tires.model=coulomb", "tires.model=brush"}) {
    SCOPED_TRACE(tires);
    const core::Scenario s =
        LoadTest("O3", {tires, "solver.run_to_rest=true", "impact.target_speed_kph=72",
                        "impact.approach_speed_kph=75", "target.driver.brake_g=0.5"});
    core::Trajectory t;
    PlanarOptions alone;  // each car on its own tires: the other is a bystander it may cross
    alone.refuse_second_contacts = false;
    SimulatePlanarFreeInto(s, PlaceVehicles(s), alone, t);
    ASSERT_TRUE(t.key.rest[1].has_value()) << t.key.end_reason;
    const core::RestPose& rest = *t.key.rest[1];
    const double a = 0.5 * kG, u = 20.0;
    const double travel_m = std::hypot(rest.x_m - t.samples.front().target.x_m,
                                       rest.y_m - t.samples.front().target.y_m);
    // Event location to 1e-10 s and the integrator's 1e-7 relative tolerance: 1e-6 relative.
    EXPECT_NEAR(travel_m, u * u / (2.0 * a), 1e-6 * travel_m);
    EXPECT_NEAR(rest.t_s, u / a, 1e-6 * rest.t_s);
    EXPECT_NEAR(rest.psi_rad, t.samples.front().target.psi_rad, 1e-9);  // straight, no yaw
  }
}

TEST(RunToRest, RoadSpeedSideswipeWithBrakingEndsWithBothAtRest) {
  const core::Scenario s = Overtaking({"target.driver.brake_g=0.5", "target.driver.start_s=1.0",
                                       "bullet.driver.brake_g=0.6", "bullet.driver.start_s=1.2"});
  const core::Trajectory t = SimulatePlanar(s);
  const core::Summary sum = core::Summarize(t, s);
  EXPECT_EQ(sum.end_reason, "both vehicles at rest");
  ASSERT_TRUE(sum.bullet.rest.has_value());
  ASSERT_TRUE(sum.target.rest.has_value());
  const double sample_s = 1.0 / s.solver.output_hz;
  for (const core::VehicleSummary* v : {&sum.bullet, &sum.target}) {
    // The summary's final pose is the last sample's, up to one sample before the run's end: at
    // most 1 cm/s for 1 ms away from the rest pose.
    EXPECT_NEAR(v->rest->x_m, v->final_x_m, 0.01 * sample_s);
    EXPECT_NEAR(v->rest->y_m, v->final_y_m, 0.01 * sample_s);
    EXPECT_LE(v->rest->t_s, sum.end_time_s + sample_s);
    EXPECT_GT(v->rest->t_s, 1.0);  // not before the brakes came on
    EXPECT_LT(v->final_speed_mps, 0.01 + 1e-12);
  }
  // From 56 and 50 km/h at about 0.5 g, neither car stops within 1 s of braking (2.2 s at
  // 0.5 g from 50 km/h) nor runs on for more than twice its stopping time.
  EXPECT_GT(sum.target.rest->t_s, 1.0 + 2.0);
  EXPECT_LT(sum.target.rest->t_s, 1.0 + 2.0 * 2.9);
}

TEST(RunToRest, CoastingCarsEndAtTheTimeLimitWithNoRest) {
  // Against 0.012 g of rolling resistance a car at 50 km/h coasts for about 2 minutes. The contact
  // on the front door (0.5 m ahead of the Civic's CG, not the case's rear door) lets the cars part
  // after their second contacts; on the rear door they rub side by side to the end time.
  const core::Scenario s =
      Overtaking({"solver.rest_time_limit_s=5", "impact.contact_point_x_m=0.5"});
  const core::Trajectory t = SimulatePlanar(s);
  const core::Summary sum = core::Summarize(t, s);
  EXPECT_EQ(sum.end_reason, "time limit");
  EXPECT_FALSE(sum.bullet.rest.has_value());
  EXPECT_FALSE(sum.target.rest.has_value());
  ASSERT_TRUE(t.key.separated);
  EXPECT_NEAR(sum.end_time_s, t.key.separation_t_s + 5.0, 1.0 / s.solver.output_hz);
  // Rolling resistance slowed them after the contact: 0.012 g over 5 s is 0.59 m/s.
  const core::Sample& parted =
      t.samples.at(static_cast<std::size_t>(t.key.separation_t_s * s.solver.output_hz));
  const double parted_mps = std::hypot(parted.target.u_mps, parted.target.v_mps);
  EXPECT_LT(sum.target.final_speed_mps, parted_mps - 0.9 * 0.012 * kG * 5.0);
}

TEST(RunToRest, DeltaTIsPositiveAndWithinTheRun) {
  for (const std::string& id : testing::kStagedTests) {
    SCOPED_TRACE(id);
    const core::Scenario s = LoadTest(id);
    const core::Trajectory t = SimulatePlanar(s);
    const core::Summary sum = core::Summarize(t, s);
    EXPECT_GT(sum.contact.delta_t_s, 0.0);
    EXPECT_LE(sum.contact.delta_t_s, sum.end_time_s);
  }
}

}  // namespace
}  // namespace sideswipe::analytic
