// Verifies the planar body roll (analytic/body_roll.h, docs/body-roll.md; issue 16 item 4): a roll
// stiffness that cannot hold the body is refused naming the key; a very stiff suspension gives
// the flat planar model back; the energy of a run never rises above its start; a mirrored strike
// rolls in mirror; a static lateral contact force holds the static roll angle F*(h_c - h_rc)/(K -
// m*g*h); the columns and summary keys are filled. Roll off is the golden runs
// (golden_run_test.cpp), unchanged.
#include "analytic/body_roll.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "analytic/impact_setup.h"
#include "analytic/planar_dynamics.h"
#include "analytic/planar_model.h"
#include "core/errors.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using testing::LoadTest;
constexpr double kG = core::units::kG_mps2;
constexpr double kDeg = core::units::kDeg_rad;

core::Scenario Rolling(const std::string& id, std::vector<std::string> set = {}) {
  set.push_back("effects.body_roll=true");
  return LoadTest(id, set);
}

TEST(BodyRoll, KeysLoadIntoTheSuspensionSection) {
  const core::Scenario s =
      Rolling("O3", {"suspension.target_ride_frequency_hz=1.2", "suspension.damping_ratio=0.25",
                     "suspension.roll_centre_height_rear_m=0.2"});
  EXPECT_TRUE(s.effects.BodyRollOn());
  EXPECT_DOUBLE_EQ(s.suspension.ride[0].frequency_hz, 1.5);  // the scene's shared value
  EXPECT_DOUBLE_EQ(s.suspension.ride[1].frequency_hz, 1.2);
  EXPECT_DOUBLE_EQ(s.suspension.ride[1].damping_ratio, 0.25);
  EXPECT_DOUBLE_EQ(s.suspension.roll_centre_rear_m, 0.2);
}

TEST(BodyRoll, OldScene3dKeysNameTheirNewKey) {
  try {
    LoadTest("O3", {"scene3d.suspension_frequency_hz=1.5"});
    FAIL() << "the moved key was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("suspension.ride_frequency_hz"), std::string::npos)
        << e.what();
  }
}

