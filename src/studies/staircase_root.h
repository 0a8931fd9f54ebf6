// The parameter value at which a staircase measure equals a target (damage_match.h): the smac
// model's damage length moves by one ray's width at a time as a parameter (the crush stiffness
// scale, the approach speed) changes, so an exact root within the paper's 1 mm exists only when a
// step happens to land there. First the 1 mm root is sought (root_finding.h, the one Illinois
// solver); when the solve collapses on a step instead, the bracket of parameter values whose
// measure lies within half a ray's width of the target is found by two more solves, one for each
// edge of that window (each edge is a step of the staircase, found to the parameter resolution).
// When one step jumps over the whole window there is no such value: the result names the step.
#pragma once

#include <functional>
#include <string>

namespace sideswipe::studies {

/// A monotone staircase problem measure(x) = target on [x_min, x_max].
struct StaircaseProblem {
  std::function<double(double)> measure_m;  ///< The run's measure at x [m]; monotone in x.
  double target_m = 0.0;                    ///< Value to match [m].
  bool increasing = true;                   ///< The measure rises with x.
  double x_min = 0.0, x_max = 0.0;          ///< Range searched [x units], 0 < x_min < x_max.
  double x_guess = 0.0;                     ///< First evaluation [x units].
  double x_resolution = 0.0;                ///< Width to which a step is located [x units].
  double tolerance_m = 1e-3;                ///< An exact root: |measure - target| <= this [m].
  double half_window_m = 0.0;               ///< Half a ray's width [m], > tolerance_m.
  bool find_window = true;  ///< Locate both edges of the window (about 20 more runs) on a step.
  double first_step_fraction = 0.1;  ///< First bracketing step relative to x [-].
  int max_evaluations = 40;          ///< Budget of each of the (up to three) solves.
};

struct StaircaseResult {
  enum class Status {
    kRoot,           ///< A value within tolerance_m: x_lo = x_hi = x.
    kWindow,         ///< No 1 mm root; [x_lo, x_hi] gives the target within half a ray's width.
    kStepOnly,       ///< No 1 mm root; x is the step's side nearest the target (find_window off).
    kJumpsOver,      ///< One step at x jumps across the whole window: no value is within it.
    kBelowRange,     ///< Even at the range end x the measure is past the target (see x).
    kAboveRange,     ///< The target needs a value beyond x_max (x = x_max).
    kNoConvergence,  ///< Budget exhausted.
  };
  Status status = Status::kNoConvergence;
  /// The root; the window's middle when that is inside it, else the step's nearer side; the
  /// step for kJumpsOver [x units].
  double x = 0.0;
  double x_lo = 0.0;       ///< Window low end [x units] (= x for a root).
  double x_hi = 0.0;       ///< Window high end [x units].
  double measure_m = 0.0;  ///< Measure closest to the target seen at the solve's end [m].
  double below_m = 0.0;    ///< kStepOnly/kJumpsOver/kWindow: measure just below the step [m].
  double above_m = 0.0;    ///< ... and just above it [m].
  int evaluations = 0;     ///< Runs in total.
  /// A value was found that reproduces the target (root, window, or a step within the window).
  bool solved() const {
    return status == Status::kRoot || status == Status::kWindow || status == Status::kStepOnly;
  }
};

/// Human-readable status ("1 mm root", "bracket within half a ray's width", ...).
std::string StaircaseStatusName(StaircaseResult::Status status);

/// Solves `problem`; throws std::invalid_argument when it is malformed.
StaircaseResult SolveStaircase(const StaircaseProblem& problem);

/// For a kJumpsOver result: the x within the step [x_lo, x_hi] at which the straight line from
/// (x_lo, below_m) to (x_hi, above_m) meets `target_m` (the physical damage grows continuously
/// across a step that the runs resolve only to x_resolution); result.x for any other status.
double InterpolateWithinStep(const StaircaseResult& result, double target_m);

}  // namespace sideswipe::studies
