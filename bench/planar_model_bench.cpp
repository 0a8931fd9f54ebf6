// Benchmark of one planar-model run as the studies make it: test O3 at k = 110 lbf/in to 3 s
// (`solver.end_time_s=3`), record_forces off, the Trajectory reused. The counter
// `peak_ax_rel_diff` is the relative difference of the target's filtered peak a_x against a run
// with a 100x smaller largest step and 100x tighter tolerances (docs/model.md asks < 0.1 %).
// BM_PlanarO3WithRollTo3s: the same run with `effects.body_roll=true` (docs/body-roll.md; issue 16
// asks for at most 3x BM_PlanarO3To3s).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "bench/bench_data.h"
#include "core/scenario_loader.h"
#include "core/trajectory_summary.h"
#include "models/model_run.h"

namespace {

using namespace sideswipe;

/// Refinement factor of the reference run's largest step and tolerances [-].
constexpr double kRefinement = 100.0;

/// Test O3 at k = 110 lbf/in to 3 s.
core::Scenario LoadO3To3s() {
  return core::LoadScenario(bench::TestScene("O3"),
                            {"contact.stiffness_lbf_per_in=110", "solver.end_time_s=3"});
}

void RunPlanarO3To3s(benchmark::State& state, bool roll) {
  std::vector<std::string> set = {"contact.stiffness_lbf_per_in=110", "solver.end_time_s=3"};
  if (roll) set.push_back("effects.body_roll=true");
  const core::Scenario scenario = core::LoadScenario(bench::TestScene("O3"), set);
  const models::RunOptions options{.record_forces = false};
  core::Trajectory trajectory;
  for (auto _ : state) {
    models::Run(scenario, models::ModelKind::kSpring, trajectory, options);
    benchmark::DoNotOptimize(trajectory.key.max_position_m);
  }
  const double peak = core::Summarize(trajectory, scenario).target.peak_ax_mps2;
  core::Scenario fine = scenario;
  fine.solver.max_step_s /= kRefinement;
  fine.solver.rel_tolerance /= kRefinement;
  fine.solver.abs_tolerance /= kRefinement;
  fine.solver.max_steps *= static_cast<int>(kRefinement);
  core::Trajectory reference;
  models::Run(fine, models::ModelKind::kSpring, reference, options);
  const double peak_fine = core::Summarize(reference, fine).target.peak_ax_mps2;
  state.counters["peak_ax_rel_diff"] = std::abs(peak - peak_fine) / std::abs(peak_fine);
  state.counters["steps"] = trajectory.key.steps;
}
void BM_PlanarO3To3s(benchmark::State& state) { RunPlanarO3To3s(state, false); }
void BM_PlanarO3WithRollTo3s(benchmark::State& state) { RunPlanarO3To3s(state, true); }
BENCHMARK(BM_PlanarO3To3s)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanarO3WithRollTo3s)->Unit(benchmark::kMicrosecond);

/// The same run with its summary (filtered peaks, delta-V) as the studies that summarise a run
/// make it (the Monte Carlo, sensitivity, posterior): no samples stored, only their reduction
/// (core::Recording::kSummary). Issue 15 target: at most 100 us.
void BM_PlanarO3To3sWithSummary(benchmark::State& state) {
  const core::Scenario scenario = LoadO3To3s();
  const models::RunOptions options{.record_forces = false, .recording = core::Recording::kSummary};
  core::Trajectory trajectory;
  for (auto _ : state) {
    models::Run(scenario, models::ModelKind::kSpring, trajectory, options);
    const core::Summary summary = core::Summarize(trajectory, scenario);
    benchmark::DoNotOptimize(summary.target.peak_ax_mps2);
  }
  state.counters["samples"] = static_cast<double>(trajectory.reduction.size());
}
BENCHMARK(BM_PlanarO3To3sWithSummary)->Unit(benchmark::kMicrosecond);

/// The same run on the brush tires (docs/tires.md): issue 23 asks for at most twice the Coulomb
/// run above.
void BM_PlanarO3BrushTo3sWithSummary(benchmark::State& state) {
  const core::Scenario scenario = core::LoadScenario(
      sideswipe::bench::TestScene("O3"),
      {"contact.stiffness_lbf_per_in=110", "solver.end_time_s=3", "tires.model=brush"});
  const models::RunOptions options{.record_forces = false, .recording = core::Recording::kSummary};
  core::Trajectory trajectory;
  for (auto _ : state) {
    models::Run(scenario, models::ModelKind::kSpring, trajectory, options);
    const core::Summary summary = core::Summarize(trajectory, scenario);
    benchmark::DoNotOptimize(summary.target.peak_ax_mps2);
  }
  state.counters["steps"] = static_cast<double>(trajectory.key.steps);
}
BENCHMARK(BM_PlanarO3BrushTo3sWithSummary)->Unit(benchmark::kMicrosecond);

/// The summary alone of that run.
void BM_SummaryO3To3s(benchmark::State& state) {
  const core::Scenario scenario = LoadO3To3s();
  const core::Trajectory trajectory =
      models::Run(scenario, models::ModelKind::kSpring, {.record_forces = false});
  for (auto _ : state) {
    const core::Summary summary = core::Summarize(trajectory, scenario);
    benchmark::DoNotOptimize(summary.target.peak_ax_mps2);
  }
}
BENCHMARK(BM_SummaryO3To3s)->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {

// The same run with the target braked at 0.15 g (docs/driver-inputs.md): issue 13 asks for it
// within 1.5x of the free-rolling run above.
void BM_PlanarO3BrakedTargetTo3s(benchmark::State& state) {
  const core::Scenario scenario = core::LoadScenario(
      sideswipe::bench::TestScene("O3"),
      {"contact.stiffness_lbf_per_in=110", "solver.end_time_s=3", "target.driver.brake_g=0.15"});
  const models::RunOptions options{.record_forces = false};
  core::Trajectory trajectory;
  for (auto _ : state) {
    models::Run(scenario, models::ModelKind::kSpring, trajectory, options);
    benchmark::DoNotOptimize(trajectory.key.max_position_m);
  }
  state.counters["steps"] = trajectory.key.steps;
}
BENCHMARK(BM_PlanarO3BrakedTargetTo3s)->Unit(benchmark::kMicrosecond);

}  // namespace