TEST(BodyRoll, ZeroOrTooSoftRollStiffnessIsRefused) {
  EXPECT_THROW(Rolling("O3", {"suspension.ride_frequency_hz=0"}), core::InputError);
  // 0.3 Hz: K = (2 pi 0.3)^2 m (b t_f^2 + a t_r^2)/(4L) ~ 1.8 m, below m g h ~ 5.1 m.
  try {
    SimulatePlanar(Rolling("O3", {"suspension.ride_frequency_hz=0.3"}));
    FAIL() << "a roll stiffness below gravity's overturning was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("suspension.ride_frequency_hz"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(SimulatePlanar(Rolling("O3", {"effects.sprung_frequency_hz=2"})), core::InputError);
}

TEST(BodyRoll, StiffSuspensionGivesTheFlatModel) {
  const core::Scenario flat_s = LoadTest("O3");
  const core::Scenario stiff_s = Rolling("O3", {"suspension.ride_frequency_hz=40"});
  const core::Summary flat = core::Summarize(SimulatePlanar(flat_s), flat_s);
  const core::Summary stiff = core::Summarize(SimulatePlanar(stiff_s), stiff_s);
  // 40 Hz: roll stiffness ~700 times the 1.5 Hz one; the roll (~3 deg at 1.5 Hz) under 0.01 deg.
  EXPECT_LT(std::abs(stiff.target.peak_roll_rad) / kDeg, 0.01);
  constexpr double kFlatTolerance = 0.01;  // the residual roll's share of the response
  EXPECT_NEAR(stiff.target.peak_ax_mps2, flat.target.peak_ax_mps2,
              kFlatTolerance * std::abs(flat.target.peak_ax_mps2));
  EXPECT_NEAR(stiff.contact.sliding_distance_m, flat.contact.sliding_distance_m,
              kFlatTolerance * flat.contact.sliding_distance_m);
}

TEST(BodyRoll, RollFillsTheColumnsAndRollsAwayFromThePush) {
  const core::Scenario s = Rolling("O3");
  const core::Trajectory t = SimulatePlanar(s);
  const core::Summary sum = core::Summarize(t, s);
  // O3 strikes the target's left side: pushed toward +y, its top leans right (right side down,
  // roll positive), by degrees (the 3-D scene: about 3 deg).
  EXPECT_GT(sum.target.peak_roll_rad / kDeg, 0.5);
  EXPECT_LT(sum.target.peak_roll_rad / kDeg, 10.0);
  EXPECT_LT(sum.bullet.peak_roll_rad, 0.0);  // pushed toward -y by the target
  EXPECT_GT(sum.contact.trace_drop_m, 0.0);  // the struck door rises under the corner
  double height_m = 0.0;
  for (const core::Sample& x : t.samples) height_m = std::max(height_m, x.contact.height_m);
  const core::VehicleParams& b = s.bullet;
  EXPECT_GT(height_m, b.ground_clearance_m);
  EXPECT_LT(height_m, b.ground_clearance_m + b.body_height_m);
}

TEST(BodyRoll, MirroredStrikeRollsInMirror) {
  const core::Scenario left_s = Rolling("O3");
  const core::Scenario right_s = Rolling("O3", {"impact.struck_side=\"right\""});
  const core::Summary left = core::Summarize(SimulatePlanar(left_s), left_s);
  const core::Summary right = core::Summarize(SimulatePlanar(right_s), right_s);
  constexpr double kMirrorTolerance = 1e-6;  // same equations mirrored: integrator rounding
  EXPECT_NEAR(right.target.peak_roll_rad, -left.target.peak_roll_rad,
              kMirrorTolerance * std::abs(left.target.peak_roll_rad));
  EXPECT_NEAR(right.bullet.peak_roll_rad, -left.bullet.peak_roll_rad,
              kMirrorTolerance * std::abs(left.bullet.peak_roll_rad));
  EXPECT_NEAR(right.target.peak_ax_mps2, left.target.peak_ax_mps2,
              kMirrorTolerance * std::abs(left.target.peak_ax_mps2));
  EXPECT_NEAR(right.contact.trace_drop_m, left.contact.trace_drop_m,
              kMirrorTolerance * left.contact.trace_drop_m);
}

/// Kinetic and potential energy of one vehicle of a roll run at sample i (central differences of
/// the recorded roll for its rate) [J].
double VehicleEnergy_J(const BodyRollModel& m, double yaw_inertia_kgm2, const core::Trajectory& t,
                       std::size_t i, bool target) {
  auto pick = [&](std::size_t k) -> const core::VehicleSample& {
    return target ? t.samples[k].target : t.samples[k].bullet;
  };
  const core::VehicleSample& s = pick(i);
  const double dt = 1.0 / t.sample_hz;
  const double phi_rate = (pick(i + 1).roll_rad - pick(i - 1).roll_rad) / (2.0 * dt);
  const double h = m.Arm_m();
  const double cg_v = s.v_mps + h * std::cos(s.roll_rad) * phi_rate;
  const double cg_u = s.u_mps;
  return 0.5 * m.mass_kg * (cg_u * cg_u + cg_v * cg_v) +
         0.5 * m.roll_inertia_kgm2 * phi_rate * phi_rate +
         0.5 * yaw_inertia_kgm2 * s.r_radps * s.r_radps +
         0.5 * m.stiffness_Nm_per_rad * s.roll_rad * s.roll_rad -
         m.mass_kg * kG * h * (1.0 - std::cos(s.roll_rad));
}

TEST(BodyRoll, EnergyNeverRises) {
  const core::Scenario s = Rolling("O3");
  const core::Trajectory t = SimulatePlanar(s);
  const PlanarDynamics dyn(s, PlaceVehicles(s).geometry);
  const double k_N_per_m = s.contact.law.stiffness_N_per_m;
  auto energy = [&](std::size_t i) {
    const double d = t.samples[i].contact.overlap_m;
    const double spring = t.samples[i].contact.state != core::ContactState::kOpen && d > 0.0
                              ? 0.5 * k_N_per_m * d * d
                              : 0.0;
    return VehicleEnergy_J(dyn.roll_model(0), s.bullet.yaw_inertia_kgm2, t, i, false) +
           VehicleEnergy_J(dyn.roll_model(1), s.target.yaw_inertia_kgm2, t, i, true) + spring;
  };
  const double e0 = energy(1);
  // The central-difference roll rate and the 1 kHz sampling: 0.5 % of the start.
  constexpr double kEnergyTolerance = 5e-3;
  double highest = e0;
  for (std::size_t i = 2; i + 1 < t.samples.size(); ++i) highest = std::max(highest, energy(i));
  EXPECT_LE(highest, e0 * (1.0 + kEnergyTolerance));
  EXPECT_LT(energy(t.samples.size() - 2), 0.9 * e0);  // tires and dampers took energy out
}

TEST(BodyRoll, StaticContactForceGivesTheStaticRollAngle) {
  // Both vehicles at rest in stuck contact 10 cm deep on gripping tires: find the roll angles at
  // which neither body accelerates in roll, and compare with F*(h_c - h_rc)/(K - m*g*h).
  core::Scenario s = Rolling("O3");
  const ImpactSetup setup = PlaceVehicles(s);
  const PlanarDynamics dyn(s, setup.geometry);
  PlanarState y = PlanarState::Zero();
  const PlanarBodyState* start[2] = {&setup.bullet, &setup.target};
  for (int v = 0; v < 2; ++v) {
    y[6 * v] = start[v]->x_m;
    y[6 * v + 1] = start[v]->y_m;
    y[6 * v + 2] = start[v]->psi_rad;
  }
  y[7] -= setup.geometry.sigma * 0.10;  // the target's side 10 cm onto the corner
  PlanarMode mode;
  mode.contact = ContactMode::kStuck;
  for (int pass = 0; pass < 50; ++pass) {
    for (int v = 0; v < 2; ++v) {
      // phi'' is affine in phi near the root: one secant step per pass.
      const int i = kRigidStateSize + 2 * v;
      const double a0 = dyn.Evaluate(y, mode, 0.0).vehicle[v].e_ddot_mps2;
      PlanarState y1 = y;
      y1[i] += 1e-4;
      const double a1 = dyn.Evaluate(y1, mode, 0.0).vehicle[v].e_ddot_mps2;
      y[i] -= a0 * 1e-4 / (a1 - a0);
    }
  }
  const PlanarEvaluation e = dyn.Evaluate(y, mode, 0.0);
  ASSERT_GT(e.normal_N, 1000.0);
  for (int v = 0; v < 2; ++v) EXPECT_NEAR(e.vehicle[v].e_ddot_mps2, 0.0, 1e-9);
  // Both at rest on gripping tires: the axis points do not accelerate.
  EXPECT_NEAR(e.vehicle[1].ay_mps2, 0.0, 1e-9);
  const BodyRollModel& m = dyn.roll_model(1);
  const double phi = y[kRigidStateSize + 2];
  // Force on the target along its body y: sigma*F_n; the lever at the contact height.
  const double expected =
      m.StaticRoll_rad(setup.geometry.sigma * e.normal_N * std::cos(phi), e.height.height_m);
  constexpr double kSmallAngleTolerance = 0.01;  // sin(phi) against phi at a few degrees
  EXPECT_NEAR(phi, expected, kSmallAngleTolerance * std::abs(expected));
  EXPECT_GT(std::abs(phi) / kDeg, 0.5);
}

}  // namespace
}  // namespace sideswipe::analytic
