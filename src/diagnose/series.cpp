// The series-wide diagnosis: see series.h and docs/series.md.
#include "diagnose/series.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <future>
#include <limits>
#include <map>
#include <mutex>
#include <nlopt.hpp>
#include <optional>

#include "core/errors.h"
#include "core/text_format.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "diagnose/effect_fit.h"
#include "diagnose/effect_library.h"
#include "diagnose/gap.h"
#include "diagnose/model_channels.h"
#include "diagnose/series_limits.h"
#include "models/model_run.h"
#include "studies/indexed_workers.h"
#include "studies/stiffness_tuning.h"

namespace sideswipe::diagnose {
namespace {

constexpr double kKph = core::units::kKph_mps;
/// A local fit stops when its last 2 n + 2 evaluations (the points BOBYQA needs to rebuild its
/// model of n parameters) lowered the series chi2 by less than this in all: the search decides at
/// dBIC -6 and the report gives chi2 to 0.1, so smaller gains change no decision [-].
constexpr double kFitStallChi2 = 0.05;
/// Worker threads of the leave-one-test-out folds (issue 12 sets the series budget on 2 cores).
constexpr int kSeriesThreads = 2;
/// Jittered copies of its own start that every fit adds to its starts (seeded by start_seed).
constexpr int kExtraStarts = 3;
/// Half-width of that jitter in each parameter's unit range [0, 1]: a tenth of the range reaches
/// the neighbouring valley of a frequency traded against a damping ratio, yet stays in the region
/// the previous model's fit found [-].
constexpr double kStartJitterUnit = 0.1;
/// Local runs of a leave-one-test-out fold's refit: two, so that no fold rests on one path.
constexpr int kFoldLocalRuns = 2;
/// Two local fits whose chi2 differ by less than this are ties: inside each other's 1-sigma region
/// of one parameter (delta chi2 1), the data cannot prefer one; the tie goes to the fit nearest
/// its start (the previous model's values), which no start order or seed changes [-].
constexpr double kFitTieChi2 = 1.0;
/// A leave-one-test-out score must fall by more than this to justify a term: a held-out chi2 is
/// -2 ln of the predictive likelihood, on the scale of the BIC tie (kSeriesBicTie) [-].
constexpr double kHeldOutTieChi2 = 2.0;

std::string Fixed(double v, int digits) { return core::Format("%.*f", digits, v); }

/// How one case scores a model: noise-weighted chi2 of its time series, or the sum of z^2 over
/// its measured scalars (z = (model - measured) / uncertainty).
struct CaseScorer {
  core::Scenario scene;                 ///< Nominal scene as loaded.
  std::string pair;                     ///< Bumper-pair key.
  std::vector<ScalarQuantity> scalars;  ///< Measured scalars (damage widened by the patch).
  std::optional<SeriesData> data;       ///< Time series, when given.
  double count = 0.0;                   ///< Data count (effective samples or scalars).
  std::atomic<long>* runs = nullptr;

  /// chi2 of `s`; `skip` names a scalar left out (the one a prediction was tuned to).
  double Chi2(const core::Scenario& s, const std::string& skip = "") const {
    thread_local core::Trajectory scratch;
    ++*runs;
    if (data) return diagnose::Chi2(*data, ModelChannels(s, data->grid, scratch), Subset::kAll);
    const std::vector<double> m = ModelScalars(s, scalars, scratch);
    double sum = 0.0;
    for (std::size_t j = 0; j < m.size(); ++j) {
      if (scalars[j].name == skip) continue;
      const double z = (m[j] - scalars[j].measured) / scalars[j].uncertainty;
      sum += z * z;
    }
    return sum;
  }

