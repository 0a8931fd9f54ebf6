// The posterior's tables (studies/posterior.h): every weighted sample as CSV, and the prior, the
// evidence and the weighted percentile table in Markdown.
#pragma once

#include <string>

#include "studies/posterior.h"

namespace sideswipe::report {

/// CSV of every sample (inputs, results and weights, SI).
std::string PosteriorSamplesCsv(const studies::PosteriorResult& result);

/// Markdown: the prior, the evidence and its likelihoods, the distributions drawn, the ESS and
/// the weighted percentile table (km/h, g).
std::string PosteriorMarkdown(const studies::PosteriorResult& result);

}  // namespace sideswipe::report
