// Verifies Summarize on synthetic trajectories with known answers: signed peaks, the target's
// lateral peak in the push direction (left strike +, right strike -) with the opposite one beside
// it, filtering (a slow pulse keeps its peak, a 1-sample spike is strongly reduced), delta-V of the
// inertial velocity (a pure heading change at constant speed is a delta-V), the key instants used
// for common velocity, duration and sliding distance, and the patch-width default.
#include "core/trajectory_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.h"

namespace sideswipe::core {
namespace {

constexpr double kSampleHz = 1000.0;
// Sums of exact values: only rounding error.
constexpr double kRounding = 1e-9;

/// n samples at 1 kHz, everything at rest, target struck on `side`.
Trajectory MakeTrajectory(int n) {
  Trajectory t;
  t.model = "synthetic";
  t.sample_hz = kSampleHz;
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.t_s = i / kSampleHz;
    t.samples.push_back(s);
  }
  return t;
}

Scenario MakeScenario(StruckSide side) {
  Scenario s;
  s.impact.struck_side = side;
  return s;
}

/// Half-sine pulse of `amplitude` and `duration_s`, starting at t = 0.1 s.
double Pulse(double t_s, double amplitude, double duration_s) {
  const double x = (t_s - 0.1) / duration_s;
  return (x > 0.0 && x < 1.0) ? amplitude * std::sin(std::numbers::pi * x) : 0.0;
}

TEST(TrajectorySummaryTest, SlowPulsePeaksSurviveFilterWithSign) {
  // A 0.5 s half-sine is far below 40 Hz: filtered peak within 0.5 % of the raw one.
  constexpr double kSlowPulseFilterLoss = 0.005;
  Trajectory t = MakeTrajectory(1000);
  for (Sample& s : t.samples) {
    s.target.ax_mps2 = Pulse(s.t_s, 2.0, 0.5);
    s.target.ay_mps2 = Pulse(s.t_s, 1.0, 0.5) - Pulse(s.t_s - 0.5, 0.3, 0.2);
    s.bullet.ax_mps2 = -Pulse(s.t_s, 2.5, 0.5);
  }
  const Summary left = Summarize(t, MakeScenario(StruckSide::kLeft));
  EXPECT_NEAR(left.target.peak_ax_mps2, 2.0, 2.0 * kSlowPulseFilterLoss);
  EXPECT_NEAR(left.target.peak_ax_raw_mps2, 2.0, 1e-3);
  EXPECT_NEAR(left.bullet.peak_ax_mps2, -2.5, 2.5 * kSlowPulseFilterLoss);
  EXPECT_NEAR(left.target.peak_ay_mps2, 1.0, kSlowPulseFilterLoss);
  EXPECT_NEAR(left.target.peak_ay_opposite_mps2, -0.3, 0.3 * 0.02);  // 0.2 s pulse: 2 %

  // Struck on the right the push is -y: the positive pulse becomes the "opposite" one.
  const Summary right = Summarize(t, MakeScenario(StruckSide::kRight));
  EXPECT_NEAR(right.target.peak_ay_mps2, -0.3, 0.3 * 0.02);
  EXPECT_NEAR(right.target.peak_ay_opposite_mps2, 1.0, kSlowPulseFilterLoss);
}

TEST(TrajectorySummaryTest, SpikeIsFilteredAndZeroStartIsPadded) {
  // A one-sample spike at t = 0 carries little energy below 40 Hz; the 0.1 s zero pad in front
  // means it is not mirrored into a step by the odd extension. Filtered peak < 10 % of the raw.
  Trajectory t = MakeTrajectory(300);
  t.samples[0].target.ax_mps2 = 5.0;
  const Summary s = Summarize(t, MakeScenario(StruckSide::kLeft));
  EXPECT_DOUBLE_EQ(s.target.peak_ax_raw_mps2, 5.0);
  EXPECT_LT(std::abs(s.target.peak_ax_mps2), 0.5);
}

TEST(TrajectorySummaryTest, DeltaVOfInertialVelocity) {
  // Constant body speed 2 m/s while the heading turns by 90 degrees: |dV| = 2*sqrt(2) m/s.
  Trajectory t = MakeTrajectory(101);
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    t.samples[i].bullet.u_mps = 2.0;
    t.samples[i].bullet.psi_rad = 0.5 * std::numbers::pi * static_cast<double>(i) / 100.0;
    t.samples[i].target.u_mps = i < 50 ? 0.0 : 1.0;
  }
  t.key.reached_common_velocity = false;
  const Summary s = Summarize(t, MakeScenario(StruckSide::kLeft));
  EXPECT_NEAR(s.bullet.delta_v_end_mps, 2.0 * std::sqrt(2.0), kRounding);
  EXPECT_NEAR(s.bullet.delta_v_peak_mps, 2.0 * std::sqrt(2.0), kRounding);
  EXPECT_NEAR(s.bullet.delta_v_mps, 2.0 * std::sqrt(2.0), kRounding);  // no common velocity
  EXPECT_NEAR(s.target.delta_v_mps, 1.0, kRounding);
  EXPECT_NEAR(s.bullet.final_speed_mps, 2.0, kRounding);
}

TEST(TrajectorySummaryTest, KeyInstantsAndDamageLength) {
  Trajectory t = MakeTrajectory(2000);
  t.key.reached_common_velocity = true;
  t.key.common_velocity_t_s = 0.8123;
  t.key.target_delta_v_common_mps = 0.86;
  t.key.bullet_delta_v_common_mps = 0.9;
  t.key.separated = true;
  t.key.separation_t_s = 1.5;
  t.key.min_position_m = -0.2;
  t.key.max_position_m = 0.36;
  t.key.peak_normal_force_N = 4000.0;
  t.key.end_reason = "separated";
  t.samples[10].contact.max_crush_m = 0.01;
  Scenario scenario = MakeScenario(StruckSide::kLeft);
  const Summary s = Summarize(t, scenario);
  EXPECT_DOUBLE_EQ(s.contact.time_to_common_velocity_s, 0.8123);
  EXPECT_DOUBLE_EQ(s.target.delta_v_mps, 0.86);
  EXPECT_DOUBLE_EQ(s.bullet.delta_v_mps, 0.9);
  EXPECT_DOUBLE_EQ(s.contact.duration_s, 1.5);
  EXPECT_NEAR(s.contact.sliding_distance_m, 0.56, kRounding);
  EXPECT_DOUBLE_EQ(s.contact.patch_width_m, 0.15);  // default when none measured
  EXPECT_NEAR(s.contact.damage_length_m, 0.71, kRounding);
  EXPECT_DOUBLE_EQ(s.contact.max_crush_m, 0.01);
  EXPECT_EQ(s.end_reason, "separated");

  scenario.measured.patch_width_m = 0.13;
  t.key.separated = false;
  const Summary measured_patch = Summarize(t, scenario);
  EXPECT_NEAR(measured_patch.contact.damage_length_m, 0.69, kRounding);
  EXPECT_DOUBLE_EQ(measured_patch.contact.duration_s, 1.999);  // last sample without separation
}

TEST(TrajectorySummaryTest, EmptyTrajectoryIsModelError) {
  EXPECT_THROW(Summarize(Trajectory{}, Scenario{}), ModelError);
}

}  // namespace
}  // namespace sideswipe::core
