// Benchmarks one crush-model run (`--model smac`) of test O3 at the default 2 deg ray spacing,
// summary samples only (the studies' setting) and with forces recorded; target at most 5 ms.
#include <benchmark/benchmark.h>

#include "bench/bench_data.h"
#include "core/scenario_loader.h"
#include "models/model_run.h"

namespace {

void BM_SmacO3(benchmark::State& state) {
  const sideswipe::core::Scenario scenario =
      sideswipe::core::LoadScenario(sideswipe::bench::TestScene("O3"), {"smac.ray_spacing_deg=2"});
  const sideswipe::models::RunOptions options{.record_forces = state.range(0) != 0};
  sideswipe::core::Trajectory trajectory;
  for (auto _ : state) {
    sideswipe::models::Run(scenario, sideswipe::models::ModelKind::kSmac, trajectory, options);
    benchmark::DoNotOptimize(trajectory.samples.data());
  }
  state.counters["steps"] = trajectory.key.steps;
}
BENCHMARK(BM_SmacO3)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
