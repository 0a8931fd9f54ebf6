// Verifies the planar model's recordings (analytic/planar_model.h, core::Recording) on staged tests
// O3, O6 and M6 (a stick, a release and a second stick): a run that keeps only the summary's
// reduction gives the summary of the same run with every sample stored, bit for bit; a run that
// keeps only the key instants has the same key instants and events, refuses a summary and stops
// once the corner has slid off the side (O3 struck 1.6 m ahead) with the same key instants; and the
// studies' fast path (no forces, no samples) stays within the convergence requirement of the full
// run that `simulate` makes (forces evaluated at every sample).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "analytic/planar_model.h"
#include "core/errors.h"
#include "core/trajectory_summary.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using sideswipe::testing::LoadTest;

const std::vector<std::string> kTests = {"O3", "O6", "M6"};

/// Every summary value with its name, for one-by-one comparison.
std::vector<std::pair<std::string, double>> Values(const core::Summary& s) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, v] : {std::pair{"bullet", &s.bullet}, std::pair{"target", &s.target}}) {
    const std::string p = std::string(name) + ".";
    out.insert(out.end(), {{p + "peak_ax", v->peak_ax_mps2},
                           {p + "peak_ay", v->peak_ay_mps2},
                           {p + "peak_ay_opposite", v->peak_ay_opposite_mps2},
                           {p + "peak_ax_raw", v->peak_ax_raw_mps2},
                           {p + "peak_ay_raw", v->peak_ay_raw_mps2},
                           {p + "peak_yaw_rate", v->peak_yaw_rate_radps},
                           {p + "peak_roll", v->peak_roll_rad},
                           {p + "delta_v", v->delta_v_mps},
                           {p + "delta_v_end", v->delta_v_end_mps},
                           {p + "delta_v_peak", v->delta_v_peak_mps},
                           {p + "final_x", v->final_x_m},
                           {p + "final_y", v->final_y_m},
                           {p + "final_psi", v->final_psi_rad},
                           {p + "final_speed", v->final_speed_mps}});
  }
  const core::ContactSummary& c = s.contact;
  out.insert(out.end(), {{"contact.reached_common_velocity", c.reached_common_velocity ? 1.0 : 0.0},
                         {"contact.time_to_common_velocity", c.time_to_common_velocity_s},
                         {"contact.separated", c.separated ? 1.0 : 0.0},
                         {"contact.duration", c.duration_s},
                         {"contact.sliding_distance", c.sliding_distance_m},
                         {"contact.damage_length", c.damage_length_m},
                         {"contact.peak_normal_force", c.peak_normal_force_N},
                         {"contact.peak_overlap", c.peak_overlap_m},
                         {"contact.max_crush", c.max_crush_m},
                         {"contact.trace_drop", c.trace_drop_m},
                         {"end_time", s.end_time_s}});
  return out;
}

core::Summary RunAndSummarize(const core::Scenario& sc, bool record_forces,
                              core::Recording recording, core::Trajectory& t) {
  PlanarOptions options;
  options.record_forces = record_forces;
  options.recording = recording;
  SimulatePlanarInto(sc, options, t);
  return core::Summarize(t, sc);
}

TEST(PlanarModelRecording, SummaryWithoutSamplesEqualsSummaryOfTheSamples) {
  // The reduction makes the same operations in the same order on the same sample values as
  // Summarize over the stored samples: equal bit for bit, so no tolerance at all.
  constexpr double kSamePathDifference = 0.0;
  for (const std::string& id : kTests) {
    const core::Scenario sc = LoadTest(id);
    for (const bool forces : {false, true}) {
      core::Trajectory stored, reduced;
      const core::Summary full = RunAndSummarize(sc, forces, core::Recording::kSamples, stored);
      const core::Summary fast = RunAndSummarize(sc, forces, core::Recording::kSummary, reduced);
      EXPECT_TRUE(reduced.samples.empty()) << id;
      EXPECT_EQ(reduced.reduction.size(), stored.samples.size()) << id;
      const auto a = Values(full), b = Values(fast);
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_LE(std::abs(a[i].second - b[i].second), kSamePathDifference)
            << id << (forces ? " with forces: " : ": ") << a[i].first << " " << a[i].second
            << " vs " << b[i].second;
      }
      EXPECT_EQ(full.end_reason, fast.end_reason) << id;
    }
  }
}

