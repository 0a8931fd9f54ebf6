// The EDSMAC-speed section of the report: the paper's remark that EDSMAC, run iteratively to match
// the observed damage length, would overestimate the speed, tested with the smac crush model
// (studies/edsmac_speed.h, computed before the report); OUT/edsmac_speed.csv beside it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/report.h"
#include "studies/edsmac_speed.h"

namespace sideswipe::report {

/// Appends the table (test speed, spring speed, smac speed or bracket, peak a_x) and one sentence.
void AppendEdsmacSpeedSection(const ReportInput& input, std::string& markdown);

/// edsmac_speed.csv of `study`: one row per test, speeds in km/h, peaks in g.
std::string EdsmacSpeedCsv(const studies::EdsmacSpeedStudy& study);

/// OUT/edsmac_speed.csv, when the study ran.
std::vector<std::string> WriteEdsmacSpeedFiles(const ReportInput& input,
                                               const std::filesystem::path& out);

}  // namespace sideswipe::report
