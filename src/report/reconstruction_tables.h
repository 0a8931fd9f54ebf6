// The reconstruction's tables (studies/reconstruction.h): every sample as CSV, and the ranges
// drawn with the percentile table in Markdown.
#pragma once

#include <string>

#include "studies/reconstruction.h"

namespace sideswipe::report {

/// CSV of every sample (inputs and results, SI).
std::string ReconstructSamplesCsv(const studies::ReconstructResult& result);

/// Markdown: the ranges drawn and the percentile table (km/h, g).
std::string ReconstructMarkdown(const studies::ReconstructResult& result);

}  // namespace sideswipe::report
