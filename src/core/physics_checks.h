// The physics checks every run passes or fails (docs/model.md "Physics checks"): the energy budget
// closes, the contact creates no energy, and each contact episode's impulse on the struck car lies
// within the momentum and restitution bound of that episode. A study that uses a run shows a failed
// check as a failed result, not as a number.
#pragma once

#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/trajectory.h"

namespace sideswipe::core {

/// One check: `value` against `bound` in `unit`; passed when value <= bound.
struct PhysicsCheck {
  std::string name;  ///< e.g. "energy_budget", "momentum_bound_contact_1".
  double value = 0.0;
  double bound = 0.0;
  std::string unit;  ///< SI unit of value and bound ("1": a ratio).
  bool passed = true;
  std::string what;  ///< What the check compares, in one sentence.
};

/// Relative residual the energy budget may leave: the integration's error at the solver's default
/// tolerances is some 1e-6 of the kinetic energy; 1e-4 leaves room for the brush treads' energy,
/// which is read at the static loads [-].
inline constexpr double kEnergyBudgetTolerance = 1e-4;

/// How deep the impulse model's striking corner may come back into the struck car after the
/// impulse [m]: one millimetre, as a second contact (analytic/planar_dynamics.h).
inline constexpr double kReentryTolerance_m = 1e-3;

/// The checks of `trajectory` (of `scenario`); none for a run without an energy budget.
std::vector<PhysicsCheck> PhysicsChecks(const Trajectory& trajectory, const Scenario& scenario);

/// True when every check passed.
bool AllPassed(const std::vector<PhysicsCheck>& checks);

}  // namespace sideswipe::core
