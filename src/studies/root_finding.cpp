// Bracketing and Illinois regula falsi (see root_finding.h).
#include "studies/root_finding.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "analytic/illinois.h"

namespace sideswipe::studies {

std::string StatusName(RootResult::Status status) {
  switch (status) {
    case RootResult::Status::kConverged:
      return "converged";
    case RootResult::Status::kBracketCollapsed:
      return "bracket collapsed on a jump of the residual";
    case RootResult::Status::kBelowRange:
      return "root below the allowed range";
    case RootResult::Status::kAboveRange:
      return "root above the allowed range";
    case RootResult::Status::kBudgetExhausted:
      return "evaluation budget exhausted";
  }
  return "unknown";
}

namespace {

void Validate(const MonotoneRootProblem& p) {
  if (!p.f) throw std::invalid_argument("SolveMonotoneRoot: no function");
  if (!(p.x_min > 0.0) || !(p.x_max > p.x_min)) {
    throw std::invalid_argument("SolveMonotoneRoot: need 0 < x_min < x_max");
  }
  if (!(p.f_tolerance > 0.0) || !(p.x_tolerance > 0.0)) {
    throw std::invalid_argument("SolveMonotoneRoot: tolerances must be positive");
  }
  if (!(p.max_growth > 1.0) || !(p.first_step_fraction > 0.0) || p.max_evaluations < 2) {
    throw std::invalid_argument(
        "SolveMonotoneRoot: need max_growth > 1, a positive first step "
        "and at least 2 evaluations");
  }
}

/// Overshoot of the secant extrapolation while bracketing, so that the sign usually changes [-].
constexpr double kSecantOvershoot = 1.1;

}  // namespace

RootResult SolveMonotoneRoot(const MonotoneRootProblem& p) {
  Validate(p);
  RootResult result;
  auto eval = [&](double x) {
    ++result.evaluations;
    const double fx = p.f(x);
    // Best so far; ties go to the latest evaluation, which lies inside the shrinking bracket.
    if (result.evaluations == 1 || std::abs(fx) <= std::abs(result.f)) {
      result.x = x;
      result.f = fx;
    }
    return fx;
  };
  auto done = [&](RootResult::Status status) {
    result.status = status;
    return result;
  };

  // --- Bracketing. -----------------------------------------------------------------------------
  double xa = std::clamp(p.x_guess, p.x_min, p.x_max);
  double fa = eval(xa);
  if (std::abs(fa) <= p.f_tolerance) return done(RootResult::Status::kConverged);
  const bool go_up = (fa < 0.0) == p.increasing;
  bool have_previous = false;
  double xp = 0.0, fp = 0.0;
  double xb = 0.0, fb = 0.0;
  while (true) {
    if (go_up && xa >= p.x_max) {
      result.x = p.x_max;
      result.f = fa;
      return done(RootResult::Status::kAboveRange);
    }
    if (!go_up && xa <= p.x_min) {
      result.x = p.x_min;
      result.f = fa;
      return done(RootResult::Status::kBelowRange);
    }
    if (result.evaluations >= p.max_evaluations) {
      return done(RootResult::Status::kBudgetExhausted);
    }
    double x_next = go_up ? xa * (1.0 + p.first_step_fraction) : xa / (1.0 + p.first_step_fraction);
    if (!have_previous && p.first_step_model) {
      const double x_model = p.first_step_model(xa, fa);
      if (std::isfinite(x_model) && (go_up ? x_model > xa : x_model < xa)) x_next = x_model;
    }
    if (have_previous && fa != fp) {
      const double x_secant = xa - fa * (xa - xp) / (fa - fp);
      const bool right_side = go_up ? x_secant > xa : x_secant < xa;
      if (std::isfinite(x_secant) && right_side) {
        x_next = xa + kSecantOvershoot * (x_secant - xa);
      } else {
        x_next = go_up ? xa * p.max_growth : xa / p.max_growth;
      }
    }
    const double min_step = 2.0 * p.x_tolerance;
    if (go_up) {
      x_next = std::clamp(x_next, xa + min_step, xa * p.max_growth);
      x_next = std::min(x_next, p.x_max);
    } else {
      x_next = std::clamp(x_next, xa / p.max_growth, xa - min_step);
      x_next = std::max(x_next, p.x_min);
    }
    const double f_next = eval(x_next);
    if (std::abs(f_next) <= p.f_tolerance) {
      result.x = x_next;
      result.f = f_next;
      return done(RootResult::Status::kConverged);
    }
    if ((f_next < 0.0) != (fa < 0.0)) {
      xb = x_next;
      fb = f_next;
      break;
    }
    xp = xa;
    fp = fa;
    xa = x_next;
    fa = f_next;
    have_previous = true;
  }

  // --- Illinois regula falsi on the bracket (analytic/illinois.h, the rig's one). -----------
  analytic::IllinoisBracket bracket = xa < xb ? analytic::IllinoisBracket{xa, fa, xb, fb}
                                              : analytic::IllinoisBracket{xb, fb, xa, fa};
  std::vector<std::pair<double, double>> seen = {{xa, fa}, {xb, fb}};  // f before any halving
  auto f = [&](double x) {
    const double fx = eval(x);
    seen.emplace_back(x, fx);
    return fx;
  };
  auto accept = [&](double x, double fx) {
    if (!(std::abs(fx) <= p.f_tolerance)) return false;
    result.x = x;
    result.f = fx;
    return true;
  };
  const analytic::IllinoisEnd end = analytic::ShrinkIllinois(
      f, bracket, p.x_tolerance, p.max_evaluations - result.evaluations, accept);
  if (end == analytic::IllinoisEnd::kAccepted) return done(RootResult::Status::kConverged);
  // The last bracket, with the residuals at its ends as evaluated.
  auto true_f = [&](double x) {
    for (auto it = seen.rbegin(); it != seen.rend(); ++it) {
      if (it->first == x) return it->second;
    }
    return 0.0;
  };
  const double f_a = true_f(bracket.a), f_b = true_f(bracket.b);
  result.bracketed = true;
  result.x_negative = f_a < 0.0 ? bracket.a : bracket.b;
  result.f_negative = f_a < 0.0 ? f_a : f_b;
  result.x_positive = f_a < 0.0 ? bracket.b : bracket.a;
  result.f_positive = f_a < 0.0 ? f_b : f_a;
  return done(end == analytic::IllinoisEnd::kCollapsed ? RootResult::Status::kBracketCollapsed
                                                       : RootResult::Status::kBudgetExhausted);
}

}  // namespace sideswipe::studies
