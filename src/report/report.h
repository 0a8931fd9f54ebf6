// The reproduce report: turns what `reproduce` computed (diagnose/reproduction.h) into
// OUT/REPORT.md, the CSV tables and the plots, running no model and no benchmark.
//
// How to add a section:
//   1. Compute what it shows in src/studies/ or src/diagnose/ and add it as a field of the results
//      value (studies/reproduction_results.h, diagnose/reproduction_diagnosis.h), filled by
//      RunReproduction (diagnose/reproduction.h).
//   2. Write `void AppendXSection(const ReportInput&, std::string& markdown)` in its own file here
//      (report/x_section.{h,cpp}); it reads only the input and appends Markdown. A section whose
//      part failed formats the failure (the message), never throws for it.
//   3. If it writes tables or plots, write `std::vector<std::string> WriteXFiles(const
//      ReportInput&, const std::filesystem::path& out)` (CSV through core/csv_table.h, plots
//      through core/gnuplot_plot.h) returning the plotting problems.
//   4. Add {AppendXSection, WriteXFiles} (or nullptr for no files) to ReportSections() in
//      report.cpp, where the order of REPORT.md is.
//   5. Assert a row of it in tests/report/ from a hand-built results value.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "diagnose/reproduction.h"
#include "report/benchmark_results.h"

namespace sideswipe::report {

/// What the CLI's render step made of the animation (report/animation_section.h), or nothing.
struct RenderedAnimation {
  bool with_crush = false;  ///< The crush model's run was drawn beside the spring model's.
  int frames = 0;
  double poster_t_s = 0.0;  ///< Time of the poster frame [s].
  std::string error;        ///< Why it could not be rendered (empty when it was).
  /// The presentation-view video of the same test (render/presentation_geometry.h).
  int presentation_frames = 0;
  std::string presentation_error;  ///< Why it could not be rendered (empty when it was).
};

/// Everything a section reads.
struct ReportInput {
  const diagnose::Reproduction* results = nullptr;  ///< Never null when a section runs.
  BenchmarkResults benchmarks;                      ///< Empty when no file was given.
  std::optional<RenderedAnimation> animation;       ///< nullopt: its test did not run.
  std::vector<std::string> plot_warnings;           ///< Filled by WriteReport's file step.

  const studies::ReproductionResults& studies() const { return results->studies; }
};

/// One section: its Markdown and, optionally, the files it writes into the output folder
/// (returning plotting problems, shown in the report).
struct ReportSection {
  std::function<void(const ReportInput&, std::string&)> markdown;
  std::function<std::vector<std::string>(const ReportInput&, const std::filesystem::path&)> files;
};

/// The sections of REPORT.md, in order.
std::vector<ReportSection> ReportSections();

/// REPORT.md's text: every section's Markdown in turn (writes nothing).
std::string BuildReport(const ReportInput& input);

/// Writes every section's files into `out` (created), then OUT/REPORT.md and
/// OUT/summary_table.csv, and each successful run's OUT/<id>/summary.json, all atomically.
/// Plot problems are warned about on stderr and listed in the report.
void WriteReport(const std::filesystem::path& out, ReportInput input);

}  // namespace sideswipe::report
