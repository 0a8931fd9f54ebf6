// The crush-model section of the report: the paper's EDSMAC comparison (Results, Table 5,
// "Comparison to existing models") redone with the rig's EDSMAC-style crush contact on the planar
// dynamics (the results' crush runs), for the tests of the paper's Table 5 (the O series); EDSMAC's
// numbers come from data/reference/paper_results.toml. Also OUT/smac_comparison.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/report.h"

namespace sideswipe::report {

/// Appends the O-series table (peak target a_x, damage length, crush depth: ours, EDSMAC's, the
/// test's) and the mean errors.
void AppendCrushComparisonSection(const ReportInput& input, std::string& markdown);

/// smac_comparison.csv's text (header only when no test of Table 5 ran).
std::string CrushComparisonCsv(const studies::ReproductionResults& results);

/// OUT/smac_comparison.csv, when the paper reference has its [edsmac] table.
std::vector<std::string> WriteCrushFiles(const ReportInput& input,
                                         const std::filesystem::path& out);

}  // namespace sideswipe::report
