// The benchmark table of the report: each figure of the benchmark results (report/
// benchmark_results.h) beside the target its issue set, and OUT/benchmarks.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/report.h"

namespace sideswipe::report {

/// The target an issue set for benchmark `name` (matched by prefix), or "-".
std::string BenchmarkTarget(const std::string& name);

/// Appends the table (a note on how to get it when no results were given).
void AppendBenchmarkSection(const ReportInput& input, std::string& markdown);

/// OUT/benchmarks.csv, when there are figures.
std::vector<std::string> WriteBenchmarkFiles(const ReportInput& input,
                                             const std::filesystem::path& out);

}  // namespace sideswipe::report
