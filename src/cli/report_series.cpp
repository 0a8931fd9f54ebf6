// The series section of the reproduction report: see report_series.h.
#include "cli/report_series.h"

#include <exception>

#include "diagnose/series.h"
#include "diagnose/series_report.h"

namespace sideswipe::cli {

void AppendSeriesSection(const ReproduceResults& results, std::string& md) {
  std::vector<diagnose::MeasuredCase> cases;
  for (const SceneRun& run : results.runs) cases.push_back({run.scenario, std::nullopt});
  try {
    const diagnose::SeriesResult r = diagnose::DiagnoseSeries(cases);
    md += diagnose::SeriesMarkdown(r, "##", results.paper ? &*results.paper : nullptr);
  } catch (const std::exception& e) {
    md += "## What the paper's model misses\n\nThe series diagnosis could not run: " +
          std::string(e.what()) + "\n\n";
  }
}

}  // namespace sideswipe::cli
