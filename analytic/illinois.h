// The one Illinois root finder of the rig: regula falsi on a bracket whose ends have residuals of
// opposite signs, with the Illinois modification (when the same end is kept twice in a row its
// residual is halved, so the bracket shrinks from both sides and convergence is superlinear where
// plain regula falsi stalls; Dowell & Jarratt 1971, BIT 11:168). A point that falls outside the
// open bracket (round-off, a flat residual) is replaced by the midpoint. The planar model locates
// its events with it (planar_model.cpp). src/studies/root_finding.cpp runs the same iteration
// after its bracketing; with its bracket ordered (a < b) it can call this one and give identical
// iterates.
#pragma once

#include <utility>

namespace sideswipe::analytic {

/// A bracket [a, b] (a < b) with residuals f(a), f(b) of opposite signs, shrunk in place.
struct IllinoisBracket {
  double a = 0.0, fa = 0.0;
  double b = 0.0, fb = 0.0;
};

/// How the search ended.
enum class IllinoisEnd {
  kCollapsed,  ///< b - a <= x_tolerance.
  kAccepted,   ///< `accept(x, f(x))` returned true for the latest point.
  kBudget,     ///< `max_evaluations` calls of f made.
};

/// Shrinks `bracket` until it is no wider than `x_tolerance`, `accept` takes a point, or f has
/// been called `max_evaluations` times. A point x with f(x) of a's sign replaces a, otherwise b
/// (so a residual of exactly zero moves b when f(a) > 0). `f(x)` returns the residual; `accept`
/// sees each new (x, f(x)) before it enters the bracket.
template <class F, class Accept>
IllinoisEnd ShrinkIllinois(F&& f, IllinoisBracket& bracket, double x_tolerance, int max_evaluations,
                           Accept&& accept) {
  IllinoisBracket& k = bracket;
  int kept = 0;  // +1: a was kept by the latest step, -1: b was.
  for (int evaluations = 0; evaluations < max_evaluations; ++evaluations) {
    if (!(k.b - k.a > x_tolerance)) return IllinoisEnd::kCollapsed;
    double x = (k.a * k.fb - k.b * k.fa) / (k.fb - k.fa);
    if (!(x > k.a && x < k.b)) x = 0.5 * (k.a + k.b);
    const double fx = f(x);
    if (accept(x, fx)) return IllinoisEnd::kAccepted;
    if ((fx > 0.0) == (k.fa > 0.0)) {
      k.a = x;
      k.fa = fx;
      if (kept == -1) k.fb *= 0.5;
      kept = -1;
    } else {
      k.b = x;
      k.fb = fx;
      if (kept == +1) k.fa *= 0.5;
      kept = +1;
    }
  }
  return IllinoisEnd::kBudget;
}

/// The same without an acceptance test.
template <class F>
IllinoisEnd ShrinkIllinois(F&& f, IllinoisBracket& bracket, double x_tolerance,
                           int max_evaluations) {
  return ShrinkIllinois(std::forward<F>(f), bracket, x_tolerance, max_evaluations,
                        [](double, double) { return false; });
}

}  // namespace sideswipe::analytic
