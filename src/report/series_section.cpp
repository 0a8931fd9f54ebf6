// The series section of the report: see series_section.h.
#include "report/series_section.h"

#include "report/series_markdown.h"

namespace sideswipe::report {

void AppendSeriesSection(const ReportInput& input, std::string& md) {
  const diagnose::Reproduction& r = *input.results;
  if (!r.series) {
    md += "## What the paper's model misses\n\nThe series diagnosis could not run: " +
          r.series_error + "\n\n";
    return;
  }
  const std::optional<core::PaperReference>& paper = input.studies().paper;
  md += report::SeriesMarkdown(*r.series, "##", paper ? &*paper : nullptr);
}

}  // namespace sideswipe::report
