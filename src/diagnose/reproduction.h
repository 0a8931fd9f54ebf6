// Everything `sideswipe reproduce` computes, in one value: the studies (studies/
// reproduction_results.h) and the diagnosis cases (reproduction_diagnosis.h), and the one function
// that runs them all. The report (src/report/) turns the value into Markdown, CSV and plots; the
// CLI renders the animation from its runs afterwards.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "diagnose/reproduction_diagnosis.h"
#include "diagnose/series.h"
#include "studies/reproduction_results.h"

namespace sideswipe::diagnose {

struct Reproduction {
  studies::ReproductionResults studies;
  ReproductionDiagnosis diagnosis;
  /// The staged tests diagnosed as one series on their measured scalars (docs/series.md), or
  /// nothing with the reason in `series_error`.
  std::optional<SeriesResult> series;
  std::string series_error;
};

/// Runs every study of `reproduce` on `scenarios`, then the diagnoses (progress through
/// `options.studies.progress`, stage "diagnosis"). Never throws a ModelError: failures are in the
/// value.
Reproduction RunReproduction(const std::vector<core::Scenario>& scenarios,
                             const studies::ReproductionOptions& options);

}  // namespace sideswipe::diagnose
