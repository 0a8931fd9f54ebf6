// The report section "What the paper's model misses" (docs/series.md): the staged tests diagnosed
// as one series on their measured scalars (the results' series, diagnose/series.h), formatted by
// report/series_markdown.h: the series verdict and terms, per test and quantity the paper's model,
// the series model and its leave-one-test-out prediction against the measurement, and the mean
// absolute errors beside the paper's own.
#pragma once

#include <string>

#include "report/report.h"

namespace sideswipe::report {

void AppendSeriesSection(const ReportInput& input, std::string& markdown);

}  // namespace sideswipe::report