  /// The residual vector whose squared norm is Chi2(s): z of each scalar, or each time-series
  /// sample's (model - data) * sqrt(weight) / sigma.
  std::vector<double> Residual(const core::Scenario& s) const {
    thread_local core::Trajectory scratch;
    ++*runs;
    std::vector<double> out;
    if (data) {
      const ChannelGrid grid = ModelChannels(s, data->grid, scratch);
      for (const ChannelData& ch : data->channels) {
        const double w = std::sqrt(ch.weight) / ch.sigma;
        for (std::size_t i = 0; i < ch.t_s.size(); ++i)
          out.push_back(w * (grid.At(ch.channel, ch.t_s[i]) - ch.value[i]));
      }
      return out;
    }
    const std::vector<double> m = ModelScalars(s, scalars, scratch);
    for (std::size_t j = 0; j < m.size(); ++j)
      out.push_back((m[j] - scalars[j].measured) / scalars[j].uncertainty);
    return out;
  }
};

/// One fitted number: its bounds, which tests it acts on, and how it is written into a scene.
struct Slot {
  SeriesParameter parameter;  ///< Name, scope, start (value), prior (nominal, sigma).
  UnitRange range;
  std::vector<int> tests;  ///< Indices of the cases it acts on.
  std::string effect;      ///< Library effect it belongs to ("" : k, speed, friction, term).
  int effect_index = 0;    ///< Index among the effect's parameters.
  int generic = -1;        ///< Index into the model's generic terms (-1: none).
};

double FromUnit(const Slot& p, double x) { return diagnose::FromUnit(p.range, x); }
double ToUnit(const Slot& p, double v) { return diagnose::ToUnit(p.range, v); }

/// The parameters of a series model over a set of active cases.
struct Layout {
  SeriesModel model;
  std::vector<int> active;  ///< Case indices in the fit.
  std::vector<Slot> slots;
};

bool Has(const std::vector<int>& v, int i) { return std::find(v.begin(), v.end(), i) != v.end(); }

/// Writes the slots' values into the scene of case `i` (from its nominal scene).
core::Scenario SceneOf(const CaseScorer& c, int i, const Layout& layout,
                       const std::vector<double>& values) {
  core::Scenario s = c.scene;
  for (const std::string& effect : layout.model.effects) {
    const EffectSpec& spec = FindEffect(effect);
    std::vector<double> v(spec.params.size(), 0.0);
    for (std::size_t j = 0; j < layout.slots.size(); ++j) {
      const Slot& slot = layout.slots[j];
      if (slot.effect == effect) v[static_cast<std::size_t>(slot.effect_index)] = values[j];
    }
    ApplyEffect(s, effect, v);
  }
  for (std::size_t j = 0; j < layout.slots.size(); ++j) {
    const Slot& slot = layout.slots[j];
    if (slot.generic >= 0) {
      // Shared by the series: it acts on every case, held-out ones included.
      core::GenericTerm t = layout.model.generic[static_cast<std::size_t>(slot.generic)].term;
      t.coefficient = values[j];
      s.effects.terms.push_back(t);
      continue;
    }
    if (!slot.effect.empty() || !Has(slot.tests, i)) continue;
    if (slot.parameter.name == "k_N_per_m") SetStiffness(s, values[j]);
    if (slot.parameter.name == "closing_speed_kph") s.impact.approach_speed_mps = values[j] * kKph;
    if (slot.parameter.name == "mu_slide") s.contact.mu_slide = values[j];
  }
  return s;
}

struct FitResult {
  std::vector<double> values;  ///< Per slot [units of the slots].
  double chi2 = kFailedObjective;
};

/// Total chi2 of the active cases plus the prior terms.
double SeriesChi2(const std::vector<CaseScorer>& cases, const Layout& layout,
                  const std::vector<double>& values) {
  double sum = 0.0;
  for (std::size_t j = 0; j < layout.slots.size(); ++j) {
    const SeriesParameter& p = layout.slots[j].parameter;
    if (p.sigma > 0.0) sum += std::pow((values[j] - p.nominal) / p.sigma, 2);
  }
  for (int i : layout.active) {
    sum += cases[static_cast<std::size_t>(i)].Chi2(
        SceneOf(cases[static_cast<std::size_t>(i)], i, layout, values));
    if (!std::isfinite(sum)) return kFailedObjective;
  }
  return sum;
}

/// Bounded derivative-free minimisation of SeriesChi2 from the given starts (unit-cube vectors;
/// each is scored, the best `local_runs` refined by LN_BOBYQA, best first or, with
/// options.reverse_start_order, the other way round). Each local run ends at its own best point;
/// of those within kFitTieChi2 of the lowest, the one nearest the first start (the layout's own
/// start) is the fit.
FitResult Fit(const std::vector<CaseScorer>& cases, const Layout& layout,
              const std::vector<std::vector<double>>& starts, int budget, int local_runs,
              const SeriesOptions& options) {
  const std::size_t n = layout.slots.size();
  FitResult best;
  int evaluations = 0;
  nlopt::opt* running = nullptr;  // the local run in progress, stopped when it stalls
  double run_best = kFailedObjective;
  std::vector<double> run_best_x;
  int since_gain = 0;
  const int stall_window = static_cast<int>(2 * n + 2);
  auto score = [&](const std::vector<double>& x) {
    std::vector<double> v(n);
    for (std::size_t j = 0; j < n; ++j) v[j] = FromUnit(layout.slots[j], x[j]);
    double f = kFailedObjective;
    try {
      f = SeriesChi2(cases, layout, v);
    } catch (const std::exception&) {
      f = kFailedObjective;
    }
    ++evaluations;
    if (running) {
      if (f < run_best) run_best_x = x;
      if (f < run_best - kFitStallChi2) {
        run_best = f;
        since_gain = 0;
      } else {
        run_best = std::min(run_best, f);
        if (++since_gain > stall_window) running->force_stop();
      }
    }
    if (f < best.chi2) {
      best.chi2 = f;
      best.values = v;
    }
    return f;
  };
  std::vector<std::pair<double, std::vector<double>>> scored;
  for (const std::vector<double>& x : starts) scored.push_back({score(x), x});
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  using Score = decltype(score);
  const int runs = std::clamp(local_runs, 1, static_cast<int>(scored.size()));
  std::vector<std::pair<double, std::vector<double>>> ends;  // each local run's best (unit)
  for (int k = 0; k < runs && n > 0; ++k) {
    const int run = options.reverse_start_order ? runs - 1 - k : k;
    const int left = (budget - evaluations) / (runs - k);
    if (left <= static_cast<int>(2 * n + 2)) break;
    nlopt::opt opt(n == 1 ? nlopt::LN_SBPLX : nlopt::LN_BOBYQA, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(
        [](unsigned m, const double* x, double*, void* d) {
          return (*static_cast<Score*>(d))(std::vector<double>(x, x + m));
        },
        &score);
    opt.set_maxeval(left);
    opt.set_xtol_abs(1e-4);

    opt.set_initial_step(std::vector<double>(n, 0.06));
    std::vector<double> x = scored[static_cast<std::size_t>(run)].second;
    double f = 0.0;
    running = &opt;
    run_best = scored[static_cast<std::size_t>(run)].first;
    run_best_x = x;
    since_gain = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // Budget, stall or round-off stop: the best point seen is kept.
    }
    running = nullptr;
    ends.push_back({run_best, run_best_x});
  }
  // The tie rule: of the local runs' ends within kFitTieChi2 of the lowest chi2, the nearest to
  // the layout's own start.
  if (!ends.empty() && best.chi2 < kFailedObjective && !starts.empty()) {
    const std::vector<double>& origin = starts.front();
    const double lowest = best.chi2;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& [f, x] : ends) {
      if (!(f < lowest + kFitTieChi2)) continue;
      double d2 = 0.0;
      for (std::size_t j = 0; j < n; ++j) d2 += (x[j] - origin[j]) * (x[j] - origin[j]);
      if (d2 < nearest) {
        nearest = d2;
        best.chi2 = f;
        best.values.assign(n, 0.0);
        for (std::size_t j = 0; j < n; ++j) best.values[j] = FromUnit(layout.slots[j], x[j]);
      }
    }
  }
  if (best.values.empty()) {
    for (std::size_t j = 0; j < n; ++j) best.values.push_back(layout.slots[j].parameter.value);
  }
  return best;
}

/// The slots of `model` over `active` cases; starting values from `previous` (same name and
/// scope) when it has them, else from the paper's tuned k, the nominal speeds and the middle of
/// an effect's range.
Layout MakeLayout(const std::vector<CaseScorer>& cases, const SeriesModel& model,
                  const std::vector<int>& active, const std::vector<SeriesParameter>& previous,
                  const std::vector<double>& k_paper, const SeriesOptions& options) {
  Layout layout{model, active, {}};
  auto start = [&](const std::string& name, const std::string& scope, double fallback) {
    for (const SeriesParameter& p : previous) {
      if (p.name == name && p.scope == scope) return p.value;
    }
    return fallback;
  };
  for (const std::string& effect : model.effects) {
    const EffectSpec& spec = FindEffect(effect);
    for (std::size_t j = 0; j < spec.params.size(); ++j) {
      const EffectParam& e = spec.params[j];
      const double mid = e.log_scale ? std::sqrt(e.lo * e.hi) : 0.5 * (e.lo + e.hi);
      Slot s;
      s.parameter = {e.name, "series", start(e.name, "series", mid), mid, 0.0};
      s.range = {e.lo, e.hi, e.log_scale};
      s.tests = active;
      s.effect = effect;
      s.effect_index = static_cast<int>(j);
      layout.slots.push_back(s);
    }
  }
  for (std::size_t g = 0; g < model.generic.size(); ++g) {
    const SeriesGenericTerm& term = model.generic[g];
    const std::string name = GenericTermName(term.term);
    Slot s;
    s.parameter = {name, "series", start(name, "series", term.term.coefficient), 0.0, 0.0};
    s.range = {-term.bound, term.bound, false};
    s.tests = active;
    s.generic = static_cast<int>(g);
    layout.slots.push_back(s);
  }
  auto stiffness = [&](const std::string& scope, const std::vector<int>& tests) {
    double log_sum = 0.0;
    for (int i : tests) log_sum += std::log(k_paper[static_cast<std::size_t>(i)]);
    const double k0 = std::exp(log_sum / static_cast<double>(tests.size()));
    // A test's k starts from its pair's when the previous model had k per pair.
    const std::string pair = "pair " + cases[static_cast<std::size_t>(tests.front())].pair;
    Slot s;
    s.parameter = {"k_N_per_m", scope, start("k_N_per_m", scope, start("k_N_per_m", pair, k0)), k0,
                   0.0};
    s.range = {k0 / 4.0, k0 * 4.0, true};
    s.tests = tests;
    layout.slots.push_back(s);
  };
  std::vector<std::pair<std::string, std::vector<int>>> pairs;
  for (int i : active) {
    const std::string& p = cases[static_cast<std::size_t>(i)].pair;
    auto it = std::find_if(pairs.begin(), pairs.end(), [&](const auto& e) { return e.first == p; });
    if (it == pairs.end()) {
      pairs.push_back({p, {i}});
    } else {
      it->second.push_back(i);
    }
  }
  if (model.k_per_test) {
    for (int i : active) stiffness("test " + cases[static_cast<std::size_t>(i)].scene.id, {i});
  } else {
    for (const auto& [p, tests] : pairs) stiffness("pair " + p, tests);
  }
  if (model.mu_per_pair) {
    for (const auto& [p, tests] : pairs) {
      const double mu0 = cases[static_cast<std::size_t>(tests.front())].scene.contact.mu_slide;
      Slot s;
      s.parameter = {"mu_slide", "pair " + p, start("mu_slide", "pair " + p, mu0), mu0,
                     options.mu_slide_sigma};
      s.range = {0.25, 0.9, false};
      s.tests = tests;
      layout.slots.push_back(s);
    }
  }
  for (int i : active) {
    const core::Scenario& sc = cases[static_cast<std::size_t>(i)].scene;
    const double v0 = sc.impact.approach_speed_mps / kKph;
    const std::string scope = "test " + sc.id;
    Slot s;
    s.parameter = {"closing_speed_kph", scope, start("closing_speed_kph", scope, v0), v0,
                   options.speed_sigma_kph};
    s.range = {std::max(0.3 * v0, v0 - 5.0 * options.speed_sigma_kph),
               v0 + 5.0 * options.speed_sigma_kph, false};
    s.tests = {i};
    layout.slots.push_back(s);
  }
  return layout;
}

std::vector<double> StartVector(const Layout& layout) {
  std::vector<double> x;
  for (const Slot& s : layout.slots) x.push_back(ToUnit(s, s.parameter.value));
  return x;
}

/// Starts for a fit: the layout's own start, and a grid over the parameters of `new_effect`,
/// each point with the stiffnesses scaled by a few factors (a compliant body in series with the
/// contact spring asks for a stiffer spring, so a grid point at the old k would score unfairly).
/// A generic term starts from its screening estimate (the layout's start), half and 1.5 times it
/// and zero, at the current k: the screening has already refitted k in its linearisation.
std::vector<std::vector<double>> Starts(const Layout& layout, const std::string& new_effect) {
  const std::vector<double> x0 = StartVector(layout);
  std::vector<std::vector<double>> starts{x0};
  std::vector<std::size_t> idx;
  bool generic = false;
  for (std::size_t j = 0; j < layout.slots.size(); ++j) {
    const Slot& slot = layout.slots[j];
    const bool term = slot.generic >= 0 && slot.parameter.name == new_effect;
    generic = generic || term;
    if (!new_effect.empty() && (slot.effect == new_effect || term)) idx.push_back(j);
  }
  if (idx.empty()) return starts;
  if (generic) {
    const Slot& slot = layout.slots[idx.front()];
    for (double share : {0.0, 0.5, 1.5}) {
      std::vector<double> x = x0;
      x[idx.front()] = ToUnit(slot, share * slot.parameter.value);
      starts.push_back(x);
    }
    return starts;
  }
  std::vector<std::vector<double>> grid;
  if (idx.size() == 1) {
    for (double a : {0.1, 0.3, 0.5, 0.7, 0.9}) grid.push_back({a});
  } else {
    for (double a : {0.05, 0.2, 0.35, 0.5, 0.7, 0.9}) {
      for (double b : {0.15, 0.45, 0.8}) grid.push_back({a, b});
    }
  }
  for (double factor : {1.0, 1.4, 2.0, 2.8}) {
    for (const std::vector<double>& g : grid) {
      std::vector<double> x = x0;
      for (std::size_t j = 0; j < idx.size(); ++j) x[idx[j]] = g[j];
      for (std::size_t j = 0; j < layout.slots.size(); ++j) {
        const Slot& slot = layout.slots[j];
        if (slot.parameter.name == "k_N_per_m") x[j] = ToUnit(slot, slot.parameter.value * factor);
      }
      starts.push_back(x);
    }
  }
  return starts;
}

std::vector<SeriesParameter> ParametersOf(const Layout& layout, const std::vector<double>& v) {
  std::vector<SeriesParameter> out;
  for (std::size_t j = 0; j < layout.slots.size(); ++j) {
    SeriesParameter p = layout.slots[j].parameter;
    p.value = v[j];
    const double x = ToUnit(layout.slots[j], v[j]);
    p.at_bound = x < 1e-3 || x > 1.0 - 1e-3;
    out.push_back(p);
  }
  return out;
}

int FreeParameters(const Layout& layout) { return static_cast<int>(layout.slots.size()); }

/// A fitted series model.
struct Fitted {
  Layout layout;
  FitResult fit;
  std::vector<SeriesParameter> parameters;
};

/// SplitMix64: a small counter-based generator whose stream is the same on every platform.
std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Uniform in [-1, 1) from a seed and a counter.
double UniformPlusMinusOne(std::uint64_t seed, std::uint64_t counter) {
  const std::uint64_t bits = SplitMix64(SplitMix64(seed) ^ counter) >> 11;  // 53 bits
  return 2.0 * static_cast<double>(bits) * 0x1.0p-53 - 1.0;
}

/// kExtraStarts copies of the layout's own start, each coordinate moved by up to
/// kStartJitterUnit, from a seed made of options.start_seed and what the fit is (its slots and
/// its cases), so that a fold's starts do not depend on the thread that runs it.
std::vector<std::vector<double>> JitteredStarts(const Layout& layout, unsigned start_seed) {
  std::uint64_t seed = SplitMix64(start_seed);
  for (const Slot& slot : layout.slots) {
    for (char ch : slot.parameter.name + "|" + slot.parameter.scope) seed = SplitMix64(seed ^ ch);
  }
  for (int i : layout.active) seed = SplitMix64(seed ^ static_cast<std::uint64_t>(i + 1));
  const std::vector<double> x0 = StartVector(layout);
  std::vector<std::vector<double>> out;
  std::uint64_t counter = 0;
  for (int k = 0; k < kExtraStarts; ++k) {
    std::vector<double> x = x0;
    for (double& xj : x) {
      xj = std::clamp(xj + kStartJitterUnit * UniformPlusMinusOne(seed, counter++), 0.0, 1.0);
    }
    out.push_back(x);
  }
  return out;
}

Fitted FitModel(const std::vector<CaseScorer>& cases, const SeriesModel& model,
                const std::vector<int>& active, const std::vector<SeriesParameter>& previous,
                const std::vector<double>& k_paper, const SeriesOptions& options,
                const std::string& new_effect, int budget, int local_runs) {
  Fitted f;
  f.layout = MakeLayout(cases, model, active, previous, k_paper, options);
  std::vector<std::vector<double>> starts = Starts(f.layout, new_effect);
  for (std::vector<double>& x : JitteredStarts(f.layout, options.start_seed))
    starts.push_back(std::move(x));
  f.fit = Fit(cases, f.layout, starts, budget, local_runs, options);
  f.parameters = ParametersOf(f.layout, f.fit.values);
  return f;
}

/// Why the model cannot apply `model` (a combination it refuses, models::RequireCanRun), checked
/// on every case at the starting values; "" when it can. A refused candidate is not fitted.
std::string Refusal(const std::vector<CaseScorer>& cases, const SeriesModel& model,
                    const std::vector<int>& active, const std::vector<SeriesParameter>& previous,
                    const std::vector<double>& k_paper, const SeriesOptions& options) {
  const Layout layout = MakeLayout(cases, model, active, previous, k_paper, options);
  std::vector<double> values;
  for (const Slot& s : layout.slots) values.push_back(s.parameter.value);
  for (int i : active) {
    try {
      models::RequireCanRun(SceneOf(cases[static_cast<std::size_t>(i)], i, layout, values),
                            models::ModelKind::kSpring);
    } catch (const core::InputError& e) {
      return e.what();
    }
  }
  return "";
}

/// The held-out prediction of case `j` from a model fitted without it: shared and per-pair
/// values from `fitted`, the nominal speed, and (k per test) k tuned to its damage length.
struct Prediction {
  core::Scenario scene;
  double chi2 = 0.0;
  std::string tuned_to;  ///< Scalar the prediction was tuned to ("" : none).
};

Prediction Predict(const std::vector<CaseScorer>& cases, int j, const Fitted& fitted,
                   std::atomic<long>& runs) {
  const CaseScorer& c = cases[static_cast<std::size_t>(j)];
  Prediction p;
  p.scene = c.scene;
  Layout layout = fitted.layout;
  std::vector<double> values = fitted.fit.values;
  // Carry the pair's stiffness over to the held-out case.
  bool has_k = false;
  for (Slot& s : layout.slots) {
    if (s.parameter.scope == "pair " + c.pair) {
      s.tests.push_back(j);
      has_k = has_k || s.parameter.name == "k_N_per_m";
    }
  }
  p.scene = SceneOf(c, j, layout, values);
  if (!has_k) {
    // k per test, or a pair no other test shares: k tuned to the damage length, as the paper did.
    if (c.scene.measured.SlidingDistance_m()) {
      try {
        const studies::TuneResult t = studies::TuneStiffness(p.scene);
        runs += t.iterations;
        SetStiffness(p.scene, t.k_N_per_m);
        p.tuned_to = "damage_length";
      } catch (const core::ModelError&) {
        // No k reaches the damage: keep the scene's own k.
      }
    }
  }
  p.chi2 = c.Chi2(p.scene, p.tuned_to);
  return p;
}

struct LeaveOneOut {
  double score = 0.0;
  std::vector<Prediction> predictions;  ///< Per case (complete unless stopped).
  int folds = 0;                        ///< Folds computed.
  bool stopped = false;  ///< The score passed `stop_at` before every fold was computed.
};

/// Fit on all but one test, predict it, for every test. The folds run on two worker threads in
/// turn; once the held-out chi2 of the folds done reaches `stop_at` (the score a candidate must
/// beat), the remaining folds are skipped: the candidate cannot pass, and its score is a lower
/// bound.
LeaveOneOut LeaveOneTestOut(const std::vector<CaseScorer>& cases, const Fitted& full,
                            const std::vector<double>& k_paper, const SeriesOptions& options,
                            std::atomic<long>& runs, bool parallel,
                            double stop_at = std::numeric_limits<double>::infinity()) {
  const int n = static_cast<int>(cases.size());
  LeaveOneOut out;
  out.predictions.resize(static_cast<std::size_t>(n));
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  std::mutex mutex;
  double partial = 0.0;
  auto fold = [&](int j, core::Trajectory&) {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (partial >= stop_at) return;
    }
    std::vector<int> active;
    for (int i : full.layout.active) {
      if (i != j) active.push_back(i);
    }
    const Fitted f = FitModel(cases, full.layout.model, active, full.parameters, k_paper, options,
                              "", options.heldout_evaluations, kFoldLocalRuns);
    Prediction p = Predict(cases, j, f, runs);
    const std::lock_guard<std::mutex> lock(mutex);
    partial += p.chi2;
    done[static_cast<std::size_t>(j)] = 1;
    out.predictions[static_cast<std::size_t>(j)] = std::move(p);
  };
  studies::RunIndexed(n, parallel ? kSeriesThreads : 1, fold, {});
  for (int j = 0; j < n; ++j) {
    if (!done[static_cast<std::size_t>(j)]) continue;
    out.score += out.predictions[static_cast<std::size_t>(j)].chi2;
    ++out.folds;
  }
  out.stopped = out.folds < n;
  return out;
}

