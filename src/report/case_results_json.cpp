// results.json of the case report (see case_report.h): SI units with the unit in every key, the
// same numbers the page shows. One of the few files that include nlohmann-json
// (docs/architecture.md).
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/trajectory_io.h"
#include "core/units.h"
#include "core/value_status.h"
#include "models/model_kind.h"
#include "report/case_report.h"

namespace sideswipe::report {
namespace {

using core::units::kDeg_rad;
using core::units::kKph_mps;
using nlohmann::json;

/// A number, or null when it is not finite (JSON has no NaN).
json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json PercentilesJson(const studies::Percentiles& p) {
  return {{"p5", Number(p.p5)}, {"p50", Number(p.p50)}, {"p95", Number(p.p95)}};
}

json SummaryJson(const core::Summary& s) {
  return {{"target_delta_v_mps", Number(s.target.delta_v_mps)},
          {"target_peak_ax_mps2", Number(s.target.peak_ax_mps2)},
          {"target_peak_ay_mps2", Number(s.target.peak_ay_mps2)},
          {"bullet_delta_v_mps", Number(s.bullet.delta_v_mps)},
          {"contact_duration_s", Number(s.contact.duration_s)},
          {"sliding_distance_m", Number(s.contact.sliding_distance_m)},
          {"damage_length_m", Number(s.contact.damage_length_m)},
          {"peak_normal_force_N", Number(s.contact.peak_normal_force_N)},
          {"time_to_common_velocity_s", Number(s.contact.time_to_common_velocity_s)}};
}

json OutputsJson(const std::optional<studies::SensitivityOutputs>& o) {
  if (!o) return nullptr;
  return {{"peak_target_ax_mps2", Number(o->peak_target_ax_mps2)},
          {"target_delta_v_mps", Number(o->target_delta_v_mps)},
          {"sliding_distance_m", Number(o->sliding_distance_m)},
          {"time_to_common_velocity_s", Number(o->time_to_common_velocity_s)}};
}

json CaseJson(const studies::SensitivityCase& c) {
  json j = {{"value", c.value_text},
            {"direct", OutputsJson(c.direct)},
            {"retuned", OutputsJson(c.retuned)},
            {"note", c.note}};
  if (c.retuned_k_N_per_m) j["retuned_k_N_per_m"] = Number(*c.retuned_k_N_per_m);
  return j;
}

json PosteriorJson(const studies::PosteriorResult& r) {
  json rec;
  rec["model"] = models::ModelName(r.options.solve.model);
  rec["method"] = studies::PosteriorMethodName(r.options.method);
  rec["samples"] = r.options.samples;
  rec["solved"] = r.solved;
  rec["seed"] = r.options.seed;
  rec["evaluations"] = r.evaluations;
  rec["effective_samples"] = Number(r.effective_samples);
  rec["log_evidence"] = Number(r.log_evidence);
  rec["log_evidence_se"] = Number(r.log_evidence_se);
  rec["prior_approach_speed_mps"] = {Number(r.prior_mps[0]), Number(r.prior_mps[1])};
  rec["prior_written"] = r.evidence.prior_written;
  rec["closing_speed_mps"] = PercentilesJson(r.closing_speed_mps);
  rec["bullet_speed_mps"] = PercentilesJson(r.bullet_speed_mps);
  rec["target_speed_mps"] = PercentilesJson(r.target_speed_mps);
  rec["failures"] = r.failures;
  rec["target_delta_v_mps"] = PercentilesJson(r.target_delta_v_mps);
  rec["peak_target_ax_mps2"] = PercentilesJson(r.peak_target_ax_mps2);
  json evidence = json::object();
  for (std::size_t i = 0; i < core::kEvidenceKinds; ++i) {
    const auto kind = static_cast<core::EvidenceKind>(i);
    if (const auto& item = r.evidence[kind]) {
      evidence[std::string(core::EvidenceName(kind))] = {{"value_si", Number(item->value)},
                                                         {"spread_si", Number(item->spread)},
                                                         {"written", item->written}};
    }
  }
  rec["evidence"] = evidence;
  json inputs = json::array();
  for (std::size_t i = 0; i < r.inputs.size(); ++i) {
    const core::UncertainRange& range = r.inputs[i].range;
    const double v = r.scene_values[i];
    inputs.push_back({{"path", r.inputs[i].path},
                      {"scene_value_si", Number(v)},
                      {"low_si", Number(range.Low(v))},
                      {"high_si", Number(range.High(v))},
                      {"normal", range.distribution == core::UncertainRange::Distribution::kNormal},
                      {"written", range.written},
                      {"origin", range.origin}});
  }
  rec["inputs"] = inputs;
  json closing = json::array(), weights = json::array();
  for (const studies::PosteriorSample& s : r.samples) {
    closing.push_back(s.run.solved ? json(s.run.closing_speed_mps) : json(nullptr));
    weights.push_back(s.weight);
  }
  rec["sample_closing_speed_mps"] = closing;
  rec["sample_weight"] = weights;
  return rec;
}

}  // namespace

std::string CaseResultsJson(const CaseReportInput& input) {
  const studies::CaseStudy& c = *input.study;
  const studies::PosteriorResult& r = c.reconstruction;
  json j;
  j["case_id"] = c.scenario.id;
  j["title"] = c.scenario.title;
  j["case_file"] = input.case_file;
  j["version"] = input.version;
  j["command"] = input.command;

  j["reconstruction"] = PosteriorJson(r);
  // The answer in the user's units (docs/case.md "results.json"): both cars' speeds and the
  // closing speed, the magnitude of the relative velocity at first contact, each as the weighted
  // median and 90 % interval; every sample's speeds, angle and weight; the drop count.
  auto kph = [](const studies::Percentiles& p) {
    return json{{"p05", Number(p.p5 / kKph_mps)},
                {"p50", Number(p.p50 / kKph_mps)},
                {"p95", Number(p.p95 / kKph_mps)}};
  };
  j["answer"] = {{"bullet_speed_kph", kph(r.bullet_speed_mps)},
                 {"target_speed_kph", kph(r.target_speed_mps)},
                 {"closing_speed_kph", kph(r.closing_speed_mps)}};
  json samples = json::array();
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const studies::PosteriorSample& s = r.samples[i];
    const bool ran = s.run.solved;
    samples.push_back(
        {{"draw", s.draw},
         {"bullet_speed_kph", ran ? Number(s.run.approach_speed_mps / kKph_mps) : json()},
         {"target_speed_kph", ran ? Number(s.run.target_speed_mps / kKph_mps) : json()},
         {"closing_speed_kph", ran ? Number(s.run.closing_speed_mps / kKph_mps) : json()},
         {"approach_angle_deg", ran ? Number(s.run.angle_rad / kDeg_rad) : json()},
         {"weight", s.weight},
         {"failed", s.failed}});
  }
  j["samples"] = samples;
  j["effective_sample_size"] = Number(r.effective_samples);
  j["failures"] = r.failures;
  j["first_failure"] = r.first_failure;
  j["reconstruction"]["no_solution"] = c.no_solution;
  j["reconstruction"]["few_samples"] = c.few_samples;
  // The prior's exclusion of a family of configurations (a slower or a faster striker), or "".
  j["prior_excludes"] = c.prior_excludes;
  j["reconstruction"]["prior_excludes"] = c.prior_excludes;
  j["reconstruction"]["draws"] = r.draws;
  if (r.options.method == studies::PosteriorMethod::kSpeedScan) {
    // The speed scan's resolution and its half-resolution check (docs/case.md "results.json").
    json scan = {{"base_step_kph", Number(r.scan_base_step_mps / kKph_mps)},
                 {"base_step_mps", Number(r.scan_base_step_mps)},
                 {"refine_sd", Number(studies::kScanRefineSd)},
                 {"speeds_per_draw", r.options.speeds_per_draw},
                 {"mean_points_per_draw", Number(r.mean_scan_points)}};
    const auto& h = r.half_resolution;
    if (h.ran) {
      scan["half_resolution"] = {{"base_step_kph", Number(h.base_step_mps / kKph_mps)},
                                 {"base_step_mps", Number(h.base_step_mps)},
                                 {"bullet_speed_mps", PercentilesJson(h.bullet_speed_mps)},
                                 {"closing_speed_mps", PercentilesJson(h.closing_speed_mps)},
                                 {"mean_points_per_draw", Number(h.mean_scan_points)},
                                 {"bullet_speed_kph", kph(h.bullet_speed_mps)},
                                 {"closing_speed_kph", kph(h.closing_speed_mps)},
                                 {"effective_sample_size", Number(h.effective_samples)}};
    } else {
      scan["half_resolution"] = nullptr;
    }
    j["reconstruction"]["scan"] = scan;
  }
  j["reconstruction"]["damage_length_m"] =
      Number(c.evidence[core::EvidenceKind::kDamageLength]->value);

