// Presentation of a series diagnosis (series.h; docs/series.md): the mean errors per quantity of
// the paper's model, the series fit and its leave-one-test-out prediction, and the Markdown report
// (verdict, candidates, per-test parameters, per test and quantity before / after / predicted,
// the paper's own account weighed, what the data cannot decide).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/paper_reference.h"
#include "diagnose/series.h"

namespace sideswipe::report {

/// Mean signed and mean absolute relative errors (model - measured) / |measured| of one quantity
/// over the tests that measured it.
struct SeriesErrorSummary {
  std::string quantity;  ///< "peak_ax", ...
  int tests = 0;
  double paper_mean = 0.0, paper_abs = 0.0;
  double fitted_mean = 0.0, fitted_abs = 0.0;
  double predicted_mean = 0.0, predicted_abs = 0.0;
  int predicted_tests = 0;     ///< Tests whose prediction was not tuned to this quantity.
  std::optional<double> goal;  ///< Issue 12 goal on the mean absolute error [-].
};

/// The five Table 3 quantities (peak a_x, peak a_y, delta-V, duration, damage length).
std::vector<SeriesErrorSummary> SeriesErrors(const diagnose::SeriesResult& result);

/// True when every quantity with a goal meets it with the series fit.
bool SeriesMeetsGoals(const std::vector<SeriesErrorSummary>& errors);

/// The Markdown report. `heading` is the prefix of its top heading ("#", "##"); `paper` (may be
/// null) gives the paper's own peak a_x errors.
std::string SeriesMarkdown(const diagnose::SeriesResult& result, const std::string& heading,
                           const core::PaperReference* paper);

}  // namespace sideswipe::report
