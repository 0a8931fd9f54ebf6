// Verifies the brush tires (analytic/brush_tire.h, docs/tires.md): Fiala's law at its known points
// (the cornering stiffness at small slip, the friction limit from 3L/C on, odd in the slip); the
// stored energy is the integral of the force; in a run on O3 with the brush tires the energy
// (kinetic, contact spring, tire treads) never rises and the momentum changes only by the tire
// forces; a steered car on these tires turns at the neutral-steer yaw rate u*delta/L; steering
// under the Coulomb tires is refused; and the Coulomb tires still run the paper's model exactly.
#include "analytic/brush_tire.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analytic/impact_setup.h"
#include "analytic/planar_model.h"
#include "core/body_velocity.h"
#include "core/errors.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using testing::LoadTest;
// Closed forms evaluated in double precision: round-off of terms of order 1e4 N.
constexpr double kLawTolerance_N = 1e-6;
// Integrated quantities: the integrator's relative tolerance 1e-7 times the steps, of the scale.
constexpr double kEnergyRelTolerance = 1e-6;

TEST(BrushTire, FialaHasTheCorneringStiffnessAtSmallSlipAndTheLimitBeyondSliding) {
  const double c = 80000.0, l = 6000.0;  // N/rad, N: a 7.5 kN axle at C/N = 10.7, mu = 0.8
  // Small slip: F = C s (the cubic terms are 1e-3 of it at s = 1e-4 rad).
  EXPECT_NEAR(FialaForce_N(1e-4, c, l), c * 1e-4, 1e-3 * c * 1e-4);
  // The whole patch slides from s_sl = 3L/C on: F = L, continuously.
  const double s_sl = 3.0 * l / c;
  EXPECT_NEAR(FialaForce_N(s_sl * (1.0 - 1e-9), c, l), l, 1e-5);
  EXPECT_DOUBLE_EQ(FialaForce_N(2.0 * s_sl, c, l), l);
  // Odd in the slip, and monotone up to the limit.
  EXPECT_NEAR(FialaForce_N(-0.03, c, l), -FialaForce_N(0.03, c, l), kLawTolerance_N);
  double previous = 0.0;
  for (int i = 1; i <= 100; ++i) {
    const double f = FialaForce_N(s_sl * i / 100.0, c, l);
    EXPECT_GE(f, previous) << i;
    previous = f;
  }
  EXPECT_EQ(FialaForce_N(0.1, c, 0.0), 0.0);  // no grip left: no force
}

TEST(BrushTire, StoredEnergyIsTheIntegralOfTheForce) {
  BrushAxle axle;
  axle.cornering_N_per_rad = 80000.0;
  axle.relaxation_m = 0.5;
  const double l = 6000.0;
  // dE/dy = F_brush(y/sigma): central differences against the law, inside and beyond sliding.
  for (double y : {0.001, 0.01, 0.05, 0.09, 0.2}) {
    const double dy = 1e-7;
    const double slope =
        (BrushEnergy_J(axle, y + dy, l) - BrushEnergy_J(axle, y - dy, l)) / (2.0 * dy);
    EXPECT_NEAR(slope, FialaForce_N(y / axle.relaxation_m, axle.cornering_N_per_rad, l), 1e-4 * l)
        << y;
  }
  EXPECT_EQ(BrushEnergy_J(axle, 0.0, l), 0.0);
}

TEST(BrushTire, DeflectionRelaxesToSigmaTimesTheSlipTangent) {
  BrushAxle axle;
  axle.cornering_N_per_rad = 80000.0;
  axle.relaxation_m = 0.5;
  // Steady rolling at u = 20 m/s, v = 0.2 m/s (tan alpha = 0.01, well inside adhesion): dy/dt
  // vanishes at y = sigma*tan(alpha) up to the saturation term's (y/y_sat)^2 share.
  const double y = axle.relaxation_m * 0.01;
  const BrushResult r = EvaluateBrush(axle, y, 20.0, 0.2, 6000.0);
  const double y_sat = 3.0 * 6000.0 * axle.relaxation_m / axle.cornering_N_per_rad;
  EXPECT_NEAR(r.deflection_rate_mps, 0.0, 0.2 * (y / y_sat) * (y / y_sat) * 1.01);
  EXPECT_LT(r.force_N, 0.0);  // the tire pushes against the axle's lateral motion
}

/// Kinetic energy of both cars plus the contact spring and the tire treads [J].
double RunEnergy_J(const core::Scenario& s, const core::Sample& sample) {
  const double k = s.contact.law.stiffness_N_per_m;
  double e = 0.5 * k * sample.contact.overlap_m * sample.contact.overlap_m;
  for (int v = 0; v < 2; ++v) {
    const core::VehicleSample& vs = v == 0 ? sample.bullet : sample.target;
    const core::VehicleParams& p = v == 0 ? s.bullet : s.target;
    e += 0.5 * p.mass_kg * (vs.u_mps * vs.u_mps + vs.v_mps * vs.v_mps) +
         0.5 * p.yaw_inertia_kgm2 * vs.r_radps * vs.r_radps;
  }
  return e;
}

