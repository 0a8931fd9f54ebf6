// Benchmarks of the studies (issue 3 targets): tuning one test (<= 10 ms), a 26-angle sweep of one
// test (<= 0.3 s), a 10,000-sample reconstruction on 2 threads (<= 20 s) and the computation of
// `reproduce` without renders or 3-D parts (<= 60 s): the seven runs at the scene stiffness and
// every study of the report (tuning, full runs, speed-angle families, sensitivity, 2000-sample
// reconstruction). Report writing and gnuplot are left out (time them with the CLI). The
// EDSMAC-speed study of the report and the smac tuning have their own figures (the reproduce
// figure leaves the former out, so that it keeps measuring the same work).
#include <benchmark/benchmark.h>

#include <vector>

#include "analytic/planar_model.h"
#include "bench/bench_data.h"
#include "core/scenario_loader.h"
#include "studies/edsmac_speed.h"
#include "studies/model_tuning.h"
#include "studies/paper_reproduction.h"
#include "studies/posterior.h"
#include "studies/reconstruction.h"
#include "studies/speed_for_angle.h"
#include "studies/stiffness_tuning.h"

namespace {

using namespace sideswipe;

const std::vector<std::string> kTests = {"M2", "M4", "M6", "O2", "O3", "O4", "O6"};

void BM_TuneO3(benchmark::State& state) {
  const core::Scenario scenario = core::LoadScenario(bench::TestScene("O3"));
  core::Trajectory scratch;
  int iterations = 0;
  for (auto _ : state) {
    const studies::TuneResult r = studies::TuneStiffness(scenario, {}, scratch);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.k_N_per_m);
  }
  state.counters["simulations"] = iterations;
}
BENCHMARK(BM_TuneO3)->Unit(benchmark::kMillisecond);

void BM_TuneSmacO3(benchmark::State& state) {
  const core::Scenario scenario = core::LoadScenario(bench::TestScene("O3"));
  studies::ModelTuneOptions options;
  options.model = models::ModelKind::kSmac;
  core::Trajectory scratch;
  int iterations = 0;
  for (auto _ : state) {
    const studies::ModelTuneResult r = studies::TuneModel(scenario, options, scratch);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["simulations"] = iterations;
}
BENCHMARK(BM_TuneSmacO3)->Unit(benchmark::kMillisecond);

void BM_EdsmacSpeedStudy(benchmark::State& state) {
  std::vector<core::Scenario> scenarios;
  for (const std::string& id : kTests)
    scenarios.push_back(core::LoadScenario(bench::TestScene(id)));
  for (auto _ : state) {
    const studies::EdsmacSpeedStudy r = studies::RunEdsmacSpeedStudy(scenarios);
    benchmark::DoNotOptimize(r.mean_smac_over_test);
  }
}
BENCHMARK(BM_EdsmacSpeedStudy)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

void BM_Sweep26AnglesO3(benchmark::State& state) {
  const core::Scenario scenario = core::LoadScenario(bench::TestScene("O3"));
  studies::SweepOptions options;  // 5:30:1 deg, 26 angles, at the scene's k
  core::Trajectory scratch;
  int evaluations = 0;
  for (auto _ : state) {
    const studies::SpeedAngleFamily family =
        studies::SweepSpeedForAngle(scenario, options, scratch);
    evaluations = family.evaluations;
    benchmark::DoNotOptimize(family.points.data());
  }
  state.counters["simulations"] = evaluations;
}
BENCHMARK(BM_Sweep26AnglesO3)->Unit(benchmark::kMillisecond);

void BM_Reconstruct10kSamples2Threads(benchmark::State& state) {
  const core::Scenario scenario = core::LoadScenario(bench::TestScene("O4"));
  studies::ReconstructOptions options;
  options.samples = 10000;
  options.threads = 2;
  int evaluations = 0;
  for (auto _ : state) {
    const studies::ReconstructResult r = studies::Reconstruct(scenario, options);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.closing_speed_mps.p50);
  }
  state.counters["simulations"] = evaluations;
}
BENCHMARK(BM_Reconstruct10kSamples2Threads)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

void BM_PosteriorO4(benchmark::State& state) {
  // One posterior reconstruction of O4 (docs/reconstruction.md): 1000 samples, root solve,
  // the [measured] damage length exact, 2 threads.
  const core::Scenario scenario = core::LoadScenario(bench::TestScene("O4"));
  studies::PosteriorOptions options;
  options.samples = 1000;
  options.threads = 2;
  int evaluations = 0;
  double ess = 0.0;
  for (auto _ : state) {
    const studies::PosteriorResult r = studies::ReconstructPosterior(scenario, options);
    evaluations = r.evaluations;
    ess = r.effective_samples;
    benchmark::DoNotOptimize(r.closing_speed_mps.p50);
  }
  state.counters["simulations"] = evaluations;
  state.counters["effective_samples"] = ess;
}
BENCHMARK(BM_PosteriorO4)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

void BM_ReproduceWithoutRenders(benchmark::State& state) {
  std::vector<core::Scenario> scenarios;
  for (const std::string& id : kTests)
    scenarios.push_back(core::LoadScenario(bench::TestScene(id)));
  for (auto _ : state) {
    for (const core::Scenario& s : scenarios) {
      benchmark::DoNotOptimize(analytic::SimulatePlanar(s).samples.size());
    }
    studies::PaperReproductionOptions options;
    options.edsmac_speed = false;  // BM_EdsmacSpeedStudy
    const studies::PaperReproduction r = studies::RunPaperReproduction(scenarios, options);
    benchmark::DoNotOptimize(r.tests.size());
  }
}
BENCHMARK(BM_ReproduceWithoutRenders)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
