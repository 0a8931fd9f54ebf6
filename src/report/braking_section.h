// The braking section of the reproduction report (issue 13; docs/driver-inputs.md "The braking
// study"): for O3 and O6 with the target free, braked at 0.15 and 0.3 g and locked, its peak a_x,
// delta-V, contact duration and sliding distance, and the approach speed that reproduces the
// measured damage; a table and a plot (braking.png).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/report.h"
#include "studies/braking_study.h"

namespace sideswipe::report {

/// The section's Markdown for `study` (compute first: studies::RunBrakingStudy).
std::string BrakingMarkdown(const studies::BrakingStudy& study);

/// Appends the section from the results' braking study (or says why it is missing).
void AppendBrakingSection(const ReportInput& input, std::string& markdown);

/// Writes braking.csv and the plot braking.png (+ .gp, .dat); returns plotting problems.
std::vector<std::string> WriteBrakingFiles(const ReportInput& input,
                                           const std::filesystem::path& out);

}  // namespace sideswipe::report