/// The series residual of the active cases at `values` (each case's Residual, with `extra` added
/// to every scene when given), then one row per prior: its squared norm is SeriesChi2.
Eigen::VectorXd SeriesResidual(const std::vector<CaseScorer>& cases, const Layout& layout,
                               const std::vector<double>& values,
                               const core::GenericTerm* extra = nullptr) {
  std::vector<double> out;
  for (int i : layout.active) {
    const CaseScorer& c = cases[static_cast<std::size_t>(i)];
    core::Scenario s = SceneOf(c, i, layout, values);
    if (extra) s.effects.terms.push_back(*extra);
    const std::vector<double> r = c.Residual(s);
    out.insert(out.end(), r.begin(), r.end());
  }
  for (std::size_t j = 0; j < layout.slots.size(); ++j) {
    const SeriesParameter& p = layout.slots[j].parameter;
    if (p.sigma > 0.0) out.push_back((values[j] - p.nominal) / p.sigma);
  }
  return Eigen::Map<const Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
}

/// d(series residual) / d(unit coordinate) of every slot, by a step of 1 % of its range.
Eigen::MatrixXd UnitJacobian(const std::vector<CaseScorer>& cases, const Layout& layout,
                             const std::vector<double>& values, const Eigen::VectorXd& r) {
  Eigen::MatrixXd a(r.size(), static_cast<Eigen::Index>(layout.slots.size()));
  for (std::size_t j = 0; j < layout.slots.size(); ++j) {
    const Slot& slot = layout.slots[j];
    const double x = ToUnit(slot, values[j]);
    const double h = x < 0.99 ? 0.01 : -0.01;
    std::vector<double> v = values;
    v[j] = FromUnit(slot, x + h);
    a.col(static_cast<Eigen::Index>(j)) = (SeriesResidual(cases, layout, v) - r) / h;
  }
  return a;
}

