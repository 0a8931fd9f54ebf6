// Benchmarks of the diagnosis (issue 12 item 5: one time-series diagnosis including discovery at
// most 10 s on 2 cores): the library stage and verdict on noise-only data (no discovery: it is
// explained), and a full diagnosis of data with each spring-model truth outside the library
// (library, verdict, discovery from the library's model and from the base, carry-over to M6).
// Synthetic data are made once, outside the timed loop. Report writing and plots are left out.
// The series diagnosis (issue 12 item 5: seven scalar cases at most 120 s) runs on the paper's
// seven tests with a small evaluation budget and one round (the library's body-on-wheels effect
// and discovery as the terms), so that the benchmark measures the cost per model run and of the
// screening; the full run's time is in the report (docs/series.md "Speed").
#include <benchmark/benchmark.h>

#include "bench/bench_data.h"
#include "core/scenario_loader.h"
#include "diagnose/diagnosis.h"
#include "diagnose/series.h"
#include "diagnose/synthetic_data.h"

namespace {

using namespace sideswipe;

diagnose::MeasuredCase Case(const std::string& id, const std::string& effect,
                            std::vector<std::pair<std::string, double>> params,
                            std::uint64_t seed) {
  diagnose::MeasuredCase m;
  m.scenario = core::LoadScenario(bench::TestScene(id));
  diagnose::SynthOptions o;
  o.effect = effect;
  o.params = std::move(params);
  o.seed = seed;
  m.series = core::ParseMeasuredCsv(diagnose::MakeSyntheticCsv(m.scenario, o), id + ".csv");
  return m;
}

void BM_DiagnoseNoiseOnlyO4(benchmark::State& state) {
  const diagnose::MeasuredCase m = Case("O4", "none", {}, 5);
  int runs = 0;
  for (auto _ : state) {
    const diagnose::DiagnosisResult r = diagnose::Diagnose(m);
    runs = r.model_runs;
    benchmark::DoNotOptimize(r.gap_after);
  }
  state.counters["model_runs"] = runs;
}
BENCHMARK(BM_DiagnoseNoiseOnlyO4)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

/// A full diagnosis of O4 with a truth outside the library, M6 as the carry-over case.
void DiagnoseTruth(benchmark::State& state, const std::string& effect, const std::string& param,
                   double value) {
  const diagnose::MeasuredCase m = Case("O4", effect, {{param, value}}, 101);
  const diagnose::MeasuredCase second = Case("M6", effect, {{param, value}}, 102);
  int runs = 0;
  for (auto _ : state) {
    const diagnose::DiagnosisResult r = diagnose::Diagnose(m, {}, {second});
    runs = r.model_runs;
    benchmark::DoNotOptimize(r.gap_after);
  }
  state.counters["model_runs"] = runs;
}
BENCHMARK_CAPTURE(DiagnoseTruth, BrakedTargetO4, "braked_target", "braked_target_mu", 0.1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(DiagnoseTruth, CorneringTiresO4, "cornering_tires",
                  "cornering_coefficient_per_rad", 8.0)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(DiagnoseTruth, SpeedFrictionO4, "speed_friction", "friction_speed_slope_s_per_m",
                  -0.5)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
// A truth of a feature the term library does not offer (docs/diagnosis.md "Proof outside the
// library").
BENCHMARK_CAPTURE(DiagnoseTruth, LoadingFrictionO4, "loading_friction", "friction_loading_share",
                  0.4)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

void BM_SeriesSevenScalarTestsSmallBudget(benchmark::State& state) {
  std::vector<diagnose::MeasuredCase> cases;
  for (const char* id : {"M2", "M4", "M6", "O2", "O3", "O4", "O6"}) {
    cases.push_back({core::LoadScenario(bench::TestScene(id)), std::nullopt});
  }
  diagnose::SeriesOptions o;
  o.terms = {"sprung_mass_compliance", diagnose::kDiscoveryTerms};
  o.max_rounds = 1;
  o.fit_evaluations = 60;
  o.heldout_evaluations = 20;
  o.stability_runs = 0;  // one search: the stability re-runs repeat it on perturbations
  long runs = 0;
  for (auto _ : state) {
    const diagnose::SeriesResult r = diagnose::DiagnoseSeries(cases, o);
    runs = r.model_runs;
    benchmark::DoNotOptimize(r.chi2_final);
  }
  state.counters["model_runs"] = static_cast<double>(runs);
}
BENCHMARK(BM_SeriesSevenScalarTestsSmallBudget)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
