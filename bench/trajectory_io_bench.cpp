// Benchmark of writing the 6 s time history of O3 (6001 samples, 60 columns, about 1.7 MB) as
// `simulate` writes it: the one CSV writer through an atomic file. Issue "fast start" measured this
// at about a third of a whole `simulate` process.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bench/bench_data.h"
#include "core/scenario_loader.h"
#include "core/trajectory_io.h"
#include "models/model_run.h"

namespace {

using namespace sideswipe;

void BM_WriteTimeseriesCsvO3(benchmark::State& state) {
  const core::Scenario scenario = core::LoadScenario(bench::TestScene("O3"));
  const core::Trajectory trajectory = models::Run(scenario, models::ModelKind::kSpring);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "sideswipe_bench_timeseries.csv";
  for (auto _ : state) core::WriteTimeseriesCsv(path, trajectory);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  state.counters["samples"] = static_cast<double>(trajectory.samples.size());
  std::filesystem::remove(path);
}
BENCHMARK(BM_WriteTimeseriesCsvO3)->Unit(benchmark::kMillisecond);

}  // namespace