/// What a round's screening hands to the search: every generic term's linear estimate, best
/// first, with the fit range of its coefficient.
struct Screening {
  std::vector<SeriesScreenedTerm> ranked;
  std::vector<SeriesGenericTerm> specs;  ///< Parallel to `ranked`.
};

/// Screens every generic term (each feature of core::TermFeatures() at each core::TermPlace not
/// yet in the model) at the current model: a probe run of every case with the term at a small
/// coefficient (kScreenForceShare of the peak normal force over the feature's largest value, as
/// discovery.h screens a time series) gives the term's column of the Jacobian of the series
/// residual; every fitted parameter of the current model is projected out of the columns and the
/// residual, so a term is credited only with what k, the speeds, friction and effects cannot do.
Screening Screen(const std::vector<CaseScorer>& cases, const Fitted& current, int round,
                 bool parallel) {
  const Layout& layout = current.layout;
  const std::vector<double>& values = current.fit.values;
  const Eigen::VectorXd r = SeriesResidual(cases, layout, values);
  const Eigen::MatrixXd a = UnitJacobian(cases, layout, values, r);
  const std::vector<core::TermFeature>& features = core::TermFeatures();
  // Feature scales along the current model's runs.
  double peak_normal_N = 0.0;
  std::vector<std::array<double, core::kTermPlaceCount>> scale(features.size());
  for (auto& row : scale) row.fill(0.0);
  for (int i : layout.active) {
    const CaseScorer& c = cases[static_cast<std::size_t>(i)];
    const core::Trajectory traj =
        models::Run(SceneOf(c, i, layout, values), models::ModelKind::kSpring);
    ++*c.runs;
    const std::vector<analytic::TermInputs> along = InputsAlong(traj);
    for (const analytic::TermInputs& in : along)
      peak_normal_N = std::max(peak_normal_N, in.normal_N);
    for (std::size_t f = 0; f < features.size(); ++f) {
      for (int p = 0; p < core::kTermPlaceCount; ++p) {
        const double m = MaxAbsFeature(along, static_cast<int>(f), static_cast<core::TermPlace>(p));
        scale[f][static_cast<std::size_t>(p)] = std::max(scale[f][static_cast<std::size_t>(p)], m);
      }
    }
  }
  struct Column {
    core::GenericTerm term;  ///< At the probe coefficient.
    Eigen::VectorXd j;
  };
  std::vector<Column> cols;
  for (int p = 0; p < core::kTermPlaceCount; ++p) {
    const auto place = static_cast<core::TermPlace>(p);
    for (std::size_t f = 0; f < features.size(); ++f) {
      // The force places only (law places need discovery.h's law probes).
      if (!core::FeatureAllowed(place, static_cast<int>(f)) || core::IsLawPlace(place)) continue;
      bool taken = false;
      for (const SeriesGenericTerm& g : layout.model.generic) {
        taken = taken || (g.term.place == place && g.term.feature == static_cast<int>(f));
      }
      const double m = scale[f][static_cast<std::size_t>(p)];
      if (taken || !(m > 1e-9) || !(peak_normal_N > 0.0)) continue;
      cols.push_back({{place, static_cast<int>(f), kScreenForceShare * peak_normal_N / m}, {}});
    }
  }
  auto probe = [&](std::size_t parity) {
    for (std::size_t i = parity; i < cols.size(); i += 2) {
      try {
        cols[i].j =
            (SeriesResidual(cases, layout, values, &cols[i].term) - r) / cols[i].term.coefficient;
      } catch (const std::exception&) {
        cols[i].j = Eigen::VectorXd::Zero(r.size());
      }
    }
  };
  if (parallel) {
    auto odd = std::async(std::launch::async, probe, 1);
    probe(0);
    odd.get();
  } else {
    probe(0);
    probe(1);
  }
  // Project the current model's parameters out.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  const Eigen::MatrixXd q = Eigen::MatrixXd(qr.householderQ()).leftCols(qr.rank());
  auto project = [&q](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return x - q * (q.transpose() * x);
  };
  const Eigen::VectorXd rp = project(r);
  struct Scored {
    double drop;
    std::size_t col;
    Eigen::VectorXd jp;
  };
  std::vector<Scored> scored;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    Eigen::VectorXd jp = project(cols[i].j);
    const double nn = jp.squaredNorm();
    if (!(nn > 1e-12 * std::max(1.0, cols[i].j.squaredNorm()))) continue;
    const double drop = std::pow(jp.dot(rp), 2) / nn;
    scored.push_back({drop, i, std::move(jp)});
  }
  std::sort(scored.begin(), scored.end(),
            [](const Scored& x, const Scored& y) { return x.drop > y.drop; });
  Screening out;
  for (std::size_t k = 0; k < scored.size(); ++k) {
    const Scored& sc = scored[k];
    const core::GenericTerm& probe_term = cols[sc.col].term;
    SeriesScreenedTerm t;
    t.round = round;
    t.term = GenericTermName(probe_term);
    t.delta_chi2 = sc.drop;
    t.coefficient = -sc.jp.dot(rp) / sc.jp.squaredNorm();
    t.unit = core::CoefficientUnit(probe_term.place, probe_term.feature);
    for (std::size_t m = 0; m < scored.size() && k < 12; ++m) {
      if (m == k) continue;
      const double cosine = sc.jp.dot(scored[m].jp) / (sc.jp.norm() * scored[m].jp.norm());
      if (std::abs(cosine) > kDegenerateCosine) {
        t.degenerate_with.push_back(GenericTermName(cols[scored[m].col].term));
      }
    }
    SeriesGenericTerm spec;
    spec.term = probe_term;
    // The coefficient's range: three times the linear estimate, at least twice the probe and at
    // most twenty probes (a force of 60 % of the peak normal force at the feature's largest).
    const double step = probe_term.coefficient;
    spec.bound = std::clamp(3.0 * std::abs(t.coefficient), 2.0 * step, 20.0 * step);
    spec.term.coefficient = std::clamp(t.coefficient, -spec.bound, spec.bound);
    out.ranked.push_back(t);
    out.specs.push_back(spec);
  }
  return out;
}