  json evidence = json::array();
  for (const studies::EvidenceCheck& e : c.evidence_checks) {
    json item = {{"name", e.name},
                 {"unit", e.unit},
                 {"measured", Number(e.measured)},
                 {"spread", Number(e.spread)},
                 {"spread_kind", e.spread_kind},
                 {"use", e.use},
                 {"verdict", e.verdict}};
    if (e.model) item["model"] = PercentilesJson(*e.model);
    evidence.push_back(item);
  }
  j["evidence"] = evidence;

  if (c.median) {
    j["median_case"] = {{"sample", c.median_sample},
                        {"approach_speed_mps", c.median->scenario.impact.approach_speed_mps},
                        {"closing_speed_mps", c.median->scenario.impact.ClosingSpeed_mps()},
                        {"summary", SummaryJson(c.median->summary)}};
  } else {
    j["median_case"] = nullptr;
  }

  if (c.sensitivity) {
    const studies::SensitivityStudy& st = *c.sensitivity;
    json sens = {{"tuned_k_N_per_m", st.tuned_k_N_per_m},
                 {"baseline", OutputsJson(st.baseline)},
                 {"evaluations", st.evaluations}};
    json ins = json::array();
    for (const studies::SensitivityInput& in : st.inputs) {
      ins.push_back({{"name", in.name},
                     {"range", in.range_text},
                     {"low", CaseJson(in.low)},
                     {"high", CaseJson(in.high)}});
    }
    sens["inputs"] = ins;
    j["sensitivity"] = sens;
  } else {
    j["sensitivity"] = {{"note", c.sensitivity_note}};
  }

