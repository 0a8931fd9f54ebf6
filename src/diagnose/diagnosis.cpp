// The discrepancy workflow: see diagnosis.h.
#include "diagnose/diagnosis.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>

#include "core/errors.h"
#include "core/quoted_string.h"
#include "core/text_format.h"
#include "diagnose/effect_fit.h"
#include "diagnose/effect_library.h"
#include "models/model_run.h"
#include "studies/stiffness_tuning.h"

namespace sideswipe::diagnose {
namespace {

/// How a case scores a model: the full chi2, and folds of a held-out split (train, test).
struct Evaluator {
  std::function<double(const core::Scenario&)> full;
  std::function<double(const core::Scenario&, int)> train;
  std::function<double(const core::Scenario&, int)> test;
  std::function<double(const core::Scenario&)> gap;
  std::function<std::vector<double>(const core::Scenario&)> z;  ///< Scalars: the z-scores.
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
                        if (effect == "body_roll") {
                          const core::RideTuning& ride = s.suspension.ride[1];
                          values = {ride.frequency_hz, ride.damping_ratio};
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
    if (e == "body_roll") {
      out.push_back({"fr_hz", s.suspension.ride[1].frequency_hz});
      out.push_back({"zeta_r", s.suspension.ride[1].damping_ratio});
    }
  }
  return out;
}

/// The prepared time series of a case: offsets need the model's pre-contact values (the
/// approach speed on forward speeds).
SeriesData PrepareCase(const core::MeasuredSeries& series, const core::Scenario& scene,
                       models::ModelKind kind) {
  SeriesData raw = PrepareSeries(series, scene.solver.filter_hz, nullptr);
  raw.grid.model = kind;
  core::Trajectory scratch;
  const ChannelGrid pre = ModelChannels(scene, raw.grid, scratch);
  SeriesData data = PrepareSeries(series, scene.solver.filter_hz, &pre);
  data.grid.model = kind;
  return data;
}

/// Whether `kind` can run `scene` with `effect` switched on (models::RequireCanRun).
bool ModelCanApply(const core::Scenario& scene, const EffectSpec& effect, models::ModelKind kind) {
  core::Scenario s = scene;
  std::vector<double> mid;
  for (const EffectParam& p : effect.params)
    mid.push_back(p.log_scale ? std::sqrt(p.lo * p.hi) : 0.5 * (p.lo + p.hi));
  ApplyEffect(s, effect.name, mid);
  try {
    models::RequireCanRun(s, kind);
  } catch (const core::InputError&) {
    return false;
  }
  return true;
}

/// Whether `kind` can apply generic terms at every place.
bool ModelCanApplyTerms(const core::Scenario& scene, models::ModelKind kind) {
  core::Scenario s = scene;
  for (int p = 0; p < core::kTermPlaceCount; ++p) {
    s.effects.terms.push_back({static_cast<core::TermPlace>(p), 11, 1e-6});
  }
  try {
    models::RequireCanRun(s, kind);
  } catch (const core::InputError&) {
    return false;
  }
  return true;
}

/// `v` with `digits` decimals.
std::string Fixed(double v, int digits) { return core::Format("%.*f", digits, v); }

}  // namespace

DiagnosisResult Diagnose(const MeasuredCase& measured, const DiagnoseOptions& options,
                         const std::vector<MeasuredCase>& carry_over) {
  const auto t_start = std::chrono::steady_clock::now();
  DiagnosisResult r;
  std::atomic<int> runs{0};
  r.case_id = measured.scenario.id;
  r.model_kind = models::ModelName(options.model);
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
    r.data = PrepareCase(*measured.series, scene, options.model);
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
    auto z = [q, &runs, kind = options.model](const core::Scenario& s) {
      thread_local core::Trajectory scratch;
      ++runs;
      const std::vector<double> m = ModelScalars(s, *q, scratch, kind);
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
    ev.z = z;
    ev.folds = static_cast<int>(quantities.size());
    ev.n_eff = static_cast<double>(quantities.size());
    ev.bic_threshold = kScalarBicThreshold;
  }
  r.effective_samples = ev.n_eff;
  r.gap_scene = ev.gap(scene);

  const auto stage = [&](const std::string& name) {
    if (options.progress) options.progress(name, runs.load());
  };
  // Base calibration.
  stage("calibrating the base model");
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
      if (std::find(r.effects.begin(), r.effects.end(), e.name) == r.effects.end() &&
          ModelCanApply(current, e, options.model)) {
        open.push_back(e.name);
      }
    }
    if (open.empty()) break;
    stage("library round " + std::to_string(round) + ": " + std::to_string(open.size()) +
          " effects fitted");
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
  r.library_effects = r.effects;
  r.gap_library = gap_current;