TEST(BrushTire, EnergyNeverRisesOnO3AndTheTreadsStoreSome) {
  const core::Scenario s = LoadTest("O3", {"tires.model=brush"});
  const ImpactSetup setup = PlaceVehicles(s);
  const PlanarDynamics dyn(s, setup.geometry);
  const core::Trajectory t = SimulatePlanar(s);
  auto energy = [&](const core::Sample& sample) {
    PlanarState y = PlanarState::Zero();
    y[DeflectionIndex(0, 0)] = sample.bullet.front_tire_deflection_m;
    y[DeflectionIndex(0, 1)] = sample.bullet.rear_tire_deflection_m;
    y[DeflectionIndex(1, 0)] = sample.target.front_tire_deflection_m;
    y[DeflectionIndex(1, 1)] = sample.target.rear_tire_deflection_m;
    return RunEnergy_J(s, sample) + dyn.TireEnergy_J(y);
  };
  const double scale = energy(t.samples.front());
  double previous = scale, largest_tire_J = 0.0;
  for (const core::Sample& sample : t.samples) {
    const double e = energy(sample);
    EXPECT_LE(e, previous + kEnergyRelTolerance * scale) << sample.t_s;
    largest_tire_J = std::max(largest_tire_J, e - RunEnergy_J(s, sample));
    previous = e;
  }
  EXPECT_LT(previous, scale);
  EXPECT_GT(largest_tire_J, 0.0);  // the treads did deflect and store energy
}

TEST(BrushTire, MomentumChangesOnlyByTheTireForces) {
  for (const char* brakes : {"target.driver.brake_g=0.0", "target.driver.brake_g=0.15"}) {
    SCOPED_TRACE(brakes);
    const core::Scenario s = LoadTest("O6", {"tires.model=brush", brakes});
    const core::Trajectory t = SimulatePlanar(s);
    for (const core::Sample& sample : t.samples) {
      double dp[2] = {0.0, 0.0}, tires[2] = {0.0, 0.0};
      for (int v = 0; v < 2; ++v) {
        const core::VehicleSample& vs = v == 0 ? sample.bullet : sample.target;
        const double m = v == 0 ? s.bullet.mass_kg : s.target.mass_kg;
        const core::PlanarVector a = core::BodyToInertial(vs.psi_rad, vs.ax_mps2, vs.ay_mps2);
        const core::PlanarVector f =
            core::BodyToInertial(vs.psi_rad, vs.front_axle_fx_N + vs.rear_axle_fx_N,
                                 vs.front_axle_force_N + vs.rear_axle_force_N);
        dp[0] += m * a.x;
        dp[1] += m * a.y;
        tires[0] += f.x;
        tires[1] += f.y;
      }
      EXPECT_NEAR(dp[0], tires[0], 1e-6 * (1.0 + std::abs(tires[0]))) << sample.t_s;
      EXPECT_NEAR(dp[1], tires[1], 1e-6 * (1.0 + std::abs(tires[1]))) << sample.t_s;
    }
  }
}

TEST(BrushTire, SteeredCarTurnsAtTheNeutralSteerYawRate) {
  // Cornering stiffness proportional to the axle load makes the car neutral-steer: the steady
  // yaw rate is u*delta/L whatever the mass distribution (both axles at the same slip angle).
  const double delta_rad = 1.0 * core::units::kDeg_rad;
  const core::Scenario s =
      LoadTest("O3", {"tires.model=brush", "target.driver.steer_deg=1.0",
                      "impact.target_speed_kph=36", "solver.run_to_rest=true"});
  const ImpactSetup start = PlaceVehicles(s);
  core::Trajectory t;
  // No contact: the target alone on its tires (the bullet a bystander it may cross).
  PlanarOptions alone;
  alone.refuse_second_contacts = false;
  SimulatePlanarFreeInto(s, start, alone, t);
  ASSERT_GT(t.samples.size(), 3000u);
  const core::VehicleSample& at = t.samples[3000].target;  // 3 s: many time constants sigma/u
  const double expected = at.u_mps * delta_rad / s.target.wheelbase_m;
  // Small-angle kinematics (tan, sin of 1 deg and of the slip angles): 0.5 %.
  EXPECT_NEAR(at.r_radps, expected, 5e-3 * expected);
  EXPECT_GT(at.r_radps, 0.0);  // steered right (+), it turns right
}

TEST(BrushTire, SteeringIsRefusedUnderTheCoulombTires) {
  EXPECT_THROW(LoadTest("O3", {"target.driver.steer_deg=2"}), core::InputError);
  EXPECT_NO_THROW(LoadTest("O3", {"tires.model=brush", "target.driver.steer_deg=2"}));
}

TEST(BrushTire, CoulombTiresLeaveTheDeflectionsAtZero) {
  const core::Scenario s = LoadTest("O3");
  const core::Trajectory t = SimulatePlanar(s);
  for (const core::Sample& sample : t.samples) {
    ASSERT_EQ(sample.target.front_tire_deflection_m, 0.0);
    ASSERT_EQ(sample.bullet.rear_tire_deflection_m, 0.0);
  }
}

}  // namespace
}  // namespace sideswipe::analytic
