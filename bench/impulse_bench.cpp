// Benchmarks of the impulse model (analytic/impulse_model.h): the impulse solution itself over the
// seven staged tests (placement at first contact and Brach's 2x2 solve; issue 13 asks under 20 us
// per case), and one whole `--model impulse` run of O3 (the post-impact motion on the tires, to the
// separation hold), record_forces off, the Trajectory reused, like the planar benchmark.
#include <benchmark/benchmark.h>

#include <vector>

#include "analytic/impulse_model.h"
#include "bench/bench_data.h"
#include "core/scenario_loader.h"
#include "models/model_run.h"

namespace {

using namespace sideswipe;

std::vector<core::Scenario> StagedTests() {
  std::vector<core::Scenario> out;
  for (const char* id : {"M2", "M4", "M6", "O2", "O3", "O4", "O6"}) {
    out.push_back(core::LoadScenario(bench::TestScene(id)));
  }
  return out;
}

/// One iteration solves all seven cases; the per-case time is the reported time / 7.
void BM_ImpulseSolutionSevenCases(benchmark::State& state) {
  const std::vector<core::Scenario> tests = StagedTests();
  for (auto _ : state) {
    for (const core::Scenario& sc : tests) {
      const analytic::ImpulseSolution s =
          analytic::SolveImpulse(analytic::ImpulseProblemAtFirstContact(sc));
      benchmark::DoNotOptimize(s.normal_impulse_Ns);
    }
  }
  // Seconds per case (kIsRate | kInvert of the case count); printed in s, e.g. 1.2u = 1.2 us.
  state.counters["per_case"] = benchmark::Counter(
      static_cast<double>(tests.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ImpulseSolutionSevenCases)->Unit(benchmark::kMicrosecond);

void BM_ImpulseRunO3(benchmark::State& state) {
  const core::Scenario scenario = core::LoadScenario(bench::TestScene("O3"));
  const models::RunOptions options{.record_forces = false};
  core::Trajectory trajectory;
  for (auto _ : state) {
    models::Run(scenario, models::ModelKind::kImpulse, trajectory, options);
    benchmark::DoNotOptimize(trajectory.key.target_delta_v_common_mps);
  }
  state.counters["steps"] = trajectory.key.steps;
}
BENCHMARK(BM_ImpulseRunO3)->Unit(benchmark::kMicrosecond);

}  // namespace
