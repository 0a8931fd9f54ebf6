// The discrepancy workflow: see diagnosis.h.
#include "diagnose/diagnosis.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <sstream>

#include "core/errors.h"
#include "diagnose/effect_fit.h"
#include "diagnose/effect_library.h"
#include "studies/stiffness_tuning.h"

namespace sideswipe::diagnose {
namespace {

/// How a case scores a model: the full chi2, and folds of a held-out split (train, test).
struct Evaluator {
  std::function<double(const core::Scenario&)> full;
  std::function<double(const core::Scenario&, int)> train;
  std::function<double(const core::Scenario&, int)> test;
  std::function<double(const core::Scenario&)> gap;
  int folds = 1;
  double n_eff = 1.0;
  double bic_threshold = kSeriesBicThreshold;
};

FitParam StiffnessParam(double k_center_N_per_m, double span, double start) {
  return {"k_N_per_m",
          k_center_N_per_m / span,
          k_center_N_per_m * span,
          true,
          start,
          [](core::Scenario& s, double v) { SetStiffness(s, v); }};
}

std::vector<FitParam> CandidateParams(const std::string& effect, double k_N_per_m) {
  std::vector<FitParam> params{StiffnessParam(k_N_per_m, 3.0, k_N_per_m)};
  const EffectSpec& spec = FindEffect(effect);
  for (std::size_t i = 0; i < spec.params.size(); ++i) {
    const EffectParam& p = spec.params[i];
    const double mid = p.log_scale ? std::sqrt(p.lo * p.hi) : 0.5 * (p.lo + p.hi);
    params.push_back({p.name, p.lo, p.hi, p.log_scale, mid,
                      [effect, i, n = spec.params.size()](core::Scenario& s, double v) {
                        // Keep the other parameters of the effect as they are in `s`.
                        std::vector<double> values(n, 0.0);
                        const core::EffectsParams& fx = s.effects;
                        if (effect == "sprung_mass_compliance") {
                          values = {fx.sprung_frequency_hz, fx.sprung_damping_ratio};
                        }
                        values[i] = v;
                        ApplyEffect(s, effect, values);
                      }});
  }
  return params;
}

/// Starting grid: the stiffness at the current value, 25 % either side and the scene's value
/// (fractions of its log range); each effect parameter at ten points of its range (the second
/// parameter of the sprung mass at three).
std::vector<std::vector<double>> CandidateStarts(std::size_t effect_params,
                                                 double k_scene_fraction) {
  std::vector<std::vector<double>> starts;
  const double step = std::log(1.25) / std::log(9.0);  // the k range spans a factor 9
  for (double k : {0.5, 0.5 - step, 0.5 + step, std::clamp(k_scene_fraction, 0.0, 1.0)}) {
    for (double a : {0.05, 0.15, 0.25, 0.35, 0.45, 0.55, 0.65, 0.75, 0.85, 0.95}) {
      if (effect_params == 1) {
        starts.push_back({k, a});
      } else {
        for (double b : {0.2, 0.5, 0.8}) starts.push_back({k, a, b});
      }
    }
  }
  return starts;
}

/// Held-out score of `fit` (parameters `params` at `values`): each fold refitted on its training
/// part from `values`, scored on its test part.
double HeldOut(const Evaluator& ev, const core::Scenario& fit, std::vector<FitParam> params,
               const std::vector<double>& values, int evaluations) {
  for (std::size_t i = 0; i < params.size(); ++i) params[i].start = values[i];
  double sum = 0.0;
  for (int fold = 0; fold < ev.folds; ++fold) {
    const Objective train = [&ev, fold](const core::Scenario& s) { return ev.train(s, fold); };
    const FitOutcome refit = FitParameters(fit, params, train, evaluations);
    sum += ev.test(refit.scenario, fold);
  }
  return sum;
}

NamedValues ParametersOf(const core::Scenario& s, const std::vector<std::string>& effects) {
  NamedValues out{{"k_N_per_m", s.contact.law.stiffness_N_per_m}};
  const core::EffectsParams& fx = s.effects;
  for (const std::string& e : effects) {
    if (e == "rolling_resistance") out.push_back({"c_rr", fx.rolling_resistance_c_rr});
    if (e == "contact_damping") out.push_back({"c_N_s_per_m", fx.contact_damping_N_s_per_m});
    if (e == "progressive_stiffness") {
      out.push_back({"k1_N_per_m", s.contact.law.stiffness_N_per_m});
      out.push_back({"k2_N_per_m2", fx.progressive_k2_N_per_m2});
    }
    if (e == "contact_hysteresis") out.push_back({"ku_over_k", fx.hysteresis_ku_over_k});
    if (e == "sprung_mass_compliance") {
      out.push_back({"fs_hz", fx.sprung_frequency_hz});
      out.push_back({"zeta_s", fx.sprung_damping_ratio});
    }
  }
  return out;
}

std::string Fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

}  // namespace

DiagnosisResult Diagnose(const MeasuredCase& measured, const DiagnoseOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  DiagnosisResult r;
  std::atomic<int> runs{0};
  r.case_id = measured.scenario.id;
  core::Scenario scene = measured.scenario;
  r.k_scene_N_per_m = scene.contact.law.stiffness_N_per_m;
  if (scene.contact.law.kind != core::ForceLawSpec::Kind::kLinear) {
    throw core::InputError(scene.source_file + ": contact.law", "a non-linear law",
                           "the linear spring (the base model the workflow extends)");
  }
  Evaluator ev;
  std::vector<ScalarQuantity> quantities;
  if (measured.series) {
    r.mode = "time series";
    // Offsets need the model's pre-contact values (the approach speed on forward speeds).
    const SeriesData raw = PrepareSeries(*measured.series, scene.solver.filter_hz, nullptr);
    core::Trajectory scratch;
    const ChannelGrid pre = ModelChannels(scene, raw.grid, scratch);
    r.data = PrepareSeries(*measured.series, scene.solver.filter_hz, &pre);
    if (r.data.channels.empty()) {
      throw core::InputError(measured.series->source, "no samples in 0..1.5 s",
                             "at least one channel with samples after first contact");
    }
    const SeriesData* data = &r.data;
    auto grid = [data, &runs](const core::Scenario& s) {
      thread_local core::Trajectory scratch;
      ++runs;
      return ModelChannels(s, data->grid, scratch);
    };
    ev.full = [data, grid](const core::Scenario& s) { return Chi2(*data, grid(s), Subset::kAll); };
    ev.train = [data, grid](const core::Scenario& s, int) {
      return Chi2(*data, grid(s), Subset::kFitBlocks);
    };
    ev.test = [data, grid](const core::Scenario& s, int) {
      return Chi2(*data, grid(s), Subset::kHeldOutBlocks);
    };
    ev.gap = [data, grid](const core::Scenario& s) { return MeanGap(ChannelGaps(*data, grid(s))); };
    ev.n_eff = EffectiveCount(r.data);
  } else {
    r.mode = "scalars";
    quantities = MeasuredScalars(scene);
    if (quantities.empty()) {
      throw core::InputError(scene.source_file + ": [measured]", "no measured scalars",
                             "a time series (--measured FILE.csv) or measured scalars");
    }
    const std::vector<ScalarQuantity>* q = &quantities;
    auto z = [q, &runs](const core::Scenario& s) {
      thread_local core::Trajectory scratch;
      ++runs;
      const std::vector<double> m = ModelScalars(s, *q, scratch);
      std::vector<double> out;
      for (std::size_t j = 0; j < m.size(); ++j) {
        out.push_back((m[j] - (*q)[j].measured) / (*q)[j].uncertainty);
      }
      return out;
    };
    ev.full = [z](const core::Scenario& s) {
      double sum = 0.0;
      for (double v : z(s)) sum += v * v;
      return sum;
    };
    ev.train = [z](const core::Scenario& s, int fold) {
      const std::vector<double> v = z(s);
      double sum = 0.0;
      for (std::size_t j = 0; j < v.size(); ++j)
        sum += static_cast<int>(j) == fold ? 0.0 : v[j] * v[j];
      return sum;
    };
    ev.test = [z](const core::Scenario& s, int fold) {
      const double v = z(s)[static_cast<std::size_t>(fold)];
      return v * v;
    };
    ev.gap = [z](const core::Scenario& s) {
      double sum = 0.0;
      const std::vector<double> v = z(s);
      for (double x : v) sum += std::abs(x);
      return sum / static_cast<double>(v.size());
    };
    ev.folds = static_cast<int>(quantities.size());
    ev.n_eff = static_cast<double>(quantities.size());
    ev.bic_threshold = kScalarBicThreshold;
  }
  r.effective_samples = ev.n_eff;
  r.gap_scene = ev.gap(scene);

  // Base calibration.
  const std::vector<FitParam> base_params{
      StiffnessParam(r.k_scene_N_per_m, 5.0, r.k_scene_N_per_m)};
  core::Scenario base = scene;
  if (!measured.series && scene.measured.SlidingDistance_m()) {
    const studies::TuneResult tuned = studies::TuneStiffness(scene);
    runs += tuned.iterations;
    SetStiffness(base, tuned.k_N_per_m);
    r.calibration = "stiffness tuned to the measured damage length (sliding distance " +
                    Fixed(tuned.target_sliding_m, 3) + " m), as the paper did";
  } else {
    const FitOutcome fit = FitParameters(scene, base_params, ev.full, options.fit_evaluations);
    base = fit.scenario;
    r.calibration = measured.series
                        ? "stiffness by least squares on the channels (noise-weighted chi2)"
                        : "stiffness by least squares on the scalars (no damage length)";
  }
  r.base = base;
  r.k_base_N_per_m = base.contact.law.stiffness_N_per_m;
  const double k_base = r.k_base_N_per_m;

  // The current model and its scores.
  core::Scenario current = base;
  double chi2_current = ev.full(current);
  int p_current = 1;
  double heldout_current = HeldOut(ev, current, {StiffnessParam(k_base, 3.0, k_base)}, {k_base},
                                   options.heldout_evaluations);
  double gap_current = ev.gap(current);
  r.gap_before = gap_current;

  for (int round = 1; round <= options.max_rounds; ++round) {
    std::vector<std::string> open;
    for (const EffectSpec& e : EffectLibrary()) {
      if (std::find(r.effects.begin(), r.effects.end(), e.name) == r.effects.end()) {
        open.push_back(e.name);
      }
    }
    if (open.empty()) break;
    auto evaluate = [&, round](const std::string& effect) {
      Candidate c;
      c.round = round;
      c.effect = effect;
      const double k_now = current.contact.law.stiffness_N_per_m;
      const std::vector<FitParam> params = CandidateParams(effect, k_now);
      const double k_scene_fraction = std::log(r.k_scene_N_per_m / (k_now / 3.0)) / std::log(9.0);
      const FitOutcome fit =
          FitParameters(current, params, ev.full, options.fit_evaluations,
                        CandidateStarts(params.size() - 1, k_scene_fraction), options.local_runs);
      c.evaluations = fit.evaluations;
      std::vector<std::string> with = r.effects;
      with.push_back(effect);
      c.parameters = ParametersOf(fit.scenario, with);
      c.free_parameters = p_current + static_cast<int>(params.size()) - 1;
      c.chi2 = fit.objective;
      const int dp = c.free_parameters - p_current;
      c.delta_aic = (c.chi2 - chi2_current) + 2.0 * dp;
      c.delta_bic = (c.chi2 - chi2_current) + dp * std::log(ev.n_eff);
      c.gap_after = ev.gap(fit.scenario);
      c.heldout_current = heldout_current;
      c.heldout = HeldOut(ev, current, params, fit.values, options.heldout_evaluations);
      const bool bic_ok = c.delta_bic < -ev.bic_threshold;
      const bool heldout_ok = c.heldout < heldout_current;
      const bool gap_ok = gap_current - c.gap_after >= kMinGapReduction * gap_current;
      c.justified = bic_ok && heldout_ok && gap_ok;
      c.verdict = c.justified ? "justified"
                  : !bic_ok
                      ? "dBIC " + Fixed(c.delta_bic, 1) + " above -" + Fixed(ev.bic_threshold, 0)
                  : !heldout_ok ? "held-out score does not improve"
                                : "gap shrinks by less than 5 %";
      return std::make_pair(c, fit.scenario);
    };
    std::vector<std::pair<Candidate, core::Scenario>> results;
    if (options.parallel) {
      std::vector<std::future<std::pair<Candidate, core::Scenario>>> futures;
      for (const std::string& e : open)
        futures.push_back(std::async(std::launch::async, evaluate, e));
      for (auto& f : futures) results.push_back(f.get());
    } else {
      for (const std::string& e : open) results.push_back(evaluate(e));
    }
    int best = -1;
    for (std::size_t i = 0; i < results.size(); ++i) {
      const Candidate& c = results[i].first;
      if (c.justified && (best < 0 || c.delta_bic < results[best].first.delta_bic)) {
        best = static_cast<int>(i);
      }
    }
    for (const auto& [c, s] : results) r.candidates.push_back(c);
    if (best < 0) break;
    const Candidate& w = results[best].first;
    current = results[best].second;
    r.effects.push_back(w.effect);
    chi2_current = w.chi2;
    p_current = w.free_parameters;
    heldout_current = w.heldout;
    gap_current = w.gap_after;
  }
  r.final_model = current;
  r.effect = r.effects.empty() ? "none" : r.effects.front();
  r.parameters = ParametersOf(current, r.effects);
  r.gap_after = gap_current;

  if (measured.series) {
    core::Trajectory scratch;
    r.base_grid = ModelChannels(base, r.data.grid, scratch);
    r.final_grid = ModelChannels(current, r.data.grid, scratch);
    r.gaps_before = ChannelGaps(r.data, r.base_grid);
    r.gaps_after = ChannelGaps(r.data, r.final_grid);
    r.windows_before = ResidualWindows(r.data, r.base_grid);
    r.windows_after = ResidualWindows(r.data, r.final_grid);
  } else {
    core::Trajectory scratch;
    const std::vector<double> before = ModelScalars(base, quantities, scratch);
    const std::vector<double> after = ModelScalars(current, quantities, scratch);
    for (std::size_t j = 0; j < quantities.size(); ++j) {
      r.scalars.push_back({quantities[j], before[j], after[j]});
    }
  }
  r.model_runs = runs.load();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return r;
}

}  // namespace sideswipe::diagnose
