// Bounded least-squares fit of model parameters (NLopt, derivative-free): each parameter is mapped
// to [0, 1] (linearly or in log space between its bounds); a grid of starting points is scored and
// LN_BOBYQA (LN_SBPLX for one parameter) refines the best `local_runs` of them (the stiffness and
// an effect's parameters trade off along narrow valleys, so one local run is not enough). The
// objective is any scalar of a Scenario (the workflow's chi2); a run that fails scores
// kFailedObjective.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/scenario.h"

namespace sideswipe::diagnose {

inline constexpr double kFailedObjective = 1e300;  ///< Score of a model run that throws.

/// A bounded parameter's range and the map of [lo, hi] onto the unit interval the fits search
/// (linear, or linear in log space).
struct UnitRange {
  double lo = 0.0, hi = 1.0;
  bool log_scale = false;
};
/// The value at unit coordinate `x` (clamped into [0, 1]).
double FromUnit(const UnitRange& range, double x);
/// The unit coordinate of `value` (clamped into [lo, hi]).
double ToUnit(const UnitRange& range, double value);

/// One fitted parameter.
struct FitParam {
  std::string name;
  double lo = 0.0, hi = 1.0;  ///< Bounds [unit of the parameter].
  bool log_scale = false;
  double start = 0.0;  ///< Starting value [unit]; clamped into the bounds.
  std::function<void(core::Scenario&, double)> set;  ///< Writes the value into a scenario.
};

struct FitOutcome {
  std::vector<double> values;  ///< Best values [units of the parameters].
  double objective = kFailedObjective;
  int evaluations = 0;
  core::Scenario scenario;  ///< `base` with the best values set.
};

using Objective = std::function<double(const core::Scenario&)>;

/// Minimises `objective` over `params` from `base`. `extra_starts` are further starting points as
/// fractions in [0, 1] of each parameter's range (the `start` values are always tried first).
FitOutcome FitParameters(const core::Scenario& base, const std::vector<FitParam>& params,
                         const Objective& objective, int max_evaluations,
                         const std::vector<std::vector<double>>& extra_starts = {},
                         int local_runs = 1);

}  // namespace sideswipe::diagnose
