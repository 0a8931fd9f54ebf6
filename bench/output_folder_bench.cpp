// Benchmark of the output protocol alone (docs/outputs.md), as `simulate` pays it on every run
// into its own folder: the place checks, the lock, the ownership check of the old folder (two
// files and the marker), a staging folder, the marker written and the exchange, with the two
// files of a run (small here: their writing is not the protocol's cost). The issue "Never lose a
// user's file" allows it 1 ms.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

#include "core/output_folder.h"

namespace {

using namespace sideswipe;

void BM_OutputFolderReplaceOwnFolder(benchmark::State& state) {
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / "sideswipe_bench_output_folder";
  std::filesystem::remove_all(root);
  core::OutputRequest request;
  request.command = "simulate";
  request.version = "bench";
  request.inputs = {root / "scene.toml"};
  for (auto _ : state) {
    core::OutputFolder folder(root / "O3", request);
    std::ofstream(folder.staging() / "summary.json") << "{}\n";
    std::ofstream(folder.staging() / "timeseries.csv") << "t_s\n0\n";
    folder.Commit();
  }
  std::filesystem::remove_all(root);
}
BENCHMARK(BM_OutputFolderReplaceOwnFolder)->Unit(benchmark::kMicrosecond);

}  // namespace
