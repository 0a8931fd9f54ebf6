// Benchmarks one crush-model run (`--model smac`) of test O3 at the default 2 deg ray spacing,
// summary samples only (the studies' setting) and with forces recorded; target at most 5 ms.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "analytic/planar_model.h"
#include "core/scenario_loader.h"

namespace {

sideswipe::core::Scenario LoadO3() {
  const std::filesystem::path root = std::filesystem::path(__FILE__).parent_path().parent_path();
  return sideswipe::core::LoadScenario((root / "data" / "tests" / "O3.toml").string(),
                                       {"smac.ray_spacing_deg=2"});
}

void BM_SmacO3(benchmark::State& state) {
  const sideswipe::core::Scenario scenario = LoadO3();
  sideswipe::analytic::PlanarOptions options;
  options.contact_model = sideswipe::analytic::ContactModel::kSmac;
  options.record_forces = state.range(0) != 0;
  sideswipe::core::Trajectory trajectory;
  for (auto _ : state) {
    sideswipe::analytic::SimulatePlanarInto(scenario, options, trajectory);
    benchmark::DoNotOptimize(trajectory.samples.data());
  }
  state.counters["steps"] = trajectory.key.steps;
}
BENCHMARK(BM_SmacO3)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
