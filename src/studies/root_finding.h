// Root of a monotone scalar function on an interval: bracketing from a guess, then the Illinois
// variant of regula falsi (Dowell & Jarratt 1971, BIT 11:168), which keeps the paper's "linear
// interpolation technique to update the guess" (Methods, "Computational modeling") but halves the
// retained end's residual whenever the same end is kept twice, so it converges superlinearly where
// plain regula falsi stalls. Shared by stiffness tuning (sliding distance falls as k rises) and
// the speed-for-angle family (sliding distance rises with speed).
//
// The Illinois phase is the rig's one solver, analytic/illinois.h, which the planar model's event
// location also uses.
//
// Bracketing: f(x0), then a first step of `first_step_fraction` * x0 (or the caller's model of the
// first step) in the direction that the sign of f(x0) and the monotonicity call for, then secant
// extrapolation through the last two points (overshot by 10 % so the sign usually changes on that
// evaluation), limited to a factor `max_growth` per step and clamped to [x_min, x_max]. When an end
// of the range is reached without a sign change the problem has no root in the range; the result
// then names that end and f there.
#pragma once

#include <functional>
#include <string>

namespace sideswipe::studies {

/// A monotone root problem f(x) = 0 on [x_min, x_max]; x is positive in every use here.
struct MonotoneRootProblem {
  std::function<double(double)> f;  ///< Residual; monotone in x (direction below).
  bool increasing = true;           ///< f rises with x (false: f falls as x rises).
  double x_min = 0.0;               ///< Smallest allowed x [x units], > 0.
  double x_max = 0.0;               ///< Largest allowed x [x units], > x_min.
  double x_guess = 0.0;             ///< First evaluation, clamped into [x_min, x_max].
  double f_tolerance = 0.0;         ///< Converged when |f| <= this [f units].
  /// Also converged when the bracket is narrower than this [x units] (a jump in f then shows as
  /// a residual above f_tolerance with `converged` false).
  double x_tolerance = 0.0;
  double first_step_fraction = 0.1;  ///< First bracketing step, relative to x [-].
  /// Optional model of the first step: (x0, f(x0)) -> next x, e.g. a proportional law; used
  /// instead of first_step_fraction when it points the right way, limited like every step.
  std::function<double(double, double)> first_step_model;
  double max_growth = 2.0;   ///< Largest ratio between successive bracketing x [-], > 1.
  int max_evaluations = 60;  ///< Evaluation budget, bracketing included.
};

/// Outcome of SolveMonotoneRoot.
struct RootResult {
  enum class Status {
    kConverged,         ///< |f(x)| <= f_tolerance.
    kBracketCollapsed,  ///< Bracket narrower than x_tolerance with |f| above f_tolerance.
    kBelowRange,        ///< The root lies below x_min (f at x_min already past zero).
    kAboveRange,        ///< The root lies above x_max.
    kBudgetExhausted,   ///< max_evaluations reached.
  };
  Status status = Status::kBudgetExhausted;
  double x = 0.0;       ///< Best x found (the range end for kBelowRange / kAboveRange).
  double f = 0.0;       ///< f(x).
  int evaluations = 0;  ///< Calls of f, bracketing included.
  /// The last bracket of the sign change, once one was found (`bracketed`): the x where f < 0 and
  /// the x where f > 0, with f there. A staircase f ends on both sides of its step.
  bool bracketed = false;
  double x_negative = 0.0, f_negative = 0.0;
  double x_positive = 0.0, f_positive = 0.0;
  bool converged() const { return status == Status::kConverged; }
};

/// Human-readable name of a status ("converged", "root below the range", ...).
std::string StatusName(RootResult::Status status);

/// Solves `problem`; throws std::invalid_argument when the problem itself is malformed (empty f,
/// x_min <= 0, x_max <= x_min, non-positive tolerances, max_growth <= 1). f may throw; the
/// exception propagates.
RootResult SolveMonotoneRoot(const MonotoneRootProblem& problem);

}  // namespace sideswipe::studies
