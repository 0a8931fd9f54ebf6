// The EDSMAC-speed section of the reproduction report: the paper's remark that EDSMAC, run
// iteratively to match the observed damage length, would overestimate the speed, tested with the
// smac crush model (studies/edsmac_speed.h, computed by `reproduce` before the report); writes
// `out_dir`/edsmac_speed.csv beside it.
#pragma once

#include <string>

#include "cli/reproduce_report.h"

namespace sideswipe::cli {

/// Appends the table (test speed, spring speed, smac speed or bracket, peak a_x) and one sentence.
void AppendEdsmacSpeedSection(const ReproduceResults& results, std::string& markdown);

/// edsmac_speed.csv of `study`: one row per test, speeds in km/h, peaks in g.
std::string EdsmacSpeedCsv(const studies::EdsmacSpeedStudy& study);

}  // namespace sideswipe::cli