  json answers = json::array();
  for (const studies::ModelAnswer& a : c.models) {
    json item = {{"model", models::ModelName(a.model)}, {"ran", a.ran}, {"note", a.note}};
    if (a.ran) {
      item["approach_speed_mps"] = a.speed.approach_speed_mps;
      item["closing_speed_mps"] = a.speed.closing_speed_mps;
      item["speed_lo_mps"] = a.speed.speed_lo_mps;
      item["speed_hi_mps"] = a.speed.speed_hi_mps;
      // Where one step of the crushed extent jumps over the damage: the extent either side [m].
      if (a.speed.on_step()) {
        item["step_below_m"] = a.speed.step_below_m;
        item["step_above_m"] = a.speed.step_above_m;
      }
      item["summary"] = SummaryJson(a.summary);
    }
    answers.push_back(item);
  }
  j["models"] = answers;
  json hypotheses = json::array();
  for (const studies::BrakingAnswer& b : c.braking) {
    json item = {{"label", b.label},
                 {"driver", b.written},
                 {"solved", b.solved},
                 {"note", b.note},
                 {"probability", Number(b.probability)},
                 {"log10_bayes_factor", Number(b.log10_bayes_factor)}};
    if (b.solved) item["posterior"] = PosteriorJson(b.posterior);
    hypotheses.push_back(item);
  }
  j["braking"] = {{"note", c.braking_note},
                  {"vehicle", c.scenario.braking_question.vehicle},
                  {"favoured", c.favoured},
                  {"hypotheses", hypotheses}};

  const CaseAnimation& an = input.animation;
  j["animation"] = {{"rendered", an.rendered},     {"error", an.error},
                    {"frames", an.frames},         {"fps", an.fps},
                    {"width_px", an.width_px},     {"height_px", an.height_px},
                    {"poster_t_s", an.poster_t_s}, {"mp4_bytes", an.mp4.size()}};
  j["resolved_scene"] = json::parse(core::ResolvedScenarioJson(c.scenario));
  // Every value of the three input files as written, with its status: the report's input tables.
  json statuses = json::array();
  for (const std::string& file :
       {c.scenario.source_file, c.scenario.bullet.source_file, c.scenario.target.source_file}) {
    try {
      for (const core::ValueStatus& v : core::ReadValueStatuses(file)) {
        statuses.push_back({{"file", file},
                            {"key", v.key},
                            {"value", v.value},
                            {"status", v.status},
                            {"note", v.note}});
      }
    } catch (const std::exception& e) {
      statuses.push_back({{"file", file}, {"error", e.what()}});
    }
  }
  j["input_statuses"] = statuses;
  return j.dump(2) + "\n";
}

}  // namespace sideswipe::report
