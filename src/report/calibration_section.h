// The calibration section of the reproduction report (issue 14 item 3; docs/reconstruction.md):
// how often the posterior's 90 % closing-speed interval holds the truth on synthetic O4-like cases
// drawn from its own prior (calibrated), and on cases whose truth the spring model does not have
// (a hidden braked target, the 3-D scene with suspension), with the interval widths. Computed by
// `reproduce` at a report size (40 cases of 40 samples for each of the three sets); the 200-case
// check is tests/studies/calibration_slow_test.cpp.
#pragma once

#include <string>
#include <vector>

#include "report/report.h"
#include "studies/calibration.h"

namespace sideswipe::report {

/// The section's Markdown for `results` (calibrated first; compute first: studies::RunCalibration).
std::string CalibrationSectionMarkdown(const std::vector<studies::CalibrationResult>& results);

/// Appends the section from the results' calibration (or says why it is missing).
void AppendCalibrationSection(const ReportInput& input, std::string& markdown);

}  // namespace sideswipe::report
