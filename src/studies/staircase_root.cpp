// Staircase roots (see staircase_root.h).
#include "studies/staircase_root.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "studies/root_finding.h"

namespace sideswipe::studies {
namespace {

MonotoneRootProblem Base(const StaircaseProblem& p, double offset_m, double f_tolerance_m) {
  MonotoneRootProblem r;
  r.f = [&p, offset_m](double x) { return p.measure_m(x) - (p.target_m + offset_m); };
  r.increasing = p.increasing;
  r.x_min = p.x_min;
  r.x_max = p.x_max;
  r.x_guess = p.x_guess;
  r.f_tolerance = f_tolerance_m;
  r.x_tolerance = p.x_resolution;
  r.first_step_fraction = p.first_step_fraction;
  r.max_evaluations = p.max_evaluations;
  return r;
}

}  // namespace

std::string StaircaseStatusName(StaircaseResult::Status status) {
  switch (status) {
    case StaircaseResult::Status::kRoot:
      return "1 mm root";
    case StaircaseResult::Status::kWindow:
      return "no 1 mm root: bracket within half a ray's width";
    case StaircaseResult::Status::kStepOnly:
      return "no 1 mm root: the step nearest the target";
    case StaircaseResult::Status::kJumpsOver:
      return "no value within half a ray's width: one step jumps over the measured length";
    case StaircaseResult::Status::kBelowRange:
      return "the target lies below the range";
    case StaircaseResult::Status::kAboveRange:
      return "the target lies above the range";
    case StaircaseResult::Status::kNoConvergence:
      return "evaluation budget exhausted";
  }
  return "unknown";
}

StaircaseResult SolveStaircase(const StaircaseProblem& p) {
  if (!p.measure_m || !(p.half_window_m > p.tolerance_m) || !(p.tolerance_m > 0.0)) {
    throw std::invalid_argument("SolveStaircase: need a measure and half_window > tolerance > 0");
  }
  StaircaseResult out;
  const RootResult root = SolveMonotoneRoot(Base(p, 0.0, p.tolerance_m));
  out.evaluations = root.evaluations;
  out.x = out.x_lo = out.x_hi = root.x;
  out.measure_m = root.f + p.target_m;
  switch (root.status) {
    case RootResult::Status::kConverged:
      out.status = StaircaseResult::Status::kRoot;
      return out;
    case RootResult::Status::kBelowRange:
      out.status = StaircaseResult::Status::kBelowRange;
      return out;
    case RootResult::Status::kAboveRange:
      out.status = StaircaseResult::Status::kAboveRange;
      return out;
    case RootResult::Status::kBudgetExhausted:
      out.status = StaircaseResult::Status::kNoConvergence;
      return out;
    case RootResult::Status::kBracketCollapsed:
      break;
  }
  // On a step: the measure on each side of it, in the order of x.
  const double below_x_f = p.increasing ? root.f_negative : root.f_positive;
  const double above_x_f = p.increasing ? root.f_positive : root.f_negative;
  out.below_m = below_x_f + p.target_m;
  out.above_m = above_x_f + p.target_m;
  out.x = 0.5 * (root.x_negative + root.x_positive);
  out.x_lo = std::min(root.x_negative, root.x_positive);
  out.x_hi = std::max(root.x_negative, root.x_positive);
  const bool near_side = std::min(std::abs(below_x_f), std::abs(above_x_f)) <= p.half_window_m;
  if (!near_side) {
    out.status = StaircaseResult::Status::kJumpsOver;
    return out;
  }
  // The side of the step nearest the target is a value that reproduces it.
  const bool negative_nearer = std::abs(root.f_negative) <= std::abs(root.f_positive);
  const double x_near = negative_nearer ? root.x_negative : root.x_positive;
  const double x_far = negative_nearer ? root.x_positive : root.x_negative;
  const double f_far = negative_nearer ? root.f_positive : root.f_negative;
  out.status = StaircaseResult::Status::kStepOnly;
  out.x = out.x_lo = out.x_hi = x_near;
  out.measure_m = (negative_nearer ? root.f_negative : root.f_positive) + p.target_m;
  if (!p.find_window) return out;

  // The window around x_near: the measure need not be monotone at the scale of one ray (two
  // crush patterns can alternate), so each edge is found by growing steps away from x_near until
  // a value falls outside the window, then bisecting on "inside" to the resolution. The edge on
  // the step's side is the step itself unless its other side is inside too.
  int runs = 0;
  auto inside = [&](double x) {
    ++runs;
    return std::abs(p.measure_m(x) - p.target_m) <= p.half_window_m;
  };
  auto edge = [&](double x_in, double direction, double first_step) {
    double step = std::max(first_step, 4.0 * p.x_resolution);
    while (true) {
      const double x_try = std::clamp(x_in + direction * step, p.x_min, p.x_max);
      if (x_try == x_in) return x_in;  // the range's end is inside the window
      if (!inside(x_try)) {
        double x_out = x_try;
        while (std::abs(x_out - x_in) > p.x_resolution && runs < 4 * p.max_evaluations) {
          const double x_mid = 0.5 * (x_in + x_out);
          (inside(x_mid) ? x_in : x_out) = x_mid;
        }
        return x_in;
      }
      x_in = x_try;
      step *= 2.0;
      if (runs >= 4 * p.max_evaluations) return x_in;
    }
  };
  const double toward_far = x_far > x_near ? 1.0 : -1.0;
  const double span = std::abs(out.x_hi - out.x_lo) + std::abs(x_far - x_near);
  const double far_edge =
      std::abs(f_far) <= p.half_window_m ? edge(x_far, toward_far, span) : x_near;
  const double near_edge = edge(x_near, -toward_far, std::max(span, 0.01 * std::abs(x_near)));
  out.x_lo = std::min(near_edge, far_edge);
  out.x_hi = std::max(near_edge, far_edge);
  out.status = StaircaseResult::Status::kWindow;
  // The middle, when it is itself inside (the window may hold a hole narrower than a step).
  const double x_mid = 0.5 * (out.x_lo + out.x_hi);
  const double measure_mid_m = p.measure_m(x_mid);
  ++runs;
  if (std::abs(measure_mid_m - p.target_m) <= p.half_window_m) {
    out.x = x_mid;
    out.measure_m = measure_mid_m;
  }
  out.evaluations += runs;
  return out;
}

double InterpolateWithinStep(const StaircaseResult& result, double target_m) {
  if (result.status != StaircaseResult::Status::kJumpsOver) return result.x;
  const double rise_m = result.above_m - result.below_m;
  if (!(std::abs(rise_m) > 0.0)) return result.x;
  const double share = std::clamp((target_m - result.below_m) / rise_m, 0.0, 1.0);
  return result.x_lo + share * (result.x_hi - result.x_lo);
}

}  // namespace sideswipe::studies