  // The verdict after the library, discovery when it is unexplained, the verdict again.
  core::Trajectory verdict_scratch;
  if (measured.series) {
    r.null_model = CalibrateNull(r.data, scene.solver.filter_hz);
    r.adequacy_library = JudgeSeries(r.data, ModelChannels(current, r.data.grid, verdict_scratch),
                                     p_current, r.null_model);
  } else {
    r.adequacy_library = JudgeScalars(ev.z(current), p_current);
  }
  // Stand-ins: an effect fitted at a bound of its range or beyond its typical range stands for
  // something the library does not hold; when every named effect is one, the library has not
  // explained the case, whatever its chi2 says.
  const NamedValues library_values = ParametersOf(current, r.effects);
  bool all_stand_ins = !r.effects.empty();
  std::string stand_ins;
  for (const std::string& e : r.effects) {
    std::vector<double> v;
    for (const EffectParam& p : FindEffect(e).params) {
      for (const auto& [name, value] : library_values) {
        if (name == p.name) v.push_back(value);
      }
    }
    r.library_stand_ins.push_back(StandInReason(e, v));
    if (r.library_stand_ins.back().empty()) {
      all_stand_ins = false;
    } else {
      stand_ins += (stand_ins.empty() ? "" : "; ") + e + " " + r.library_stand_ins.back();
      r.warnings.push_back(e + " is a " + r.library_stand_ins.back());
    }
  }
  if (all_stand_ins && r.adequacy_library.explained) {
    r.adequacy_library.explained = false;
    r.adequacy_library.verdict = "unexplained";
    r.adequacy_library.reason =
        "only stand-ins explain it (" + stand_ins + "); with them: " + r.adequacy_library.reason;
  }
  r.library_verdict = r.adequacy_library.verdict;
  r.chi2_per_sample_library = r.adequacy_library.chi2_per_sample;
  r.adequacy = r.adequacy_library;
  if (!r.adequacy_library.explained && options.discover) {
    if (!measured.series) {
      r.warnings.push_back(
          "discovery needs a time series: the scalars cannot tell where a missing force acts");
    } else if (!ModelCanApplyTerms(current, options.model)) {
      r.warnings.push_back("the " + models::ModelName(options.model) +
                           " model cannot apply generic terms: no discovery");
    } else {
      const SeriesData* data = &r.data;
      DiscoveryCase first{data,
                          [data, &runs](const core::Scenario& s) {
                            thread_local core::Trajectory scratch;
                            ++runs;
                            return ModelChannels(s, data->grid, scratch);
                          },
                          current};
      std::vector<SeriesData> second_data;
      second_data.reserve(carry_over.size());
      std::vector<DiscoveryCase> second;
      for (const MeasuredCase& c : carry_over) {
        if (!c.series) {
          throw core::InputError(c.scenario.source_file, "no time series",
                                 "a carry-over case with its CSV (SCENE:CSV)");
        }
        second_data.push_back(PrepareCase(*c.series, c.scenario, options.model));
        const SeriesData* d2 = &second_data.back();
        core::Scenario scene2 = c.scenario;
        scene2.effects = current.effects;
        second.push_back({d2,
                          [d2, &runs](const core::Scenario& s) {
                            thread_local core::Trajectory scratch;
                            ++runs;
                            return ModelChannels(s, d2->grid, scratch);
                          },
                          scene2});
      }
      stage("discovery of missing terms");
      DiscoveryOptions dopt = options.discovery;
      dopt.parallel = options.parallel;
      dopt.bic_threshold = kSeriesBicThreshold;
      dopt.min_gap_reduction = kMinGapReduction;
      // From the library's final model, and, when the library added effects that still leave
      // the data unexplained, also from the calibrated base (those effects may be the least-bad
      // stand-ins for what is missing); the accepted result of lower BIC wins.
      const DiscoveryReference ref{chi2_current, p_current, heldout_current, gap_current};
      auto run_from = [&](const core::Scenario& start, int p_start, bool parallel) {
        DiscoveryOptions o = dopt;
        o.parallel = parallel;
        return Discover(first, start, p_start, ref,
                        StiffnessParam(start.contact.law.stiffness_N_per_m, 3.0,
                                       start.contact.law.stiffness_N_per_m),
                        second, o);
      };
      if (r.effects.empty()) {
        r.discovery = run_from(current, p_current, options.parallel);
      } else {
        auto from_base = std::async(std::launch::async, [&] { return run_from(base, 1, false); });
        DiscoveryResult from_library = run_from(current, p_current, !options.parallel);
        DiscoveryResult b = from_base.get();
        const double ln_n = std::log(std::max(ev.n_eff, 2.0));
        auto bic = [&](const DiscoveryResult& d) { return d.chi2 + d.free_parameters * ln_n; };
        const bool take_base = b.accepted && (!from_library.accepted || bic(b) < bic(from_library));
        r.discovery = take_base ? b : from_library;
        r.discovery.model_runs = b.model_runs + from_library.model_runs;
        if (take_base) {
          r.discovery.reason += "; started from the calibrated base (without the library's " +
                                std::string("effects, which it replaces)");
        }
      }
      if (r.discovery.accepted && !r.discovery.model.effects.AnyLibraryOn()) r.effects.clear();
      if (r.discovery.accepted) {
        current = r.discovery.model;
        r.discovered = r.discovery.discovered;
        p_current = r.discovery.free_parameters;
        gap_current = r.discovery.gap;
        r.adequacy = JudgeSeries(r.data, ModelChannels(current, r.data.grid, verdict_scratch),
                                 p_current, r.null_model);
      }
      if (r.discovery.carry_over.rfind("not checked", 0) == 0 && r.discovery.accepted) {
        r.warnings.push_back("discovered terms accepted without the carry-over check (" +
                             r.discovery.carry_over + ")");
      }
    }
  }
  r.effect = r.effects.empty() ? "none" : r.effects.front();
  r.verdict = r.adequacy.verdict;
  r.chi2_per_sample = r.adequacy.chi2_per_sample;
  r.final_model = current;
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
    const std::vector<double> before = ModelScalars(base, quantities, scratch, options.model);
    const std::vector<double> after = ModelScalars(current, quantities, scratch, options.model);
    for (std::size_t j = 0; j < quantities.size(); ++j) {
      r.scalars.push_back({quantities[j], before[j], after[j]});
    }
  }
  r.model_runs = runs.load();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return r;
}

