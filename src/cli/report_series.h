// The report section "What the paper's model misses" (issue 12 item 4; docs/series.md): the
// staged tests of the reproduction diagnosed as one series on their measured scalars
// (diagnose/series.h), formatted by diagnose/series_report.h: the series verdict and terms, per
// test and quantity the paper's model, the series model and its leave-one-test-out prediction
// against the measurement, and the mean absolute errors beside the paper's own.
#pragma once

#include <string>

#include "cli/reproduce_report.h"

namespace sideswipe::cli {

/// Appends the section (the series diagnosis takes about 100 s of CPU on 2 cores).
void AppendSeriesSection(const ReproduceResults& results, std::string& markdown);

}  // namespace sideswipe::cli
