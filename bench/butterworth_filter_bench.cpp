// Benchmarks the zero-phase 40 Hz Butterworth filter on recorded-length signals (1 kHz, 1-6 s),
// the per-channel cost of every summary.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/butterworth_filter.h"

static void BM_LowPassZeroPhase(benchmark::State& state) {
  std::vector<double> x(static_cast<std::size_t>(state.range(0)));
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.01 * static_cast<double>(i));
  for (auto _ : state) {
    benchmark::DoNotOptimize(sideswipe::core::LowPassZeroPhase(x, 40.0, 1000.0));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LowPassZeroPhase)->Arg(1000)->Arg(6000);
