// The report's sections on the staged tests at their scene stiffness (spring model): the heading
// with the failed runs, the overview table, one table per test, how the comparison is made; and
// OUT/summary_table.csv (one row per test, `<quantity>_<unit>` columns, model and measured).
// Measured values are the paper's Table 3 as stored in data/tests; the measured sliding distance
// is the damage length minus the patch width.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/report.h"

namespace sideswipe::report {

/// Heading, version and the runs that failed.
void AppendHeaderSection(const ReportInput& input, std::string& markdown);
/// One table over all tests: predicted and measured target peaks, delta-V, duration, sliding.
void AppendOverviewSection(const ReportInput& input, std::string& markdown);
/// One table per test: quantity, predicted, measured, error.
void AppendPerTestSection(const ReportInput& input, std::string& markdown);
/// How predicted and measured quantities are compared.
void AppendConventionsSection(const ReportInput& input, std::string& markdown);

/// summary_table.csv's text.
std::string SummaryTableCsv(const studies::ReproductionResults& results);

/// OUT/summary_table.csv and each run's OUT/<id>/summary.json.
std::vector<std::string> WriteStagedTestFiles(const ReportInput& input,
                                              const std::filesystem::path& out);

}  // namespace sideswipe::report
