// The impulse-model section of the reproduction report (issue 13; docs/impulse-model.md): on the
// seven tests, the target delta-V of an instantaneous impulse (ratio mu 0.5, and sticking) against
// the test and the spring model, and why an impulse gives no acceleration or duration.
#pragma once

#include <string>

#include "report/report.h"
#include "studies/impulse_comparison.h"

namespace sideswipe::report {

/// The section's Markdown for `comparison` (compute first: studies::CompareImpulseModel).
std::string ImpulseComparisonMarkdown(const studies::ImpulseComparison& comparison);

/// Appends the section from the results' impulse comparison (or says why it is missing).
void AppendImpulseComparisonSection(const ReportInput& input, std::string& markdown);

}  // namespace sideswipe::report
