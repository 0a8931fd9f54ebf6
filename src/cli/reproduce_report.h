// The paper-reproduction report (results/REPORT.md) and its machine-readable table
// (results/summary_table.csv). The report is a list of sections, each a function that appends
// markdown; a later feature (tuning, EDSMAC comparison, sensitivity, ...) adds its section by
// adding one function to ReportSections().
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/report_benchmarks.h"
#include "cli/scene_run.h"
#include "core/paper_reference.h"
#include "studies/paper_reproduction.h"

namespace sideswipe::cli {

/// What `reproduce` computed, handed to every report section.
struct ReproduceResults {
  std::string version;         ///< Rig version.
  std::string data_dir;        ///< Folder the tests were read from.
  std::string out_dir;         ///< Output folder (sections that write media put them there).
  std::vector<SceneRun> runs;  ///< Successful runs, in test order.
  /// (test id, message) of runs that stopped with a ModelError.
  std::vector<std::pair<std::string, std::string>> failures;
  /// The studies (tuning, families, sensitivity, reconstruction; reproduce_studies.h), or null.
  std::shared_ptr<const studies::PaperReproduction> studies;
  /// The paper's own results (DATA/reference/paper_results.toml), when the file exists.
  std::optional<core::PaperReference> paper;
  /// Plots that could not be drawn (gnuplot missing or failed).
  std::vector<std::string> plot_warnings;
  /// Benchmark figures measured for this report (empty when not asked for).
  std::vector<BenchmarkFigure> benchmarks;
};

/// One report section: appends its markdown to `markdown`.
using ReportSection = std::function<void(const ReproduceResults& results, std::string& markdown)>;

/// Heading, version and the list of tests.
void AppendHeaderSection(const ReproduceResults& results, std::string& markdown);
/// One table over all tests: predicted and measured target peaks, delta-V, duration, sliding.
void AppendOverviewSection(const ReproduceResults& results, std::string& markdown);
/// One table per test: quantity, predicted, measured, error.
void AppendPerTestSection(const ReproduceResults& results, std::string& markdown);
/// How predicted and measured quantities are compared.
void AppendConventionsSection(const ReproduceResults& results, std::string& markdown);

/// The sections of REPORT.md, in order.
std::vector<ReportSection> ReportSections();

/// REPORT.md: every section of ReportSections() in turn.
std::string BuildReport(const ReproduceResults& results);

/// summary_table.csv: one row per test, `<quantity>_<unit>` columns, model and measured.
std::string SummaryTableCsv(const ReproduceResults& results);

}  // namespace sideswipe::cli
