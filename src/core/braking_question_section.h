// The [braking_question] section of a case file (docs/case.md "The braking question"): a case that
// does not know whether one car was braked lists the alternatives, each a driver section
// (docs/driver-inputs.md "Keys") with a label, and `sideswipe case` reconstructs under each and
// says which the evidence favours:
//   [braking_question]
//   vehicle = "target"                  # whose braking is open: "target" (default) or "bullet"
//   hypotheses = [
//     { label = "rolling free" },                           # no driver inputs
//     { label = "held on its brakes", brakes_locked = true },
//   ]
// The vehicle's own [<vehicle>.driver] section and the question exclude each other (the case
// either fixes the braking or leaves it open).
#pragma once

#include <string>
#include <vector>

#include "core/driver_inputs.h"

namespace sideswipe::core {

/// One alternative of the braking question.
struct BrakingHypothesis {
  std::string label;    ///< As written, e.g. "held on its brakes".
  std::string written;  ///< Its driver keys as written, e.g. "brakes_locked = true" ("" for none).
  DriverInputs driver;  ///< The driver inputs it gives the vehicle.
};

/// The [braking_question] section; no hypotheses when the case has none.
struct BrakingQuestion {
  std::string vehicle = "target";  ///< "target" or "bullet".
  std::vector<BrakingHypothesis> hypotheses;
  std::string origin;  ///< File the question came from.
  bool Open() const { return !hypotheses.empty(); }
};

/// Reads the [braking_question] of scene `scene_path`; `tire_mu` bounds the braking demands.
/// Throws InputError naming the file, the key, the value and what was expected (fewer than two
/// hypotheses, a label missing or repeated, a bad driver key, the vehicle's own driver section
/// beside the question).
BrakingQuestion LoadBrakingQuestion(const std::string& scene_path, double tire_mu);

}  // namespace sideswipe::core
