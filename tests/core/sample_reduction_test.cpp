// Verifies core::SampleReduction: it keeps the raw peaks of both signs, the velocity of the first
// sample and the largest and last delta-V, the last pose and the padded accelerations; a trajectory
// that carries only the reduction summarises to the same values as one with the samples; Reset
// forgets the previous run.
#include "core/sample_reduction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/trajectory.h"
#include "core/trajectory_summary.h"

namespace sideswipe::core {
namespace {

constexpr double kSampleHz = 1000.0;

/// 400 samples: a slow a_x pulse on the target, a_y of both signs, the bullet turning at 2 m/s.
Trajectory MakeTrajectory() {
  Trajectory t;
  t.model = "synthetic";
  t.sample_hz = kSampleHz;
  for (int i = 0; i < 400; ++i) {
    Sample s;
    s.t_s = i / kSampleHz;
    const double x = s.t_s / 0.4;
    s.target.ax_mps2 = 1.5 * std::sin(std::numbers::pi * x);
    s.target.ay_mps2 = 0.4 * std::sin(2.0 * std::numbers::pi * x);
    s.bullet.u_mps = 2.0;
    s.bullet.psi_rad = 0.25 * std::numbers::pi * x;
    s.bullet.x_m = 0.002 * i;
    s.contact.state = i < 200 ? ContactState::kSliding : ContactState::kOpen;
    s.contact.trace_drop_m = i < 200 ? 0.001 * i : 1.0;  // the open samples do not count
    t.samples.push_back(s);
  }
  return t;
}

TEST(SampleReduction, KeepsPeaksOfBothSignsAndTheFirstVelocity) {
  const Trajectory t = MakeTrajectory();
  SampleReduction r;
  r.Reset(kSampleHz);
  for (const Sample& s : t.samples) r.Add(s);
  EXPECT_EQ(r.size(), t.samples.size());
  EXPECT_EQ(r.pad(), 100u);  // 0.1 s at 1 kHz
  EXPECT_EQ(r.accelerations().size(), (r.pad() + t.samples.size()) * SampleReduction::kLanes);
  EXPECT_EQ(r.accelerations()[0], 0.0);
  // Sample values are selected, never computed: exact.
  double max_ay = 0.0, min_ay = 0.0;
  for (const Sample& s : t.samples) {
    max_ay = std::max(max_ay, s.target.ay_mps2);
    min_ay = std::min(min_ay, s.target.ay_mps2);
  }
  EXPECT_EQ(r.target().max_ay_raw_mps2, max_ay);
  EXPECT_EQ(r.target().min_ay_raw_mps2, min_ay);
  EXPECT_EQ(r.bullet().v0_x_mps, 2.0);
  EXPECT_EQ(r.bullet().last_x_m, t.samples.back().bullet.x_m);
  EXPECT_EQ(r.last_t_s(), t.samples.back().t_s);
  EXPECT_EQ(r.trace_drop_m(), 0.001 * 199);
  // A quarter turn at 2 m/s (almost: the last sample is at 399/400 of it): |dV| = 2*2 sin(psi/2).
  constexpr double kRounding = 1e-12;
  const double psi_end = t.samples.back().bullet.psi_rad;
  EXPECT_NEAR(r.bullet().delta_v_end_mps, 4.0 * std::sin(0.5 * psi_end), kRounding);
  EXPECT_EQ(r.bullet().delta_v_peak_mps, r.bullet().delta_v_end_mps);

  r.Reset(kSampleHz);
  EXPECT_TRUE(r.empty());
  EXPECT_EQ(r.bullet().delta_v_peak_mps, 0.0);
  EXPECT_EQ(r.accelerations().size(), r.pad() * SampleReduction::kLanes);
}

TEST(SampleReduction, ReductionAloneSummarisesLikeTheSamples) {
  // The same Add calls on the same samples: the same summary bit for bit.
  const Trajectory with_samples = MakeTrajectory();
  Trajectory reduced = with_samples;
  reduced.samples.clear();
  reduced.reduction.Reset(kSampleHz);
  for (const Sample& s : with_samples.samples) reduced.reduction.Add(s);
  Scenario scenario;
  for (const StruckSide side : {StruckSide::kLeft, StruckSide::kRight}) {
    scenario.impact.struck_side = side;
    const Summary a = Summarize(with_samples, scenario), b = Summarize(reduced, scenario);
    EXPECT_EQ(a.target.peak_ax_mps2, b.target.peak_ax_mps2);
    EXPECT_EQ(a.target.peak_ay_mps2, b.target.peak_ay_mps2);
    EXPECT_EQ(a.target.peak_ay_opposite_mps2, b.target.peak_ay_opposite_mps2);
    EXPECT_EQ(a.target.peak_ay_raw_mps2, b.target.peak_ay_raw_mps2);
    EXPECT_EQ(a.bullet.delta_v_peak_mps, b.bullet.delta_v_peak_mps);
    EXPECT_EQ(a.bullet.final_speed_mps, b.bullet.final_speed_mps);
    EXPECT_EQ(a.contact.trace_drop_m, b.contact.trace_drop_m);
    EXPECT_EQ(a.end_time_s, b.end_time_s);
  }
}

}  // namespace
}  // namespace sideswipe::core
