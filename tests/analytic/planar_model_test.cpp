// Verifies the planar model (analytic/planar_model) on the paper's staged tests against physical
// facts: momentum conservation with tires off, energy that never rises, left/right mirror symmetry,
// convergence with the tolerance, tire slip and grip transitions where Table 1's conditions say,
// stick and release of the contact where Coulomb's law says, no force without overlap.
#include "analytic/planar_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "analytic/contact_geometry.h"
#include "analytic/impact_setup.h"
#include "analytic/tire_axle.h"
#include "core/trajectory_summary.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using sideswipe::testing::LoadTest;

/// Inertial CG velocity of a vehicle sample [m/s].
void InertialVelocity(const core::VehicleSample& v, double& vx, double& vy) {
  vx = std::cos(v.psi_rad) * v.u_mps - std::sin(v.psi_rad) * v.v_mps;
  vy = std::sin(v.psi_rad) * v.u_mps + std::cos(v.psi_rad) * v.v_mps;
}

const core::Event* FindEvent(const core::Trajectory& t, const std::string& what) {
  for (const core::Event& e : t.events) {
    if (e.what == what) return &e;
  }
  return nullptr;
}

/// Index of the last sample at or before `t_s`.
std::size_t SampleBefore(const core::Trajectory& t, double t_s) {
  return static_cast<std::size_t>(std::floor(t_s * t.sample_hz));
}

TEST(PlanarModel, MomentumIsConservedWithTiresOff) {
  // mu_tire = 0: no lateral tire force and no grip constraint, so only the contact acts and its
  // forces are equal and opposite. Tight tolerances make the integration error negligible.
  for (const std::string id : {"O3", "M6"}) {
    const core::Scenario sc =
        LoadTest(id, {"tires.mu=0", "solver.rel_tolerance=1e-13", "solver.abs_tolerance=1e-14",
                      "solver.max_step_s=0.002", "solver.end_time_s=2.5"});
    const core::Trajectory t = SimulatePlanar(sc);
    const double mb = sc.bullet.mass_kg, mt = sc.target.mass_kg;
    double bx, by, tx, ty;
    InertialVelocity(t.samples.front().bullet, bx, by);
    InertialVelocity(t.samples.front().target, tx, ty);
    const double px0 = mb * bx + mt * tx, py0 = mb * by + mt * ty;
    const double p0 = std::hypot(px0, py0);
    double worst = 0.0;
    for (const core::Sample& s : t.samples) {
      InertialVelocity(s.bullet, bx, by);
      InertialVelocity(s.target, tx, ty);
      worst = std::max(worst, std::hypot(mb * bx + mt * tx - px0, mb * by + mt * ty - py0) / p0);
    }
    constexpr double kMomentumTolerance = 1e-9;  // the bound, relative
    EXPECT_LT(worst, kMomentumTolerance) << id;
    EXPECT_GT(t.key.peak_normal_force_N, 100.0) << id << ": the contact must have acted";
  }
}

TEST(PlanarModel, MechanicalEnergyNeverRises) {
  // Kinetic energy of both vehicles plus the spring's: sliding friction and slipping tires only
  // dissipate; a stuck contact and gripping tires do no work.
  for (const std::string id : {"O2", "O3", "M4", "M6", "O6"}) {
    const core::Scenario sc = LoadTest(id, {"solver.rel_tolerance=1e-10"});
    const core::Trajectory t = SimulatePlanar(sc);
    const double k = sc.contact.law.stiffness_N_per_m;
    auto energy = [&](const core::Sample& s) {
      auto kinetic = [](const core::VehicleSample& v, const core::VehicleParams& p) {
        return 0.5 * p.mass_kg * (v.u_mps * v.u_mps + v.v_mps * v.v_mps) +
               0.5 * p.yaw_inertia_kgm2 * v.r_radps * v.r_radps;
      };
      const double d = s.contact.state == core::ContactState::kOpen ? 0.0 : s.contact.overlap_m;
      return kinetic(s.bullet, sc.bullet) + kinetic(s.target, sc.target) + 0.5 * k * d * d;
    };
    const double e0 = energy(t.samples.front());
    const double tolerance_J = 1e-7 * e0;  // integration error at rel_tolerance 1e-10
    double previous = e0;
    for (const core::Sample& s : t.samples) {
      const double e = energy(s);
      ASSERT_LE(e, previous + tolerance_J) << id << " at t = " << s.t_s;
      previous = std::min(previous, e);
    }
    EXPECT_LT(previous, 0.9 * e0) << id << ": friction must have dissipated energy";
  }
}

