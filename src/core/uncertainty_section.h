// The [uncertainty] section of a scene (docs/measured-data.md "Uncertainty"): one key per uncertain
// input, named by its --set path with its unit suffix and quoted, with a range:
//   "impact.approach_angle_deg" = [10.0, 20.0]        an interval, in the key's unit
//   "contact.mu_slide" = { plus_minus = 0.1 }         the scene's value +/- this (key's unit)
//   "bullet.mass_kg" = { plus_minus_percent = 5.0 }   the scene's value +/- this percentage
// or a distribution within one of those ranges (the range bounds it; uniform when not named):
//   "contact.stiffness_lbf_per_in" = { distribution = "normal", mean = 125.0, sd = 10.0,
//                                      bounds = [100.0, 150.0] }   a truncated normal
//   "tires.mu" = { distribution = "normal", sd = 0.05, plus_minus = 0.15 }  mean: scene's value
// and correlations between inputs that have a range (a Gaussian copula on the drawn uniforms):
//   correlations = [["bullet.mass", "target.mass", 0.5]]   each rho in [-1, 1], matrix pos. def.
// and optionally `defaults = "<file>"`, a file (relative to the scene) whose [uncertainty] section
// holds the defaults that the scene's own keys replace. The studies' flags replace both in turn.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "core/scenario.h"

namespace sideswipe::core {

/// The inputs the studies can vary, as "section.base" paths, in the order reconstruct draws them.
std::span<const std::string_view> UncertainInputPaths();

/// Reads the [uncertainty] section of scene `scene_path` (and its defaults file). Throws InputError
/// naming the file, the key, the value and what was expected for a bad key, unit, form or range.
UncertaintyParams LoadUncertainty(const std::string& scene_path);

/// One range of input `key` (a --set path with unit suffix, e.g. "impact.approach_angle_deg")
/// given by a study's flag: `form` with the two numbers in the key's unit (interval: lo, hi;
/// plus-minus: the half range twice; fraction: the fraction twice, not a percentage). `where`
/// names the flag in messages. Returns the input path ("impact.approach_angle") and the range in
/// SI. Throws InputError as LoadUncertainty.
std::pair<std::string, UncertainRange> MakeUncertainRange(const std::string& key,
                                                          UncertainRange::Form form, double a,
                                                          double b, const std::string& where);

}  // namespace sideswipe::core