TEST(PlanarModelRecording, KeyInstantsRunHasTheSameKeyInstantsAndNoSummary) {
  // Sampling only reads the dense output: the integration, its events and the key instants are
  // the same values with or without it.
  for (const std::string& id : kTests) {
    const core::Scenario sc = LoadTest(id);
    PlanarOptions options;
    options.record_forces = false;
    core::Trajectory stored, keys;
    SimulatePlanarInto(sc, options, stored);
    options.recording = core::Recording::kKeyInstants;
    SimulatePlanarInto(sc, options, keys);
    EXPECT_TRUE(keys.samples.empty() && keys.reduction.empty()) << id;
    EXPECT_EQ(keys.key.min_position_m, stored.key.min_position_m) << id;
    EXPECT_EQ(keys.key.max_position_m, stored.key.max_position_m) << id;
    EXPECT_EQ(keys.key.common_velocity_t_s, stored.key.common_velocity_t_s) << id;
    EXPECT_EQ(keys.key.target_delta_v_common_mps, stored.key.target_delta_v_common_mps) << id;
    EXPECT_EQ(keys.key.separation_t_s, stored.key.separation_t_s) << id;
    EXPECT_EQ(keys.key.steps, stored.key.steps) << id;
    EXPECT_EQ(keys.key.end_reason, stored.key.end_reason) << id;
    ASSERT_EQ(keys.events.size(), stored.events.size()) << id;
    for (std::size_t i = 0; i < keys.events.size(); ++i) {
      EXPECT_EQ(keys.events[i].t_s, stored.events[i].t_s) << id << " " << keys.events[i].what;
    }
    // Nothing to summarise: refused, never a summary of zeros.
    EXPECT_THROW(core::Summarize(keys, sc), core::ModelError) << id;
  }
}

TEST(PlanarModelRecording, KeyInstantsRunStopsWhenTheContactHasEndedForGood) {
  // O3 struck 1.6 m ahead of the target's CG: the corner slides off the front end of the side
  // (about 0.26 s); the full run coasts on for the separation hold, the key-instants run stops
  // there, and every key instant is the same value.
  const core::Scenario sc = LoadTest("O3", {"impact.contact_point_x_m=1.6"});
  PlanarOptions options;
  options.record_forces = false;
  core::Trajectory full, keys;
  SimulatePlanarInto(sc, options, full);
  options.recording = core::Recording::kKeyInstants;
  SimulatePlanarInto(sc, options, keys);
  ASSERT_EQ(full.key.separation_reason, "corner passed the end of the side");
  EXPECT_LT(keys.key.steps, full.key.steps);
  EXPECT_EQ(keys.key.min_position_m, full.key.min_position_m);
  EXPECT_EQ(keys.key.max_position_m, full.key.max_position_m);
  EXPECT_EQ(keys.key.separated, full.key.separated);
  EXPECT_EQ(keys.key.separation_t_s, full.key.separation_t_s);
  EXPECT_EQ(keys.key.peak_normal_force_N, full.key.peak_normal_force_N);
  EXPECT_EQ(keys.key.reached_common_velocity, full.key.reached_common_velocity);
}

TEST(PlanarModelRecording, ScratchReusedAcrossRecordingsKeepsNothingStale) {
  // A Monte Carlo thread reuses one trajectory: a key-instants run after a summary run must not
  // leave the old reduction to be summarised, and a sampled run after it summarises its samples.
  const core::Scenario o3 = LoadTest("O3"), m6 = LoadTest("M6");
  core::Trajectory scratch, fresh;
  RunAndSummarize(o3, false, core::Recording::kSummary, scratch);
  PlanarOptions keys;
  keys.record_forces = false;
  keys.recording = core::Recording::kKeyInstants;
  SimulatePlanarInto(m6, keys, scratch);
  EXPECT_THROW(core::Summarize(scratch, m6), core::ModelError);
  const core::Summary reused = RunAndSummarize(m6, false, core::Recording::kSamples, scratch);
  const core::Summary alone = RunAndSummarize(m6, false, core::Recording::kSummary, fresh);
  EXPECT_EQ(reused.target.peak_ax_mps2, alone.target.peak_ax_mps2);
  EXPECT_EQ(reused.target.delta_v_peak_mps, alone.target.delta_v_peak_mps);
}

TEST(PlanarModelRecording, StudyPathStaysWithinTheConvergenceRequirementOfTheFullRun) {
  // The studies' run takes its accelerations from the dense output's derivative, the full run
  // from the model at each sample: they differ by the interpolant's error, far inside the 0.1 %
  // that docs/model.md asks of any change of the numerics (peaks and delta-V; times are exact).
  constexpr double kConvergenceRequirement = 1e-3;
  for (const std::string& id : kTests) {
    const core::Scenario sc = LoadTest(id);
    core::Trajectory full_t, fast_t;
    const core::Summary full = RunAndSummarize(sc, true, core::Recording::kSamples, full_t);
    const core::Summary fast = RunAndSummarize(sc, false, core::Recording::kSummary, fast_t);
    for (const auto& [name, a, b] :
         {std::tuple{"target.peak_ax", full.target.peak_ax_mps2, fast.target.peak_ax_mps2},
          std::tuple{"target.peak_ay", full.target.peak_ay_mps2, fast.target.peak_ay_mps2},
          std::tuple{"bullet.peak_ax", full.bullet.peak_ax_mps2, fast.bullet.peak_ax_mps2},
          std::tuple{"target.delta_v", full.target.delta_v_mps, fast.target.delta_v_mps},
          std::tuple{"target.delta_v_peak", full.target.delta_v_peak_mps,
                     fast.target.delta_v_peak_mps},
          std::tuple{"sliding_distance", full.contact.sliding_distance_m,
                     fast.contact.sliding_distance_m}}) {
      EXPECT_LE(std::abs(a - b), kConvergenceRequirement * std::abs(a)) << id << " " << name;
    }
    EXPECT_EQ(full.contact.duration_s, fast.contact.duration_s) << id;
  }
}

}  // namespace
}  // namespace sideswipe::analytic
