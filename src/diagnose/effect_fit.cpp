// Bounded derivative-free fit: see effect_fit.h.
#include "diagnose/effect_fit.h"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

namespace sideswipe::diagnose {

double FromUnit(const UnitRange& p, double x) {
  x = std::clamp(x, 0.0, 1.0);
  if (p.log_scale) return std::exp(std::log(p.lo) + x * (std::log(p.hi) - std::log(p.lo)));
  return p.lo + x * (p.hi - p.lo);
}

double ToUnit(const UnitRange& p, double v) {
  v = std::clamp(v, p.lo, p.hi);
  if (p.log_scale) return (std::log(v) - std::log(p.lo)) / (std::log(p.hi) - std::log(p.lo));
  return (v - p.lo) / (p.hi - p.lo);
}

namespace {

UnitRange RangeOf(const FitParam& p) { return {p.lo, p.hi, p.log_scale}; }

struct Context {
  const core::Scenario* base = nullptr;
  const std::vector<FitParam>* params = nullptr;
  const Objective* objective = nullptr;
  int evaluations = 0;
  double best = kFailedObjective;
  std::vector<double> best_x;
};

double Score(Context& c, const std::vector<double>& x) {
  core::Scenario s = *c.base;
  for (std::size_t i = 0; i < x.size(); ++i)
    (*c.params)[i].set(s, FromUnit(RangeOf((*c.params)[i]), x[i]));
  double f = kFailedObjective;
  try {
    f = (*c.objective)(s);
  } catch (const std::exception&) {
    f = kFailedObjective;
  }
  if (!std::isfinite(f)) f = kFailedObjective;
  ++c.evaluations;
  if (f < c.best) {
    c.best = f;
    c.best_x = x;
  }
  return f;
}

double NloptScore(unsigned n, const double* x, double*, void* data) {
  auto* c = static_cast<Context*>(data);
  return Score(*c, std::vector<double>(x, x + n));
}

}  // namespace

FitOutcome FitParameters(const core::Scenario& base, const std::vector<FitParam>& params,
                         const Objective& objective, int max_evaluations,
                         const std::vector<std::vector<double>>& extra_starts, int local_runs) {
  Context c;
  c.base = &base;
  c.params = &params;
  c.objective = &objective;
  const std::size_t n = params.size();
  std::vector<double> x0(n);
  for (std::size_t i = 0; i < n; ++i) x0[i] = ToUnit(RangeOf(params[i]), params[i].start);
  std::vector<std::pair<double, std::vector<double>>> scored{{Score(c, x0), x0}};
  for (const std::vector<double>& start : extra_starts) {
    std::vector<double> x = x0;
    for (std::size_t i = 0; i < n && i < start.size(); ++i) {
      if (start[i] >= 0.0) x[i] = start[i];
    }
    scored.push_back({Score(c, x), x});
  }
  std::sort(scored.begin(), scored.end());
  const int runs = std::clamp(local_runs, 1, static_cast<int>(scored.size()));
  for (int run = 0; run < runs; ++run) {
    const int budget = (max_evaluations - c.evaluations) / (runs - run);
    if (budget <= 2 || n == 0) break;
    nlopt::opt opt(n == 1 ? nlopt::LN_SBPLX : nlopt::LN_BOBYQA, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(NloptScore, &c);
    opt.set_maxeval(budget);
    opt.set_xtol_abs(1e-4);
    opt.set_initial_step(std::vector<double>(n, 0.08));
    std::vector<double> x = scored[static_cast<std::size_t>(run)].second;
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // Budget or round-off stops: the best point seen is kept in the context.
    }
  }
  FitOutcome out;
  out.objective = c.best;
  out.evaluations = c.evaluations;
  out.scenario = base;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = FromUnit(RangeOf(params[i]), c.best_x.empty() ? x0[i] : c.best_x[i]);
    out.values.push_back(v);
    params[i].set(out.scenario, v);
  }
  return out;
}

}  // namespace sideswipe::diagnose