/// Linearised covariance of the final parameters in their own units, from the Jacobian of the
/// series residual (chi2 = |r|^2, so cov = (J^T J)^-1); empty when J^T J is singular.
Eigen::MatrixXd Covariance(const std::vector<CaseScorer>& cases, const Layout& layout,
                           const std::vector<double>& values) {
  const Eigen::VectorXd r = SeriesResidual(cases, layout, values);
  Eigen::MatrixXd a = UnitJacobian(cases, layout, values, r);
  for (std::size_t j = 0; j < layout.slots.size(); ++j) {
    // d(value)/d(unit) by the same step, so that the columns are per unit of the value.
    const Slot& slot = layout.slots[j];
    const double x = ToUnit(slot, values[j]);
    const double h = x < 0.99 ? 0.01 : -0.01;
    const double dv = (FromUnit(slot, x + h) - values[j]) / h;
    if (dv != 0.0) a.col(static_cast<Eigen::Index>(j)) /= dv;
  }
  const Eigen::MatrixXd h = a.transpose() * a;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(h);
  if (!lu.isInvertible()) return {};
  return lu.inverse();
}

std::vector<double> Values(const CaseScorer& c, const core::Scenario& s) {
  thread_local core::Trajectory scratch;
  return ModelScalars(s, c.scalars, scratch);
}

double MeanAbsZ(const std::vector<ScalarQuantity>& q, const std::vector<double>& m,
                const std::string& skip = "") {
  double sum = 0.0;
  int n = 0;
  for (std::size_t j = 0; j < q.size(); ++j) {
    if (q[j].name == skip) continue;
    sum += std::abs(m[j] - q[j].measured) / q[j].uncertainty;
    ++n;
  }
  return n ? sum / n : 0.0;
}

}  // namespace

std::string GenericTermName(const core::GenericTerm& term) {
  return core::PlaceKey(term.place) + ":" +
         std::string(core::TermFeatures()[static_cast<std::size_t>(term.feature)].name);
}

std::string BumperPairKey(const core::Scenario& s) {
  const bool front = s.impact.bullet_corner == core::StrikingEnd::kFront;
  const std::string offset =
      core::Format("%+.2f/%+.2f m", s.bullet_corner_offset_m[0], s.bullet_corner_offset_m[1]);
  return std::string(front ? "front" : "rear") + " corner " + offset + " on the " +
         (s.impact.struck_side == core::StruckSide::kLeft ? "left" : "right") + " side";
}

double Chi2Quantile95(double dof) {
  if (dof <= 0.0) return 0.0;
  const double z = 1.6448536269514722;  // standard normal 95 % point
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

std::vector<std::size_t> SeriesCheckOrder(const std::vector<SeriesCandidate>& candidates) {
  std::vector<std::size_t> pool;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const SeriesCandidate& c = candidates[i];
    if (c.refused.empty() && !c.failed && c.delta_bic < -kScalarBicThreshold) pool.push_back(i);
  }
  std::vector<std::size_t> order;
  while (!pool.empty()) {
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i : pool) lowest = std::min(lowest, candidates[i].delta_bic);
    // Of the ties with the lowest, the fewest free parameters, then the earliest in the list.
    std::size_t pick = pool.size();
    for (std::size_t k = 0; k < pool.size(); ++k) {
      const SeriesCandidate& c = candidates[pool[k]];
      if (!(c.delta_bic < lowest + kSeriesBicTie)) continue;
      if (pick == pool.size() || c.free_parameters < candidates[pool[pick]].free_parameters)
        pick = k;
    }
    order.push_back(pool[pick]);
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(pick));
  }
  return order;
}

