// Synthetic measured scalars for the series diagnosis (tests and demonstrations, docs/series.md):
// a truth scene (with effects, its own k and its true closing speed) run through the model, its
// Table 3 scalars (peak a_x, peak a_y, delta-V, duration, damage length) drawn with Gaussian noise
// of the measured-data uncertainties (scalar_case.h), and written as the measured values of the
// nominal scene that the diagnosis is given (base model, nominal speed).
#pragma once

#include <cstdint>

#include "core/scenario.h"

namespace sideswipe::diagnose {

/// `nominal` with its [measured] scalars replaced by those of `truth` plus noise (seeded
/// std::mt19937_64; `noise_scale` multiplies the uncertainties, 0 gives the exact values). The
/// bumper forces and the crush depth are cleared.
core::Scenario WithSyntheticScalars(const core::Scenario& nominal, const core::Scenario& truth,
                                    std::uint64_t seed, double noise_scale = 1.0);

}  // namespace sideswipe::diagnose
