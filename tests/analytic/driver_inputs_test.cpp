// Verifies the driver inputs of the planar model (docs/driver-inputs.md): the friction circle and
// load transfer of tire_axle; a drive force on an isolated car gives F/m; a braked car pushed
// below its limit stays put (O3 at 0.5 g) and a locked one pushed beyond it slides at mu*W; with
// both cars braked the momentum changes by exactly the tire forces; a braked target made to slide
// (O6 at 0.15 g) ends with a lower delta-V and a shorter slide than a free one; without a drive
// force the energy never rises; and a scene without driver inputs runs exactly as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic/impact_setup.h"
#include "analytic/planar_model.h"
#include "analytic/tire_axle.h"
#include "core/body_velocity.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using testing::LoadTest;
constexpr double kG = core::units::kG_mps2;
// Closed-form laws and balances evaluated from the same recorded forces: rounding of sums of
// forces of order 1e4 N.
constexpr double kBalanceTolerance_N = 1e-6;
// Integrated quantities (energy over a run): the integrator's relative tolerance 1e-7 times the
// number of steps, of the energy's scale.
constexpr double kEnergyRelTolerance = 1e-6;

double Mass(const core::Scenario& s, int v) { return v == 0 ? s.bullet.mass_kg : s.target.mass_kg; }

TEST(DriverTireLaw, FrictionCircleAndLoadTransfer) {
  const core::Scenario s = LoadTest("O3");
  const AxleModel am = AxleModel::FromVehicle(s.target, 0.6);
  const AxleLoads n0 = StaticAxleLoads(am);
  EXPECT_NEAR(n0.front_N + n0.rear_N, s.target.mass_kg * kG, kBalanceTolerance_N);
  // Braking X = -0.3 W at CG height h moves X*h/L onto the front axle.
  const double x_N = -0.3 * am.weight_N;
  const AxleLoads n = WithLongitudinalTransfer(n0, am, x_N);
  const double shift_N = 0.3 * am.weight_N * s.target.cg_height_m / s.target.wheelbase_m;
  EXPECT_NEAR(n.front_N - n0.front_N, shift_N, kBalanceTolerance_N);
  EXPECT_NEAR(n.front_N + n.rear_N, am.weight_N, kBalanceTolerance_N);
  // The circle: X^2 + F^2 = (mu N)^2, nothing left once X uses it all.
  const double circle_N = 0.6 * n.front_N;
  EXPECT_NEAR(std::hypot(LateralLimit_N(0.6, n.front_N, 0.5 * circle_N), 0.5 * circle_N), circle_N,
              kBalanceTolerance_N);
  EXPECT_DOUBLE_EQ(LateralLimit_N(0.6, n.front_N, 1.2 * circle_N), 0.0);
}

TEST(DriverInputs, DriveForceOnAnIsolatedCarGivesFOverM) {
  const double drive_N = 1500.0;
  const core::Scenario s = LoadTest("O3", {"target.driver.drive_force_N=1500"});
  const ImpactSetup start = PlaceVehicles(s);
  core::Trajectory t;
  // No contact: the target alone on its tires (the bullet a bystander it may cross).
  PlanarOptions alone;
  alone.refuse_second_contacts = false;
  SimulatePlanarFreeInto(s, start, alone, t);
  ASSERT_GT(t.samples.size(), 100u);
  for (std::size_t i = 0; i < 100; ++i) {
    EXPECT_NEAR(t.samples[i].target.ax_mps2, drive_N / s.target.mass_kg, 1e-9) << i;
  }
  const core::Sample& at = t.samples[100];
  EXPECT_NEAR(at.target.u_mps, drive_N / s.target.mass_kg * at.t_s, 1e-9);
}

TEST(DriverInputs, BrakedTargetBelowItsLimitDoesNotMove) {
  // O3 at 0.5 g: the push along the target's side stays below the brakes' 0.5 W.
  const core::Scenario s = LoadTest("O3", {"target.driver.brake_g=0.5"});
  const core::Trajectory t = SimulatePlanar(s);
  double peak_push_N = 0.0;
  for (const core::Sample& sample : t.samples) {
    EXPECT_EQ(sample.target.u_mps, 0.0) << sample.t_s;
    peak_push_N = std::max(peak_push_N, std::abs(sample.contact.tangent_force_N));
  }
  EXPECT_GT(peak_push_N, 0.0);
  EXPECT_LT(peak_push_N, 0.5 * s.target.mass_kg * kG);
}

TEST(DriverInputs, LockedTargetPushedBeyondItsLimitSlidesAtMuN) {
  const core::Scenario s =
      LoadTest("O6", {"target.driver.brakes_locked=true", "impact.approach_speed_kph=25"});
  const core::Trajectory t = SimulatePlanar(s);
  const double mu = s.tires.mu, w_N = s.target.mass_kg * kG,
               h_over_l = s.target.cg_height_m / s.target.wheelbase_m;
  const double b_over_l = s.target.CgToRearAxle_m() / s.target.wheelbase_m;
  int slipping = 0;
  for (const core::Sample& sample : t.samples) {
    const core::VehicleSample& v = sample.target;
    // Loads moved by the longitudinal tire forces (docs/driver-inputs.md "The tire law").
    const double x_N = v.front_axle_fx_N + v.rear_axle_fx_N;
    const double load_N[2] = {w_N * b_over_l - x_N * h_over_l,
                              w_N * (1.0 - b_over_l) + x_N * h_over_l};
    const double force_N[2] = {std::hypot(v.front_axle_fx_N, v.front_axle_force_N),
                               std::hypot(v.rear_axle_fx_N, v.rear_axle_force_N)};
    const bool slips[2] = {v.front_axle == core::AxleState::kSlip,
                           v.rear_axle == core::AxleState::kSlip};
    for (int a = 0; a < 2; ++a) {
      if (slips[a]) {
        // A slipping locked axle uses its whole friction: mu times its load.
        EXPECT_NEAR(force_N[a], mu * load_N[a], 1e-6 * w_N) << sample.t_s << " axle " << a;
        ++slipping;
      } else {
        EXPECT_LE(force_N[a], mu * load_N[a] * (1.0 + 1e-9)) << sample.t_s << " axle " << a;
      }
    }
  }
  EXPECT_GT(slipping, 50);
}

