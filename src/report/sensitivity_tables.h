// The sensitivity study's tables (studies/sensitivity.h): the Markdown table of each input end's
// outputs and changes, and the CSV of the same.
#pragma once

#include <string>

#include "studies/sensitivity.h"

namespace sideswipe::report {

/// Markdown table: one row per input end, each output's value and change, both columns.
std::string SensitivityMarkdown(const studies::SensitivityStudy& study);

/// CSV: input, end, value, column (direct/retuned), k_lbf_per_in and the four outputs in SI with
/// their relative changes.
std::string SensitivityCsv(const studies::SensitivityStudy& study);

}  // namespace sideswipe::report
