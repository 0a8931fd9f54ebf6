// results.json of the case report (see case_report.h): SI units with the unit in every key, the
// same numbers the page shows. One of the few files that include nlohmann-json
// (docs/architecture.md).
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/trajectory_io.h"
#include "core/units.h"
#include "models/model_kind.h"
#include "report/case_report.h"

namespace sideswipe::report {
namespace {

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

}  // namespace

std::string CaseResultsJson(const CaseReportInput& input) {
  const studies::CaseStudy& c = *input.study;
  const studies::ReconstructResult& r = c.reconstruction;
  json j;
  j["case_id"] = c.scenario.id;
  j["title"] = c.scenario.title;
  j["case_file"] = input.case_file;
  j["version"] = input.version;
  j["command"] = input.command;

  json rec;
  rec["model"] = models::ModelName(r.options.solve.model);
  rec["samples"] = r.samples.size();
  rec["solved"] = r.solved;
  rec["seed"] = r.options.seed;
  rec["evaluations"] = r.evaluations;
  rec["damage_length_m"] = r.damage_length_m;
  rec["no_solution"] = c.no_solution;
  rec["closing_speed_mps"] = PercentilesJson(r.closing_speed_mps);
  rec["target_delta_v_mps"] = PercentilesJson(r.target_delta_v_mps);
  rec["peak_target_ax_mps2"] = PercentilesJson(r.peak_target_ax_mps2);
  json inputs = json::array();
  for (std::size_t i = 0; i < r.inputs.size(); ++i) {
    const core::UncertainRange& range = r.inputs[i].range;
    const double v = r.scene_values[i];
    inputs.push_back({{"path", r.inputs[i].path},
                      {"scene_value_si", Number(v)},
                      {"low_si", Number(range.Low(v))},
                      {"high_si", Number(range.High(v))},
                      {"written", range.written},
                      {"origin", range.origin}});
  }
  rec["inputs"] = inputs;
  json closing = json::array();
  for (const studies::ReconstructSample& s : r.samples) {
    closing.push_back(s.solved ? json(s.closing_speed_mps) : json(nullptr));
  }
  rec["sample_closing_speed_mps"] = closing;
  j["reconstruction"] = rec;

  json evidence = json::array();
  for (const studies::EvidenceCheck& e : c.evidence) {
    json item = {{"name", e.name},
                 {"unit", e.unit},
                 {"measured", e.measured},
                 {"matched", e.matched},
                 {"verdict", e.verdict}};
    if (e.model) {
      item["model"] = {{"p5", e.model->p5}, {"p50", e.model->p50}, {"p95", e.model->p95}};
    }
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
      item["summary"] = SummaryJson(a.summary);
    }
    answers.push_back(item);
  }
  j["models"] = answers;
  j["braking"] = {{"note", c.braking_note}};

  const CaseAnimation& an = input.animation;
  j["animation"] = {{"rendered", an.rendered},     {"error", an.error},
                    {"frames", an.frames},         {"fps", an.fps},
                    {"width_px", an.width_px},     {"height_px", an.height_px},
                    {"poster_t_s", an.poster_t_s}, {"mp4_bytes", an.mp4.size()}};
  j["resolved_scene"] = json::parse(core::ResolvedScenarioJson(c.scenario));
  return j.dump(2) + "\n";
}

}  // namespace sideswipe::report