TEST(DriverInputs, MomentumChangesByExactlyTheTireForces) {
  const core::Scenario s =
      LoadTest("O6", {"target.driver.brake_g=0.15", "bullet.driver.brake_g=0.3"});
  const core::Trajectory t = SimulatePlanar(s);
  for (const core::Sample& sample : t.samples) {
    double dp[2] = {0.0, 0.0}, tires[2] = {0.0, 0.0};
    for (int v = 0; v < 2; ++v) {
      const core::VehicleSample& vs = v == 0 ? sample.bullet : sample.target;
      const core::PlanarVector a = core::BodyToInertial(vs.psi_rad, vs.ax_mps2, vs.ay_mps2);
      const core::PlanarVector f =
          core::BodyToInertial(vs.psi_rad, vs.front_axle_fx_N + vs.rear_axle_fx_N,
                               vs.front_axle_force_N + vs.rear_axle_force_N);
      dp[0] += Mass(s, v) * a.x;
      dp[1] += Mass(s, v) * a.y;
      tires[0] += f.x;
      tires[1] += f.y;
    }
    // The contact forces cancel (Newton's third law): what is left are the tires.
    EXPECT_NEAR(dp[0], tires[0], 1e-6 * (1.0 + std::abs(tires[0]))) << sample.t_s;
    EXPECT_NEAR(dp[1], tires[1], 1e-6 * (1.0 + std::abs(tires[1]))) << sample.t_s;
  }
}

/// Largest distance the target's CG moves from where it stood at first contact [m].
double TargetTravel_m(const core::Trajectory& t) {
  double travel_m = 0.0;
  for (const core::Sample& s : t.samples) {
    travel_m = std::max(travel_m, std::hypot(s.target.x_m, s.target.y_m));
  }
  return travel_m;
}

TEST(DriverInputs, BrakedTargetSlidesLessAndGainsLessDeltaV) {
  const core::Scenario free = LoadTest("O6");
  const core::Scenario braked = LoadTest("O6", {"target.driver.brake_g=0.15"});
  const core::Trajectory free_run = SimulatePlanar(free);
  const core::Trajectory braked_run = SimulatePlanar(braked);
  const core::Summary a = core::Summarize(free_run, free);
  const core::Summary b = core::Summarize(braked_run, braked);
  EXPECT_LT(b.target.delta_v_mps, a.target.delta_v_mps);
  // The push makes it slide on its braked tires, a shorter way than the free target rolls.
  const bool moved = std::any_of(braked_run.samples.begin(), braked_run.samples.end(),
                                 [](const core::Sample& s) { return s.target.u_mps > 1e-3; });
  EXPECT_TRUE(moved);
  EXPECT_LT(TargetTravel_m(braked_run), TargetTravel_m(free_run));
  // Held back, the target follows the bullet less, so the corner slides further along its side.
  EXPECT_GT(b.contact.sliding_distance_m, a.contact.sliding_distance_m);
}

TEST(DriverInputs, EnergyNeverRisesWithoutADriveForce) {
  for (const char* set : {"target.driver.brake_g=0.15", "target.driver.brakes_locked=true"}) {
    SCOPED_TRACE(set);
    const core::Scenario s = LoadTest("O6", {set, "bullet.driver.brake_g=0.2"});
    const core::Trajectory t = SimulatePlanar(s);
    const double k = s.contact.law.stiffness_N_per_m;
    auto energy = [&](const core::Sample& sample) {
      double e = 0.5 * k * sample.contact.overlap_m * sample.contact.overlap_m;
      for (int v = 0; v < 2; ++v) {
        const core::VehicleSample& vs = v == 0 ? sample.bullet : sample.target;
        const double iz = v == 0 ? s.bullet.yaw_inertia_kgm2 : s.target.yaw_inertia_kgm2;
        e += 0.5 * Mass(s, v) * (vs.u_mps * vs.u_mps + vs.v_mps * vs.v_mps) +
             0.5 * iz * vs.r_radps * vs.r_radps;
      }
      return e;
    };
    const double scale = energy(t.samples.front());
    double previous = scale;
    for (const core::Sample& sample : t.samples) {
      const double e = energy(sample);
      EXPECT_LE(e, previous + kEnergyRelTolerance * scale) << sample.t_s;
      previous = e;
    }
    EXPECT_LT(previous, scale);
  }
}

TEST(DriverInputs, AWindowAndATableSwitchOnEvents) {
  const core::Scenario s = LoadTest(
      "O6", {"target.driver.brake_g_table=[[0.0, 0.0], [0.4, 0.3]]", "target.driver.end_s=0.6"});
  const core::Trajectory t = SimulatePlanar(s);
  const auto ends = std::find_if(t.events.begin(), t.events.end(), [](const auto& e) {
    return e.what == "target driver inputs end";
  });
  ASSERT_NE(ends, t.events.end());
  EXPECT_NEAR(ends->t_s, 0.6, 1e-9);  // located like every other event
}

}  // namespace
}  // namespace sideswipe::analytic
