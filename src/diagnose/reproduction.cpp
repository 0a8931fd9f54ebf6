// All studies of `reproduce` (see reproduction.h).
#include "diagnose/reproduction.h"

#include <exception>

namespace sideswipe::diagnose {

Reproduction RunReproduction(const std::vector<core::Scenario>& scenarios,
                             const studies::ReproductionOptions& options) {
  Reproduction r;
  r.studies = studies::RunReproductionStudies(scenarios, options);
  if (!options.diagnoses) {
    r.diagnosis.left_out = true;
    r.series_error = "left out by `reproduce --quick` (docs/architecture.md)";
    return r;
  }
  if (options.studies.progress) options.studies.progress("diagnosis", 0, 1);
  r.diagnosis = RunReproductionDiagnosis(r.studies.runs);
  if (options.studies.progress) options.studies.progress("series diagnosis", 0, 1);
  std::vector<MeasuredCase> cases;
  for (const studies::SceneRun& run : r.studies.runs) cases.push_back({run.scenario, std::nullopt});
  try {
    SeriesOptions series;
    series.stability_runs = options.series_stability_runs;
    r.series = DiagnoseSeries(cases, series);
  } catch (const std::exception& e) {
    r.series_error = e.what();
  }
  return r;
}

}  // namespace sideswipe::diagnose
