// Benchmark of one scene3d (3-D, Bullet engine) run (issue 5 target: at most 50 ms wall, 40x faster
// than real time): test O3 in rigid mode, 2 s of simulated time (`solver.end_time_s=2`) at the
// scene's fixed step (0.5 ms, 4000 steps) recorded at 1 kHz, scene construction included, through
// the one entry point (models::Run).
#include <benchmark/benchmark.h>

#include "bench/bench_data.h"
#include "core/scenario_loader.h"
#include "models/model_run.h"

static void BM_Scene3dO3(benchmark::State& state) {
  const sideswipe::core::Scenario scenario =
      sideswipe::core::LoadScenario(sideswipe::bench::TestScene("O3"), {"solver.end_time_s=2"});
  for (auto _ : state) {
    const sideswipe::core::Trajectory t =
        sideswipe::models::Run(scenario, sideswipe::models::ModelKind::kScene3d);
    benchmark::DoNotOptimize(t.samples.data());
  }
  state.counters["simulated_s"] = 2.0;
}
BENCHMARK(BM_Scene3dO3)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
