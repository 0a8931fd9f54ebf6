// What the measured scalars allow a series model whose response scales with the closing speed
// (docs/series.md "What limits the fit"): a linear contact spring, a linear body compliance and a
// friction proportional to the normal force, with the tires in neutral, give a target peak a_x and
// delta-V proportional to the closing speed and a duration independent of it, for every test of a
// bumper pair. From the measurements alone, the smallest mean absolute error such a model can
// reach, whatever its parameters.
#pragma once

#include <string>
#include <vector>

#include "diagnose/series.h"

namespace sideswipe::diagnose {

/// The floors for `tests` (measured values, nominal speeds, bumper pairs and momentum bounds of a
/// SeriesResult): per pair, the best constant of proportionality for each quantity.
std::vector<SeriesLimit> ScalingLimits(const std::vector<SeriesTestResult>& tests);

}  // namespace sideswipe::diagnose
