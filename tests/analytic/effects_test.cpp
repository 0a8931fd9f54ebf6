// Verifies the five effect extensions of the planar model (docs/measured-data.md "The effects"):
// each law in isolation (the contact-law ones in contact_law_test.cpp), and what it does to a run
// of a staged test, switched on from the scene's [effects] keys through --set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analytic/planar_model.h"
#include "analytic/rolling_resistance.h"
#include "analytic/sprung_mass.h"
#include "core/errors.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "tests/contact_opening.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using testing::LoadTest;

constexpr double kLawTolerance = 1e-9;  // closed-form laws: rounding only
constexpr double kG = core::units::kG_mps2;

int CountEvents(const core::Trajectory& t, const std::string& what) {
  return static_cast<int>(std::count_if(t.events.begin(), t.events.end(), [&](const auto& e) {
    return e.what.find(what) != std::string::npos;
  }));
}

double PeakNormalTime_s(const core::Trajectory& t) {
  double best = -1.0, at = 0.0;
  for (const auto& s : t.samples) {
    if (s.contact.normal_force_N > best) {
      best = s.contact.normal_force_N;
      at = s.t_s;
    }
  }
  return at;
}

TEST(EffectsScene, KeysLoadAndValidate) {
  const core::Scenario s = LoadTest(
      "O3", {"effects.rolling_resistance_c_rr=0.015", "effects.contact_damping_N_s_per_m=900",
             "effects.progressive_stiffness_N_per_m2=2e5", "effects.ku_over_k=3",
             "effects.sprung_frequency_hz=2", "effects.sprung_damping_ratio=0.2"});
  EXPECT_DOUBLE_EQ(s.effects.rolling_resistance_c_rr, 0.015);
  EXPECT_DOUBLE_EQ(s.effects.contact_damping_N_s_per_m, 900.0);
  EXPECT_DOUBLE_EQ(s.effects.progressive_k2_N_per_m2, 2e5);
  EXPECT_DOUBLE_EQ(s.effects.hysteresis_ku_over_k, 3.0);
  EXPECT_DOUBLE_EQ(s.effects.sprung_frequency_hz, 2.0);
  EXPECT_DOUBLE_EQ(s.effects.sprung_damping_ratio, 0.2);
  EXPECT_FALSE(LoadTest("O3").effects.AnyOn());
  EXPECT_THROW(LoadTest("O3", {"effects.ku_over_k=0.5"}), core::InputError);
  EXPECT_THROW(LoadTest("O3", {"effects.rolling_resistance_c_rr=-0.1"}), core::InputError);
}

TEST(SprungMass, ConstantsFromFrequencyAndDampingRatio) {
  const SprungMassModel m = SprungMassModel::Of(1500.0, 2.0, 0.3);
  EXPECT_NEAR(m.sprung_kg, 1275.0, kLawTolerance);
  EXPECT_NEAR(m.unsprung_kg, 225.0, kLawTolerance);
  const double w = 2.0 * std::numbers::pi * 2.0;
  EXPECT_NEAR(m.stiffness_N_per_m, 1275.0 * w * w, 1e-6);
  EXPECT_NEAR(m.damping_N_s_per_m, 2.0 * 0.3 * 1275.0 * w, 1e-6);
}

TEST(RollingResistance, ForceOpposesRollingAndStartsAgainstHoldingForce) {
  EXPECT_DOUBLE_EQ(RollingForce_N(RollMode::kForward, 200.0), -200.0);
  EXPECT_DOUBLE_EQ(RollingForce_N(RollMode::kBackward, 200.0), 200.0);
  EXPECT_DOUBLE_EQ(RollingForce_N(RollMode::kRest, 200.0), 0.0);
  EXPECT_EQ(RollDirection(-50.0), RollMode::kForward);
  EXPECT_EQ(RollDirection(50.0), RollMode::kBackward);
}

TEST(RollingResistanceRun, PairStopsAndStaysStoppedWithoutChatter) {
  const double c_rr = 0.02;
  const core::Trajectory base = SimulatePlanar(LoadTest("O3"));
  const core::Trajectory run =
      SimulatePlanar(LoadTest("O3", {"effects.rolling_resistance_c_rr=0.02"}));
  // Rolling resistance takes energy out: the pair ends slower than without it, and the modes
  // change a handful of times, not once per step.
  EXPECT_LT(std::abs(run.samples.back().target.u_mps), std::abs(base.samples.back().target.u_mps));
  EXPECT_GE(CountEvents(run, "comes to rest"), 1);
  EXPECT_LE(CountEvents(run, "comes to rest"), 4);
  EXPECT_LE(CountEvents(run, "starts to roll"), 3);
  // A vehicle at rest under a force below c_rr*W stays exactly at rest.
  const core::Trajectory alone = SimulatePlanar(
      LoadTest("O3", {"effects.rolling_resistance_c_rr=0.02", "impact.approach_speed_kph=0.5"}));
  EXPECT_EQ(alone.samples.back().target.u_mps, 0.0);
  // Before the contact pushes it hard, the rolling bullet decelerates at c_rr*g more than without.
  const std::size_t i = 5;  // 5 ms: the contact force is still small
  EXPECT_NEAR(run.samples[i].bullet.ax_mps2 - base.samples[i].bullet.ax_mps2, -c_rr * kG,
              0.05 * c_rr * kG);
}

TEST(ContactDampingRun, ForceNeverPullsAndPeaksEarlier) {
  const core::Trajectory base = SimulatePlanar(LoadTest("O3"));
  const core::Trajectory run =
      SimulatePlanar(LoadTest("O3", {"effects.contact_damping_N_s_per_m=3000"}));
  for (const auto& s : run.samples) EXPECT_GE(s.contact.normal_force_N, 0.0);
  // The damper acts from first contact: the force is non-zero within the first millisecond.
  EXPECT_GT(run.samples[1].contact.normal_force_N, 2.0 * base.samples[1].contact.normal_force_N);
  EXPECT_LT(PeakNormalTime_s(run), PeakNormalTime_s(base));
}