namespace {

/// `cases` with every input a fit reads (the measured scalars, the nominal closing speed, the
/// time-series samples) multiplied by 1 + options.input_relative * u, u uniform in [-1, 1) from
/// options.input_seed and a counter; unchanged when the seed is 0.
std::vector<MeasuredCase> PerturbedInputs(const std::vector<MeasuredCase>& cases,
                                          const SeriesOptions& options) {
  std::vector<MeasuredCase> out = cases;
  if (options.input_seed == 0) return out;
  std::uint64_t counter = 0;
  auto nudge = [&](double& v) {
    v *= 1.0 + options.input_relative * UniformPlusMinusOne(options.input_seed, counter++);
  };
  auto nudge_optional = [&](std::optional<double>& v) {
    if (v) nudge(*v);
  };
  for (MeasuredCase& c : out) {
    core::MeasuredValues& m = c.scenario.measured;
    for (std::optional<double>* v :
         {&m.damage_length_m, &m.patch_width_m, &m.duration_s, &m.peak_ax_g, &m.peak_ay_g,
          &m.delta_v_mps, &m.bullet_fx_N, &m.bullet_fy_N, &m.target_fx_N, &m.target_fy_N,
          &m.crush_depth_m}) {
      nudge_optional(*v);
    }
    nudge(c.scenario.impact.approach_speed_mps);
    if (c.series) {
      for (std::vector<double>& channel : c.series->values) {
        for (double& v : channel) {
          if (std::isfinite(v)) nudge(v);
        }
      }
    }
  }
  return out;
}

/// The search of DiagnoseSeries, once, with the options' seeds and start order.
SeriesResult SearchSeries(const std::vector<MeasuredCase>& given, const SeriesOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<MeasuredCase> measured = PerturbedInputs(given, options);
  if (measured.size() < 2) {
    throw core::InputError("diagnose --series", std::to_string(measured.size()) + " scene(s)",
                           "at least two scenes (a series fits what the tests share)");
  }
  if (!(options.speed_sigma_kph > 0.0) || !(options.patch_sigma_m >= 0.0) ||
      !(options.mu_slide_sigma > 0.0)) {
    throw core::InputError("series options",
                           "speed sigma " + Fixed(options.speed_sigma_kph, 3) + " km/h, patch " +
                               Fixed(options.patch_sigma_m, 3) + " m",
                           "positive speed and friction sigmas and a patch sigma of at least 0");
  }
  std::vector<std::string> terms = options.terms;
  if (terms.empty()) {
    terms = {kPerTestStiffness, kPerPairFriction};
    for (const EffectSpec& e : EffectLibrary()) terms.push_back(e.name);
    terms.push_back(kDiscoveryTerms);
  }
  for (const std::string& t : terms) {
    bool known = t == kPerTestStiffness || t == kPerPairFriction || t == kDiscoveryTerms;
    std::string names;
    for (const EffectSpec& e : EffectLibrary()) {
      known = known || e.name == t;
      names += (names.empty() ? "" : ", ") + e.name;
    }
    if (!known) {
      throw core::InputError("--terms", t,
                             std::string(kPerTestStiffness) + ", " + kPerPairFriction + ", " +
                                 kDiscoveryTerms + " or a library effect (" + names + ")");
    }
  }
  const bool discover = std::find(terms.begin(), terms.end(), kDiscoveryTerms) != terms.end();
  terms.erase(std::remove(terms.begin(), terms.end(), kDiscoveryTerms), terms.end());
  SeriesResult r;
  r.speed_sigma_kph = options.speed_sigma_kph;
  r.patch_sigma_m = options.patch_sigma_m;
  std::atomic<long> runs{0};
  std::vector<CaseScorer> cases(measured.size());
  for (std::size_t i = 0; i < measured.size(); ++i) {
    CaseScorer& c = cases[i];
    c.scene = measured[i].scenario;
    c.runs = &runs;
    if (c.scene.contact.law.kind != core::ForceLawSpec::Kind::kLinear) {
      throw core::InputError(c.scene.source_file + ": contact.law", "a non-linear law",
                             "the linear spring (the base model the series extends)");
    }
    if (c.scene.effects.AnyOn()) {
      throw core::InputError(c.scene.source_file + ": [effects]", "an effect switched on",
                             "the base model (the series adds effects itself)");
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (cases[k].scene.id == c.scene.id) {
        throw core::InputError("diagnose --series", "scene id " + c.scene.id + " twice",
                               "each test once");
      }
    }
    c.pair = BumperPairKey(c.scene);
    c.scalars = MeasuredScalars(c.scene);
    for (ScalarQuantity& q : c.scalars) {
      if (q.name == "damage_length")
        q.uncertainty = std::hypot(q.uncertainty, options.patch_sigma_m);
    }
    if (measured[i].series) {
      const SeriesData raw = PrepareSeries(*measured[i].series, c.scene.solver.filter_hz, nullptr);
      core::Trajectory scratch;
      const ChannelGrid pre = ModelChannels(c.scene, raw.grid, scratch);
      c.data = PrepareSeries(*measured[i].series, c.scene.solver.filter_hz, &pre);
      if (c.data->channels.empty()) {
        throw core::InputError(measured[i].series->source, "no samples in 0..1.5 s",
                               "at least one channel with samples after first contact");
      }
      c.count = EffectiveCount(*c.data);
    } else {
      if (c.scalars.empty()) {
        throw core::InputError(c.scene.source_file + ": [measured]", "no measured scalars",
                               "a time series (--measured FILE.csv) or measured scalars");
      }
      c.count = static_cast<double>(c.scalars.size());
    }
    if (std::find(r.pairs.begin(), r.pairs.end(), c.pair) == r.pairs.end())
      r.pairs.push_back(c.pair);
  }
  const int n = static_cast<int>(cases.size());
  std::vector<int> all;
  for (int i = 0; i < n; ++i) all.push_back(i);
  r.data_count = n;  // the speed priors
  for (const CaseScorer& c : cases) r.data_count += c.count;

  // The paper's model: k per test tuned to the damage length, nominal speeds, no effect.
  std::vector<double> k_paper(static_cast<std::size_t>(n));
  std::vector<core::Scenario> paper(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    core::Scenario s = cases[static_cast<std::size_t>(i)].scene;
    if (s.measured.SlidingDistance_m()) {
      try {
        const studies::TuneResult t = studies::TuneStiffness(s);
        runs += t.iterations;
        SetStiffness(s, t.k_N_per_m);
      } catch (const core::ModelError&) {
        // No k reaches the damage: the scene's own k stands for the paper's.
      }
    }
    k_paper[static_cast<std::size_t>(i)] = s.contact.law.stiffness_N_per_m;
    paper[static_cast<std::size_t>(i)] = s;
  }

  // Model runs and wall time per phase of the search (the profile of docs/series.md "Speed").
  long runs_mark = runs.load();
  auto mark_time = t0;
  auto mark = [&](const std::string& phase, int round) {
    const auto now = std::chrono::steady_clock::now();
    const long now_runs = runs.load();
    r.phases.push_back({phase, round, now_runs - runs_mark,
                        std::chrono::duration<double>(now - mark_time).count()});
    runs_mark = now_runs;
    mark_time = now;
    if (options.progress) options.progress(phase, round, now_runs);
  };
  mark("paper's model (k tuned per test)", 0);
  const double log_n = std::log(r.data_count);
  SeriesModel model;
  Fitted current =
      FitModel(cases, model, all, {}, k_paper, options, "", options.fit_evaluations, 2);
  r.chi2_base = current.fit.chi2;
  LeaveOneOut loo_current =
      LeaveOneTestOut(cases, current, k_paper, options, runs, options.parallel);
  r.loo_base = loo_current.score;
  mark("series base: fit and leave-one-test-out", 0);

  double chi2_before_discovery = -1.0;  // the model's chi2 before its first generic term
  for (int round = 1; round <= options.max_rounds; ++round) {
    std::vector<std::string> open;
    for (const std::string& t : terms) {
      const bool added = std::find(r.terms.begin(), r.terms.end(), t) != r.terms.end();
      if (!added) open.push_back(t);
    }
    // Discovery: the best screened generic terms join the round's candidates.
    std::map<std::string, SeriesGenericTerm> generic;
    std::map<std::string, double> screen_drop;
    if (discover) {
      const Screening screening = Screen(cases, current, round, options.parallel);
      mark("screening of the generic terms", round);
      for (std::size_t i = 0; i < screening.ranked.size(); ++i) {
        if (i < 12) r.screened.push_back(screening.ranked[i]);
        if (static_cast<int>(i) < options.screened_candidates) {
          open.push_back(screening.ranked[i].term);
          generic[screening.ranked[i].term] = screening.specs[i];
          screen_drop[screening.ranked[i].term] = screening.ranked[i].delta_chi2;
        }
      }
    }
    if (open.empty()) break;
    struct Outcome {
      SeriesCandidate candidate;
      Fitted fitted;
      LeaveOneOut loo;
    };
    auto evaluate = [&, round](const std::string& term) {
      Outcome o;
      SeriesModel m = current.layout.model;
      std::string new_effect;
      if (term == kPerTestStiffness) {
        m.k_per_test = true;
      } else if (term == kPerPairFriction) {
        m.mu_per_pair = true;
      } else if (generic.count(term)) {
        m.generic.push_back(generic.at(term));
        new_effect = term;
      } else {
        m.effects.push_back(term);
        new_effect = term;
      }
      SeriesCandidate& c = o.candidate;
      c.round = round;
      c.term = term;
      c.loo_current = loo_current.score;
      c.refused = Refusal(cases, m, all, current.parameters, k_paper, options);
      if (!c.refused.empty()) {
        c.verdict = "refused: " + c.refused;
        return o;
      }
      o.fitted = FitModel(cases, m, all, current.parameters, k_paper, options, new_effect,
                          options.fit_evaluations, 2);
      c.chi2 = o.fitted.fit.chi2;
      c.free_parameters = FreeParameters(o.fitted.layout);
      const int dp = c.free_parameters - FreeParameters(current.layout);
      c.delta_bic = dp * log_n + c.chi2;  // less the current chi2, once it is polished
      if (screen_drop.count(term)) c.screen_delta_chi2 = screen_drop.at(term);
      for (const SeriesParameter& p : o.fitted.parameters) {
        if (p.scope == "series") c.shared.push_back(p);
      }
      return o;
    };
    // The current model refitted from its own values beside the candidates: each candidate is a
    // fresh fit, so a current model that had not quite converged would make any term look good.
    auto polish = [&] {
      return FitModel(cases, current.layout.model, all, current.parameters, k_paper, options, "",
                      options.fit_evaluations / 2, 2);
    };
    std::future<Fitted> polished;
    if (options.parallel) polished = std::async(std::launch::async, polish);
    std::vector<Outcome> outcomes;
    if (options.parallel) {
      std::vector<std::future<Outcome>> futures;
      for (const std::string& t : open) {
        futures.push_back(std::async(std::launch::async, evaluate, t));
      }
      for (auto& f : futures) outcomes.push_back(f.get());
    } else {
      for (const std::string& t : open) outcomes.push_back(evaluate(t));
    }
    const Fitted refit = options.parallel ? polished.get() : polish();
    mark("candidate fits and the current model's refit", round);
    if (refit.fit.chi2 < current.fit.chi2) current = refit;
    for (Outcome& o : outcomes) {
      SeriesCandidate& c = o.candidate;
      if (!c.refused.empty()) continue;
      if (!(c.chi2 < kFailedObjective)) {
        c.failed = true;
        c.verdict = "failed: no run of the series finished in the fit";
        continue;
      }
      c.delta_bic -= current.fit.chi2;
      c.verdict = "dBIC " + Fixed(c.delta_bic, 1) + " above -" + Fixed(kScalarBicThreshold, 0);
    }
    // The leave-one-test-out check, in the order of dBIC, until a term passes it: the first that
    // does is the justified term of lowest BIC.
    std::vector<SeriesCandidate> round_candidates;
    for (const Outcome& o : outcomes) round_candidates.push_back(o.candidate);
    const std::vector<std::size_t> order = SeriesCheckOrder(round_candidates);
    const double must_beat = loo_current.score - kHeldOutTieChi2;
    int best = -1;
    for (std::size_t i : order) {
      Outcome& o = outcomes[i];
      SeriesCandidate& c = o.candidate;
      if (best >= 0) {
        c.verdict = "not checked: a term of lower BIC passed first";
        continue;
      }
      o.loo = LeaveOneTestOut(cases, o.fitted, k_paper, options, runs, options.parallel, must_beat);
      c.loo = o.loo.score;
      c.loo_folds = o.loo.folds;
      c.justified = !o.loo.stopped && c.loo < must_beat;
      c.verdict = c.justified ? "justified"
                              : core::Format(
                                    "leave-one-test-out score does not fall by more "
                                    "than %.0f",
                                    kHeldOutTieChi2);
      if (o.loo.stopped) {
        c.verdict += core::Format(" (stopped after %d of %zu folds: already above %.1f)",
                                  o.loo.folds, cases.size(), must_beat);
      }
      if (c.justified) best = static_cast<int>(i);
    }
    mark("leave-one-test-out checks", round);
    for (const Outcome& o : outcomes) r.candidates.push_back(o.candidate);
    if (best < 0) break;
    Outcome& w = outcomes[static_cast<std::size_t>(best)];
    if (generic.count(w.candidate.term) && chi2_before_discovery < 0.0)
      chi2_before_discovery = current.fit.chi2;
    r.terms.push_back(w.candidate.term);
    current = w.fitted;
    loo_current = w.loo;
  }

  r.model = current.layout.model;
  r.parameters = current.parameters;
  r.chi2_final = current.fit.chi2;
  r.free_parameters = FreeParameters(current.layout);
  double priors = 0.0;  // the friction priors count as data like the speed priors
  for (const SeriesParameter& p : r.parameters) {
    if (p.sigma > 0.0 && p.name != "closing_speed_kph") priors += 1.0;
  }
  r.data_count += priors;
  r.chi2_limit = Chi2Quantile95(r.data_count - r.free_parameters);
  r.verdict = r.chi2_final <= r.chi2_limit ? "explained" : "unexplained";
  r.loo_final = loo_current.score;

  // Linearised errors of the final parameters, and the pairs the data hardly separate.
  const Eigen::MatrixXd cov = Covariance(cases, current.layout, current.fit.values);
  if (cov.size() > 0) {
    const Eigen::Index np = cov.rows();
    for (Eigen::Index j = 0; j < np; ++j) {
      r.parameters[static_cast<std::size_t>(j)].std_error = std::sqrt(std::max(0.0, cov(j, j)));
    }
    auto label = [&](Eigen::Index j) {
      const SeriesParameter& p = r.parameters[static_cast<std::size_t>(j)];
      return p.name + " (" + p.scope + ")";
    };
    for (Eigen::Index j = 0; j < np; ++j) {
      for (Eigen::Index k = j + 1; k < np; ++k) {
        const double rho = cov(j, k) / std::sqrt(cov(j, j) * cov(k, k));
        if (std::abs(rho) > 0.9) r.correlations.push_back({label(j), label(k), rho});
      }
    }
  }
  // The discovered terms, grouped by where they act, with their largest force along the runs.
  const std::vector<SeriesGenericTerm>& found = current.layout.model.generic;
  for (std::size_t g = 0; g < found.size(); ++g) {
    const core::TermPlace place = found[g].term.place;
    auto it = std::find_if(r.discovered.begin(), r.discovered.end(), [&](const Discovered& d) {
      return d.acts_on == core::PlaceBody(place) && d.direction == core::PlaceDirection(place);
    });
    if (it == r.discovered.end()) {
      Discovered d;
      d.kind = TermKind(place);
      d.acts_on = core::PlaceBody(place);
      d.direction = core::PlaceDirection(place);
      const double n_data = std::max(1.0, r.data_count);
      d.gap_before = std::sqrt(std::max(0.0, chi2_before_discovery) / n_data);
      d.gap_after = std::sqrt(r.chi2_final / n_data);
      r.discovered.push_back(d);
      it = r.discovered.end() - 1;
    }
    DiscoveredTerm t;
    t.term = found[g].term;
    for (std::size_t j = 0; j < current.layout.slots.size(); ++j) {
      if (current.layout.slots[j].generic == static_cast<int>(g)) {
        t.term.coefficient = r.parameters[j].value;
        t.std_error = r.parameters[j].std_error;
      }
    }
    t.name = std::string(core::TermFeatures()[static_cast<std::size_t>(t.term.feature)].name);
    t.unit = core::CoefficientUnit(place, t.term.feature);
    t.coefficient = t.term.coefficient;
    it->terms.push_back(t);
  }

  for (int i = 0; i < n; ++i) {
    const CaseScorer& c = cases[static_cast<std::size_t>(i)];
    const Prediction& pred = loo_current.predictions[static_cast<std::size_t>(i)];
    SeriesTestResult t;
    t.id = c.scene.id;
    t.pair = c.pair;
    t.mode = c.data ? "time series" : "scalars";
    const core::Scenario fitted = SceneOf(c, i, current.layout, current.fit.values);
    t.k_paper_N_per_m = k_paper[static_cast<std::size_t>(i)];
    t.k_N_per_m = fitted.contact.law.stiffness_N_per_m;
    t.speed_nominal_kph = c.scene.impact.approach_speed_mps / kKph;
    t.speed_fitted_kph = fitted.impact.approach_speed_mps / kKph;
    t.chi2_paper = c.Chi2(paper[static_cast<std::size_t>(i)]);
    t.chi2_fitted = c.Chi2(fitted);
    t.chi2_predicted = pred.chi2;
    const std::vector<double> vp = Values(c, paper[static_cast<std::size_t>(i)]);
    const std::vector<double> vf = Values(c, fitted);
    const std::vector<double> vq = Values(c, pred.scene);
    t.gap_paper = MeanAbsZ(c.scalars, vp);
    t.gap_fitted = MeanAbsZ(c.scalars, vf);
    t.gap_predicted = MeanAbsZ(c.scalars, vq, pred.tuned_to);
    for (std::size_t j = 0; j < c.scalars.size(); ++j) {
      t.rows.push_back({c.scalars[j], vp[j], vf[j], vq[j], c.scalars[j].name != pred.tuned_to});
    }
    const double share = c.scene.bullet.mass_kg / (c.scene.bullet.mass_kg + c.scene.target.mass_kg);
    const double cos_angle = std::cos(c.scene.impact.approach_angle_rad);
    t.bound_nominal_mps = share * c.scene.impact.approach_speed_mps * cos_angle;
    t.bound_fitted_mps = share * fitted.impact.approach_speed_mps * cos_angle;
    core::Scenario s = fitted;
    s.solver.end_time_s = std::min(s.solver.end_time_s, 3.0);
    const core::Trajectory traj = models::Run(s, models::ModelKind::kSpring);
    const core::Summary sum = core::Summarize(traj, s);
    t.separated = sum.contact.separated;
    t.target_peak_roll_rad = sum.target.peak_roll_rad;
    t.delta_v_peak_fitted_mps = sum.target.delta_v_peak_mps;
    core::Scenario sp = paper[static_cast<std::size_t>(i)];
    sp.solver.end_time_s = s.solver.end_time_s;
    t.delta_v_peak_paper_mps =
        core::Summarize(models::Run(sp, models::ModelKind::kSpring), sp).target.delta_v_peak_mps;
    t.bullet_final_u_mps = traj.samples.back().bullet.u_mps;
    for (Discovered& d : r.discovered) {
      for (const analytic::TermInputs& in : InputsAlong(traj)) {
        double force = 0.0;
        for (const DiscoveredTerm& term : d.terms) {
          const int vehicle = static_cast<int>(term.term.place) < 3 ? 0 : 1;
          force += term.coefficient * analytic::FeatureValue(term.term.feature, in, vehicle);
        }
        d.peak_force = std::max(d.peak_force, std::abs(force));
      }
    }
    r.tests.push_back(t);
  }
  for (Discovered& d : r.discovered) d.interpretation = InterpretTerms(d, cases.front().scene);
  r.limits = ScalingLimits(r.tests);
  mark("final model: errors, per-test tables", 0);
  r.model_runs = runs.load();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

SeriesResult DiagnoseSeries(const std::vector<MeasuredCase>& measured,
                            const SeriesOptions& options) {
  if (options.stability_runs < 0 || options.stability_runs > kSeriesStabilityRuns) {
    throw core::InputError("series options", std::to_string(options.stability_runs),
                           "0 to " + std::to_string(kSeriesStabilityRuns) + " stability runs");
  }
  if (!(options.input_relative >= 0.0 && options.input_relative <= 1e-3)) {
    throw core::InputError("series options", Fixed(options.input_relative, 12),
                           "an input perturbation of 0 to 1e-3 (round-off, not noise)");
  }
  SeriesResult r = SearchSeries(measured, options);
  if (options.stability_runs == 0) return r;
  // The perturbations, in order: two other seeds of the extra starts, the inputs perturbed with
  // two seeds, the other order of the local runs.
  std::vector<std::pair<std::string, SeriesOptions>> perturbations;
  for (unsigned k = 1; k <= 2; ++k) {
    SeriesOptions o = options;
    o.start_seed = options.start_seed + k;
    perturbations.push_back({"start seed " + std::to_string(o.start_seed), o});
  }
  for (unsigned k = 1; k <= 2; ++k) {
    SeriesOptions o = options;
    o.input_seed = options.input_seed + k;
    o.input_relative = kStabilityInputRelative;
    perturbations.push_back(
        {core::Format("inputs x (1 + %.0e u), seed %u", o.input_relative, o.input_seed), o});
  }
  {
    SeriesOptions o = options;
    o.reverse_start_order = !options.reverse_start_order;
    perturbations.push_back({"other start order", o});
  }
  r.stability.push_back(
      {"as given", r.terms, r.chi2_final, r.loo_final, r.model_runs, r.seconds, r.candidates});
  for (int k = 0; k < options.stability_runs; ++k) {
    auto [label, o] = perturbations[static_cast<std::size_t>(k)];
    o.stability_runs = 0;
    if (options.progress) {
      o.progress = [&options, label = label](const std::string& phase, int round, long runs) {
        options.progress("stability run (" + label + "): " + phase, round, runs);
      };
    }
    const SeriesResult p = SearchSeries(measured, o);
    r.stability.push_back(
        {label, p.terms, p.chi2_final, p.loo_final, p.model_runs, p.seconds, p.candidates});
    if (options.progress) {
      std::string terms;
      for (const std::string& t : p.terms) terms += (terms.empty() ? "" : ", ") + t;
      options.progress("stability run (" + label + ") gave " + (terms.empty() ? "none" : terms), 0,
                       r.model_runs + r.stability_model_runs + p.model_runs);
    }
    r.stability_seconds += p.seconds;
    r.stability_model_runs += p.model_runs;
  }
  SummariseStability(r);
  return r;
}

void SummariseStability(SeriesResult& r) {
  r.selection_candidates.clear();
  r.selection_common_terms.clear();
  if (r.stability.size() < 2) {
    r.selection = "not checked";
    return;
  }
  for (const SeriesStabilityRun& run : r.stability) {
    auto it = std::find_if(r.selection_candidates.begin(), r.selection_candidates.end(),
                           [&](const SeriesSelectionCandidate& c) { return c.terms == run.terms; });
    if (it == r.selection_candidates.end()) {
      r.selection_candidates.push_back({run.terms, {}, run.chi2_final, run.loo_final});
      it = r.selection_candidates.end() - 1;
    }
    it->runs.push_back(run.perturbation);
  }
  r.selection = r.selection_candidates.size() == 1 ? "stable" : "undecided";
  r.selection_common_terms = r.stability.front().terms;
  for (const SeriesStabilityRun& run : r.stability) {
    std::size_t k = 0;
    while (k < r.selection_common_terms.size() && k < run.terms.size() &&
           run.terms[k] == r.selection_common_terms[k]) {
      ++k;
    }
    r.selection_common_terms.resize(k);
  }
}

}  // namespace sideswipe::diagnose