TEST(PlanarModel, LeftAndRightStrikesMirror) {
  // The same test struck on the other side gives equal a_x and opposite a_y and yaw.
  const core::Scenario left = LoadTest("O4");
  const core::Scenario right = LoadTest("O4", {"impact.struck_side=\"right\""});
  const core::Trajectory tl = SimulatePlanar(left);
  const core::Trajectory tr = SimulatePlanar(right);
  ASSERT_EQ(tl.samples.size(), tr.samples.size());
  constexpr double kMirrorTolerance = 1e-9;  // round-off only: the two runs are exact mirrors
  for (std::size_t i = 0; i < tl.samples.size(); i += 7) {
    const core::Sample& a = tl.samples[i];
    const core::Sample& b = tr.samples[i];
    EXPECT_NEAR(a.target.ax_mps2, b.target.ax_mps2, kMirrorTolerance);
    EXPECT_NEAR(a.target.ay_mps2, -b.target.ay_mps2, kMirrorTolerance);
    EXPECT_NEAR(a.target.r_radps, -b.target.r_radps, kMirrorTolerance);
    EXPECT_NEAR(a.bullet.ax_mps2, b.bullet.ax_mps2, kMirrorTolerance);
    EXPECT_NEAR(a.bullet.psi_rad, -b.bullet.psi_rad, kMirrorTolerance);
  }
}

TEST(PlanarModel, ResultsConvergeWhenTheStepIsRefined) {
  // Tightening the tolerance 100x and halving the largest step moves peak a_x, delta-V and
  // sliding distance by less than 0.1 % (docs/model.md "Start, end, integration").
  for (const std::string id : {"O3", "M6", "O6"}) {
    const core::Scenario coarse = LoadTest(id);
    core::Scenario fine = coarse;
    fine.solver.rel_tolerance /= 100.0;
    fine.solver.abs_tolerance /= 100.0;
    fine.solver.max_step_s /= 2.0;
    const core::Summary a = core::Summarize(SimulatePlanar(coarse), coarse);
    const core::Summary b = core::Summarize(SimulatePlanar(fine), fine);
    constexpr double kConvergence = 1e-3;
    auto rel = [](double x, double y) { return std::abs(x - y) / std::abs(y); };
    EXPECT_LT(rel(a.target.peak_ax_mps2, b.target.peak_ax_mps2), kConvergence) << id;
    EXPECT_LT(rel(a.target.delta_v_mps, b.target.delta_v_mps), kConvergence) << id;
    EXPECT_LT(rel(a.bullet.delta_v_mps, b.bullet.delta_v_mps), kConvergence) << id;
    EXPECT_LT(rel(a.contact.sliding_distance_m, b.contact.sliding_distance_m), kConvergence) << id;
  }
}

TEST(PlanarModel, AxleSlipsAtItsLimitAndGripsAtZeroLateralVelocity) {
  // O3: the bullet's front axle slips once the force it needs reaches mu*W*b/L, and grips again
  // when its lateral velocity v + a*r returns to zero.
  const core::Scenario sc = LoadTest("O3");
  const core::Trajectory t = SimulatePlanar(sc);
  const core::Event* slip = FindEvent(t, "bullet front axle slips");
  const core::Event* grip = FindEvent(t, "bullet front axle grips");
  ASSERT_NE(slip, nullptr);
  ASSERT_NE(grip, nullptr);
  ASSERT_LT(slip->t_s, grip->t_s);
  const AxleModel axle = AxleModel::FromVehicle(sc.bullet, sc.tires.mu);
  const std::size_t i = SampleBefore(t, slip->t_s);
  const core::VehicleSample& before = t.samples[i].bullet;
  const core::VehicleSample& after = t.samples[i + 1].bullet;
  ASSERT_EQ(before.front_axle, core::AxleState::kGrip);
  ASSERT_EQ(after.front_axle, core::AxleState::kSlip);
  EXPECT_LE(std::abs(before.front_axle_force_N), axle.front_limit_N);
  EXPECT_NEAR(std::abs(after.front_axle_force_N), axle.front_limit_N, 1e-9);
  // The needed force, extrapolated from the last two grip samples to the event, is the limit.
  const double slope =
      (before.front_axle_force_N - t.samples[i - 1].bullet.front_axle_force_N) * t.sample_hz;
  const double at_event = before.front_axle_force_N + slope * (slip->t_s - t.samples[i].t_s);
  EXPECT_NEAR(std::abs(at_event), axle.front_limit_N, 1e-3 * axle.front_limit_N);

  const std::size_t j = SampleBefore(t, grip->t_s);
  const core::VehicleSample& slipping = t.samples[j].bullet;
  const core::VehicleSample& gripping = t.samples[j + 1].bullet;
  ASSERT_EQ(slipping.front_axle, core::AxleState::kSlip);
  ASSERT_EQ(gripping.front_axle, core::AxleState::kGrip);
  const double v_axle_slipping = slipping.v_mps + axle.a_m * slipping.r_radps;
  const double v_axle_gripping = gripping.v_mps + axle.a_m * gripping.r_radps;
  // While slipping the force opposes the axle's lateral velocity; once gripping it stays at zero.
  EXPECT_LT(v_axle_slipping * slipping.front_axle_force_N, 0.0);
  EXPECT_NEAR(v_axle_gripping, 0.0, 1e-7);  // event located to 1e-10 s
}