TEST(ProgressiveRun, StifferAtDepthMeansHigherPeakForceAndLessOverlap) {
  const core::Trajectory base = SimulatePlanar(LoadTest("O3"));
  const core::Trajectory run =
      SimulatePlanar(LoadTest("O3", {"effects.progressive_stiffness_N_per_m2=1e6"}));
  EXPECT_LT(run.key.peak_overlap_m, base.key.peak_overlap_m);
  EXPECT_GT(run.key.peak_normal_force_N, base.key.peak_normal_force_N);
}

TEST(HysteresisRun, UnloadingEventAndOpeningAtPermanentSet) {
  const core::Trajectory run = SimulatePlanar(LoadTest("O3", {"effects.ku_over_k=4"}));
  ASSERT_GE(CountEvents(run, "overlap peaks"), 1);
  // When the contact opens by unloading, the overlap is at the permanent set, not zero.
  ASSERT_TRUE(run.key.separated);
  EXPECT_GT(testing::OverlapWhereContactOpens_m(run),
            0.5 * (1.0 - 1.0 / 4.0) * run.key.peak_overlap_m);
}

TEST(SprungMassRun, StiffBodyTendsToRigidAndSoftBodyChangesTheEarlyPulse) {
  const core::Summary base = core::Summarize(SimulatePlanar(LoadTest("O3")), LoadTest("O3"));
  const core::Scenario stiff = LoadTest("O3", {"effects.sprung_frequency_hz=60"});
  const core::Summary stiff_sum = core::Summarize(SimulatePlanar(stiff), stiff);
  EXPECT_NEAR(stiff_sum.target.delta_v_mps, base.target.delta_v_mps,
              0.02 * base.target.delta_v_mps);
  const core::Trajectory base_run = SimulatePlanar(LoadTest("O3"));
  const core::Trajectory soft = SimulatePlanar(LoadTest("O3", {"effects.sprung_frequency_hz=1.5"}));
  // The body moves away from the push: the accelerometer on the body differs from the rigid one.
  double diff = 0.0;
  for (std::size_t i = 0; i < 300 && i < soft.samples.size(); ++i) {
    diff = std::max(diff,
                    std::abs(soft.samples[i].target.ay_mps2 - base_run.samples[i].target.ay_mps2));
  }
  EXPECT_GT(diff, 0.1);
}

core::Trajectory RunSmac(const core::Scenario& s) {
  PlanarOptions options;
  options.contact_model = ContactModel::kSmac;
  return SimulatePlanar(s, options);
}

TEST(SmacEffectsRun, RollingResistanceTakesEnergyOutOfTheCrushModel) {
  const core::Scenario base_scene = LoadTest("O3");
  const core::Scenario scene = LoadTest("O3", {"effects.rolling_resistance_c_rr=0.015"});
  const core::Trajectory base = RunSmac(base_scene);
  const core::Trajectory run = RunSmac(scene);
  const core::Summary base_sum = core::Summarize(base, base_scene);
  const core::Summary sum = core::Summarize(run, scene);
  // The shared planar dynamics apply it: the target is pushed against c_rr*W and gains less
  // delta-V (by several percent), and the pair comes to rest on the rolling-mode events.
  EXPECT_LT(sum.target.delta_v_mps, 0.97 * base_sum.target.delta_v_mps);
  EXPECT_GE(CountEvents(run, "comes to rest"), 1);
  EXPECT_EQ(CountEvents(base, "comes to rest"), 0);
  // Before the crush force builds up, the bullet decelerates at c_rr*g more than without.
  const std::size_t i = 5;  // 5 ms
  EXPECT_NEAR(run.samples[i].bullet.ax_mps2 - base.samples[i].bullet.ax_mps2, -0.015 * kG,
              0.05 * 0.015 * kG);
  EXPECT_FALSE(run.target_crush.empty());
}

TEST(SmacEffectsRun, SprungMassChangesTheCrushModelsEarlyPulse) {
  const core::Trajectory base = RunSmac(LoadTest("O3"));
  const core::Trajectory soft = RunSmac(LoadTest("O3", {"effects.sprung_frequency_hz=2"}));
  // The body moves away from the push on its suspension: the body accelerometer reads a
  // different lateral pulse than the rigid body's within the first 0.3 s.
  double diff = 0.0;
  for (std::size_t i = 0; i < 300 && i < soft.samples.size(); ++i) {
    diff =
        std::max(diff, std::abs(soft.samples[i].target.ay_mps2 - base.samples[i].target.ay_mps2));
  }
  EXPECT_GT(diff, 0.1);
  // A very stiff body tends to the rigid one (delta-V within 2 %).
  const core::Scenario stiff = LoadTest("O3", {"effects.sprung_frequency_hz=60"});
  EXPECT_NEAR(core::Summarize(RunSmac(stiff), stiff).target.delta_v_mps,
              core::Summarize(base, LoadTest("O3")).target.delta_v_mps,
              0.02 * core::Summarize(base, LoadTest("O3")).target.delta_v_mps);
}

TEST(SmacEffectsRun, TheCrushContactRefusesTheContactLawEffects) {
  for (const char* set : {"effects.contact_damping_N_s_per_m=3000",
                          "effects.progressive_stiffness_N_per_m2=1e6", "effects.ku_over_k=4"}) {
    EXPECT_THROW(RunSmac(LoadTest("O3", {set})), core::InputError) << set;
  }
}

}  // namespace
}  // namespace sideswipe::analytic
