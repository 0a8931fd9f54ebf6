// Per-model tuning (see model_tuning.h).
#include "studies/model_tuning.h"

#include <cstdio>

#include "core/errors.h"
#include "models/model_run.h"
#include "studies/damage_match.h"
#include "studies/stiffness_tuning.h"

namespace sideswipe::studies {
namespace {

/// Width to which a step of the crushed extent is located in the Kv scale [-].
constexpr double kKvScaleResolution = 1e-4;

std::string Format(const char* format, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

core::Scenario ScaledKv(core::Scenario s, double scale) {
  s.smac.bullet_kv_N_per_m2 *= scale;
  s.smac.target_kv_N_per_m2 *= scale;
  return s;
}

ModelTuneResult TuneKvScale(const core::Scenario& scenario, const ModelTuneOptions& options,
                            core::Trajectory& scratch) {
  if (!(options.kv_scale_min > 0.0) || !(options.kv_scale_max > options.kv_scale_min)) {
    throw core::InputError("--kv-scale-min/--kv-scale-max",
                           Format("%g/%g", options.kv_scale_min, options.kv_scale_max),
                           "0 < min < max");
  }
  models::RequireCanRun(scenario, options.model);
  ModelTuneResult out;
  out.model = options.model;
  out.target_m = MeasuredDamage_m(scenario, options.model);
  SimulateDamage_m(scenario, options.model, scratch);
  out.half_ray_width_m = HalfRayWidth_m(scratch, scenario);
  StaircaseProblem p;
  int runs = 1;
  p.measure_m = [&](double scale) {
    const double measure_m = SimulateDamage_m(ScaledKv(scenario, scale), options.model, scratch);
    if (options.on_run) options.on_run(++runs);
    return measure_m;
  };
  p.target_m = out.target_m;
  p.increasing = false;  // stiffer crush: less crushed, a shorter extent
  p.x_min = options.kv_scale_min;
  p.x_max = options.kv_scale_max;
  p.x_guess = 1.0;
  p.x_resolution = kKvScaleResolution;
  p.half_window_m = out.half_ray_width_m;
  p.first_step_fraction = 0.3;
  p.max_evaluations = options.max_evaluations;
  const StaircaseResult r = SolveStaircase(p);
  out.iterations = r.evaluations + 1;
  out.status = r.status;
  const std::string what = scenario.id + " (" + scenario.source_file + "): ";
  if (!r.solved()) {
    std::string why = StaircaseStatusName(r.status);
    if (r.status == StaircaseResult::Status::kJumpsOver) {
      why += Format(": at Kv scale %.4f the crushed extent steps from %.3f", r.x, r.below_m) +
             Format(" to %.3f m", r.above_m);
    } else {
      why += Format(" (Kv scale %.4f gives %.3f m)", r.x, r.measure_m);
    }
    throw core::ModelError(
        what + "no Kv scale in " + Format("%g - %g", options.kv_scale_min, options.kv_scale_max) +
        " reproduces the damage length " + Format("%.3f m", out.target_m) +
        " within half a ray's width " + Format("(%.3f m): ", out.half_ray_width_m) + why);
  }
  out.value = r.x;
  out.value_lo = r.x_lo;
  out.value_hi = r.x_hi;
  out.measure_m = SimulateDamage_m(ScaledKv(scenario, r.x), options.model, scratch);
  ++out.iterations;
  out.bullet_kv_N_per_m2 = scenario.smac.bullet_kv_N_per_m2 * r.x;
  out.target_kv_N_per_m2 = scenario.smac.target_kv_N_per_m2 * r.x;
  return out;
}

}  // namespace

std::string TunedParameterName(models::ModelKind model) {
  return model == models::ModelKind::kSmac ? "kv_scale" : "k_lbf_per_in";
}

ModelTuneResult TuneModel(const core::Scenario& scenario, const ModelTuneOptions& options,
                          core::Trajectory& scratch) {
  if (options.model == models::ModelKind::kSmac) return TuneKvScale(scenario, options, scratch);
  TuneOptions tune;
  tune.model = options.model;
  tune.k_min_N_per_m = options.k_min_N_per_m;
  tune.k_max_N_per_m = options.k_max_N_per_m;
  tune.max_evaluations = options.max_evaluations;
  tune.on_run = options.on_run;
  const TuneResult r = TuneStiffness(scenario, tune, scratch);
  ModelTuneResult out;
  out.model = options.model;
  out.value = out.value_lo = out.value_hi = r.k_N_per_m;
  out.measure_m = r.sliding_distance_m;
  out.target_m = r.target_sliding_m;
  out.iterations = r.iterations;
  return out;
}

core::Scenario WithTuned(const core::Scenario& scenario, const ModelTuneResult& tuned) {
  if (tuned.model == models::ModelKind::kSmac) return ScaledKv(scenario, tuned.value);
  core::Scenario s = scenario;
  s.contact.law.stiffness_N_per_m = tuned.value;
  return s;
}

}  // namespace sideswipe::studies