TEST(PlanarModel, ContactSticksWhenSlidingStopsAndReleasesAtTheFrictionLimit) {
  for (const std::string id : {"M6", "O6", "O3"}) {
    const core::Scenario sc = LoadTest(id);
    const core::Trajectory t = SimulatePlanar(sc);
    const ImpactSetup setup = PlaceVehicles(sc);
    auto slip_velocity = [&](const core::Sample& s) {
      const PlanarBodyState b{s.bullet.x_m,   s.bullet.y_m,   s.bullet.psi_rad,
                              s.bullet.u_mps, s.bullet.v_mps, s.bullet.r_radps};
      const PlanarBodyState g{s.target.x_m,   s.target.y_m,   s.target.psi_rad,
                              s.target.u_mps, s.target.v_mps, s.target.r_radps};
      return ComputeContactKinematics(setup.geometry, b, g).tangential_slip_mps;
    };
    const core::Event* stick = FindEvent(t, "contact sticks");
    ASSERT_NE(stick, nullptr) << id;
    ASSERT_TRUE(t.key.reached_common_velocity);
    EXPECT_DOUBLE_EQ(t.key.common_velocity_t_s, stick->t_s);
    const std::size_t i = SampleBefore(t, stick->t_s);
    EXPECT_GT(slip_velocity(t.samples[i]), 0.0) << id << ": sliding forward before the stick";
    EXPECT_NEAR(slip_velocity(t.samples[i + 1]), 0.0, 1e-6) << id;
    EXPECT_EQ(t.samples[i + 1].contact.state, core::ContactState::kStuck);
    for (const core::Sample& s : t.samples) {
      if (s.contact.state == core::ContactState::kStuck) {
        EXPECT_LE(std::abs(s.contact.tangent_force_N),
                  sc.contact.mu_slide * s.contact.normal_force_N + 1e-6)
            << id << " at " << s.t_s;
      } else if (s.contact.state == core::ContactState::kSliding) {
        EXPECT_NEAR(std::abs(s.contact.tangent_force_N),
                    sc.contact.mu_slide * s.contact.normal_force_N, 1e-9)
            << id << " at " << s.t_s;
      }
    }
    if (const core::Event* release = FindEvent(t, "contact releases into sliding")) {
      const std::size_t j = SampleBefore(t, release->t_s);
      const core::ContactSample& c = t.samples[j].contact;
      // Just before release the needed force is at the Coulomb limit (1 ms before the event).
      EXPECT_NEAR(std::abs(c.tangent_force_N), sc.contact.mu_slide * c.normal_force_N,
                  0.02 * c.normal_force_N)
          << id;
    }
  }
}

TEST(PlanarModel, NoForceWithoutOverlap) {
  for (const std::string id : {"O2", "M2"}) {
    const core::Scenario sc = LoadTest(id);
    const core::Trajectory t = SimulatePlanar(sc);
    int open_samples = 0;
    for (const core::Sample& s : t.samples) {
      if (s.contact.overlap_m <= 0.0) {
        ++open_samples;
        EXPECT_EQ(s.contact.normal_force_N, 0.0) << id << " at " << s.t_s;
        EXPECT_EQ(s.contact.tangent_force_N, 0.0) << id << " at " << s.t_s;
        EXPECT_EQ(s.target.ax_mps2, 0.0) << id << " at " << s.t_s;
      }
    }
    EXPECT_GT(open_samples, 100) << id << ": these tests separate within the run";
  }
}

TEST(PlanarModel, RearwardStrikeAndMovingTargetRun) {
  // A bullet reversing into the target and a moving target: the contact loads and ends.
  const core::Scenario rear = LoadTest("O3", {"impact.bullet_corner=\"rear\""});
  const core::Summary a = core::Summarize(SimulatePlanar(rear), rear);
  EXPECT_GT(a.contact.peak_normal_force_N, 100.0);
  EXPECT_GT(a.contact.sliding_distance_m, 0.05);
  // Reversing bullet: the corner slides forward along the target, so the target is pulled forward.
  EXPECT_GT(a.target.peak_ax_mps2, 0.0);
  const core::Scenario moving =
      LoadTest("O3", {"impact.target_speed_kph=2.0", "impact.approach_speed_kph=7.3"});
  const core::Summary m = core::Summarize(SimulatePlanar(moving), moving);
  EXPECT_GT(m.contact.peak_normal_force_N, 100.0);
  // delta-V is from each vehicle's own start: a 2 km/h target gains less than the bullet loses.
  EXPECT_GT(m.target.delta_v_mps, 0.0);
}

}  // namespace
}  // namespace sideswipe::analytic
