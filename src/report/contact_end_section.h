// The "How the contact ends" section of the reproduction report (issue 23 item 3; docs/tires.md):
// the seven staged tests run to rest under the tire and compliance variants of
// studies/contact_end_study.h, against Table 3 and what the paper saw, with what the table says
// drawn from its rows.
#pragma once

#include <string>

#include "report/report.h"
#include "studies/contact_end_study.h"

namespace sideswipe::report {

/// The section's Markdown for `study` (compute first: studies::RunContactEndStudy).
std::string ContactEndMarkdown(const studies::ContactEndStudy& study);

/// Appends the section from the results' study (or says why it is missing).
void AppendContactEndSection(const ReportInput& input, std::string& markdown);

}  // namespace sideswipe::report
