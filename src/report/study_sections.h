// The report's sections on the studies of the paper reproduction (studies/paper_reproduction.h):
// tuned k against the paper's, predicted against measured peaks, delta-V and duration at the tuned
// k with the acceptance figures, Table 4 bumper forces, where the planar model cannot follow (with
// the momentum bound on delta-V), the speed-angle family, the sensitivity table and a
// reconstruction example; and their tables (CSV) and plots (gnuplot PNG, like the paper's figures
// 9-13).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/report.h"

namespace sideswipe::report {

/// Writes OUT/tuned_comparison.csv, OUT/bumper_forces.csv, OUT/delta_v_bound.csv,
/// OUT/speed_angle_families.csv, OUT/sensitivity_<id>.csv, OUT/reconstruction_<id>_samples.csv
/// and OUT/plots/*.png (+ .gp, .dat); returns the plotting problems.
std::vector<std::string> WriteStudyFiles(const ReportInput& input,
                                         const std::filesystem::path& out);

/// Tuned k of each test beside the paper's (100-115 lbf/in, O3 145).
void AppendTunedStiffnessSection(const ReportInput& input, std::string& markdown);
/// Predicted (tuned k) against measured peak a_x, a_y, delta-V, duration; errors, means,
/// acceptance, and for each miss how much the estimated inputs can account for.
void AppendTunedComparisonSection(const ReportInput& input, std::string& markdown);
/// Table 4: peak bumper forces of M2 and M4 in each vehicle's frame against the model.
void AppendBumperForceSection(const ReportInput& input, std::string& markdown);
/// Where the planar model cannot follow the tests: target a_y while its tires grip, delta-V
/// (momentum bound), pulse duration.
void AppendModelLimitsSection(const ReportInput& input, std::string& markdown);
/// The speed-angle family of all tests (Fig. 13).
void AppendSpeedAngleSection(const ReportInput& input, std::string& markdown);
/// The sensitivity table and tornado plot of one test.
void AppendSensitivitySection(const ReportInput& input, std::string& markdown);
/// The Monte Carlo reconstruction example.
void AppendReconstructionSection(const ReportInput& input, std::string& markdown);

}  // namespace sideswipe::report
