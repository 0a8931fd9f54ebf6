// The crush-model section of the reproduction report: the paper's EDSMAC comparison (Results,
// Table 5, "Comparison to existing models") redone with the rig's EDSMAC-style crush contact on the
// planar dynamics, for the tests of the paper's Table 5 (the O series). Each test is run with
// `--model smac` at report time; EDSMAC's numbers come from data/reference/paper_results.toml.
#pragma once

#include <string>

#include "cli/reproduce_report.h"

namespace sideswipe::cli {

/// Appends the O-series table (peak target a_x, damage length, crush depth: ours, EDSMAC's, the
/// test's) and the mean errors, and writes `out_dir`/smac_comparison.csv.
void AppendSmacComparisonSection(const ReproduceResults& results, std::string& markdown);

}  // namespace sideswipe::cli