Adequacy JudgeModel(const SeriesData& data, const core::Scenario& model, int fitted_parameters,
                    models::ModelKind kind) {
  ModelChannelOptions grid = data.grid;
  grid.model = kind;
  core::Trajectory scratch;
  return JudgeSeries(data, ModelChannels(model, grid, scratch), fitted_parameters,
                     CalibrateNull(data, model.solver.filter_hz));
}

std::string FinalSceneToml(const DiagnosisResult& r) {
  const core::Scenario& m = r.final_model;
  std::ifstream in(m.source_file);
  if (!in) throw core::InputError(m.source_file, "unreadable", "the case's scene file");
  std::ostringstream out;
  out.precision(10);
  out << "# The final model of `sideswipe diagnose` (" << r.case_id << ", model " << r.model_kind
      << "): the scene " << core::CommentText(m.source_file)
      << "\n# with the fitted stiffness and the named effects "
      << "and discovered terms under [effects]. Verdict: " << core::CommentText(r.verdict) << ".\n";
  std::string section, line;
  while (std::getline(in, line)) {
    const std::size_t a = line.find_first_not_of(" \t");
    const std::string trimmed = a == std::string::npos ? "" : line.substr(a);
    if (!trimmed.empty() && trimmed[0] == '[') {
      section = trimmed.substr(1, trimmed.find(']') - 1);
      if (section == "effects") continue;
      out << line << "\n";
      if (section == "contact") {
        out << "stiffness_N_per_m = " << m.contact.law.stiffness_N_per_m
            << "  # fitted by the diagnosis\n";
      }
      continue;
    }
    if (section == "effects") continue;
    if (section == "contact" && trimmed.rfind("stiffness_", 0) == 0) continue;
    if ((section == "bullet" || section == "target") && trimmed.rfind("vehicle", 0) == 0) {
      // The vehicle file the loader resolved, absolute, as an escaped TOML string.
      const core::VehicleParams& car = section == "bullet" ? m.bullet : m.target;
      const std::filesystem::path v = car.source_file;
      out << "vehicle = "
          << core::QuotedString(
                 (v.is_absolute() ? v : std::filesystem::absolute(v)).lexically_normal().string())
          << "\n";
      continue;
    }
    out << line << "\n";
  }
  const core::EffectsParams& fx = m.effects;
  out << "\n[effects]\n";
  if (fx.RollingOn()) out << "rolling_resistance_c_rr = " << fx.rolling_resistance_c_rr << "\n";
  if (fx.DampingOn()) out << "contact_damping_N_s_per_m = " << fx.contact_damping_N_s_per_m << "\n";
  if (fx.ProgressiveOn()) {
    out << "progressive_stiffness_N_per_m2 = " << fx.progressive_k2_N_per_m2 << "\n";
  }
  if (fx.HysteresisOn()) out << "ku_over_k = " << fx.hysteresis_ku_over_k << "\n";
  if (fx.SprungOn()) {
    out << "sprung_frequency_hz = " << fx.sprung_frequency_hz
        << "\nsprung_damping_ratio = " << fx.sprung_damping_ratio << "\n";
  }
  if (fx.BodyRollOn()) {
    out << "body_roll = true  # ride_frequency_hz = " << m.suspension.ride[1].frequency_hz
        << ", damping_ratio = " << m.suspension.ride[1].damping_ratio << " in [suspension]\n";
  }
  if (fx.BrakedTargetOn()) out << "braked_target_mu = " << fx.braked_target_mu << "\n";
  if (fx.CorneringOn()) {
    out << "cornering_coefficient_per_rad = " << fx.cornering_coefficient_per_rad << "\n";
  }
  if (fx.FrictionSpeedOn()) {
    out << "friction_speed_slope_s_per_m = " << fx.friction_speed_slope_s_per_m << "\n";
  }
  for (int p = 0; p < core::kTermPlaceCount; ++p) {
    const auto place = static_cast<core::TermPlace>(p);
    const std::string text = core::FormatTerms(fx.terms, place);
    if (text.empty()) continue;
    out << "# coefficients in SI:";
    for (const core::GenericTerm& t : fx.terms) {
      if (t.place == place) {
        out << " " << core::TermFeatures()[static_cast<std::size_t>(t.feature)].name << " ["
            << core::CoefficientUnit(place, t.feature) << "]";
      }
    }
    out << "\n" << core::PlaceKey(place) << " = " << core::QuotedString(text) << "\n";
  }
  return out.str();
}

}  // namespace sideswipe::diagnose
