// All studies of `reproduce` (see reproduction.h).
#include "diagnose/reproduction.h"

namespace sideswipe::diagnose {

Reproduction RunReproduction(const std::vector<core::Scenario>& scenarios,
                             const studies::ReproductionOptions& options) {
  Reproduction r;
  r.studies = studies::RunReproductionStudies(scenarios, options);
  if (options.studies.progress) options.studies.progress("diagnosis", 0, 1);
  r.diagnosis = RunReproductionDiagnosis(r.studies.runs);
  return r;
}

}  // namespace sideswipe::diagnose
