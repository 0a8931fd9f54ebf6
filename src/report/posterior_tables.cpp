// The posterior's samples CSV and Markdown: see posterior_tables.h.
#include "report/posterior_tables.h"

#include <cstddef>
#include <utility>
#include <vector>

#include "core/csv_table.h"
#include "core/text_format.h"
#include "core/units.h"
#include "models/model_kind.h"
#include "studies/damage_match.h"
#include "studies/uncertain_inputs.h"

namespace sideswipe::report {

using core::EvidenceItem;
using core::EvidenceKind;
using core::EvidenceSpread;
using core::units::kG_mps2;
using core::units::kKph_mps;
using studies::DisplayOf;
using studies::MeasureName;
using studies::MeasureOf;
using studies::PosteriorMethodName;
using studies::PosteriorOptions;
using studies::PosteriorResult;
using studies::PosteriorSample;
using studies::RangeText;
using studies::ReconstructSample;

namespace {

std::string ItemText(EvidenceKind kind, const EvidenceItem& item) {
  const std::string spread = item.form == EvidenceSpread::kExact ? "exact"
                             : item.form == EvidenceSpread::kStandardDeviation
                                 ? "normal likelihood"
                                 : "uniform likelihood";
  (void)kind;
  return item.written + " (" + spread + ")";
}

}  // namespace

std::string PosteriorSamplesCsv(const PosteriorResult& r) {
  using Row = std::pair<std::size_t, const PosteriorSample*>;
  auto run = [](double ReconstructSample::*field) {
    return [field](const Row& row) { return core::CsvNumber(row.second->run.*field, "%.17g"); };
  };
  auto own = [](double PosteriorSample::*field) {
    return [field](const Row& row) { return core::CsvNumber(row.second->*field, "%.17g"); };
  };
  const core::CsvTable<Row> table({
      {"sample", [](const Row& row) { return std::to_string(row.first); }},
      {"weighted", [](const Row& row) { return core::CsvBool(row.second->run.solved); }},
      {"weight", own(&PosteriorSample::weight)},
      {"k_N_per_m", run(&ReconstructSample::k_N_per_m)},
      {"angle_rad", run(&ReconstructSample::angle_rad)},
      {"mu_slide", run(&ReconstructSample::mu_slide)},
      {"mu_tire", run(&ReconstructSample::mu_tire)},
      {"bullet_mass_kg", run(&ReconstructSample::bullet_mass_kg)},
      {"target_mass_kg", run(&ReconstructSample::target_mass_kg)},
      {"bullet_yaw_inertia_kgm2", run(&ReconstructSample::bullet_yaw_inertia_kgm2)},
      {"target_yaw_inertia_kgm2", run(&ReconstructSample::target_yaw_inertia_kgm2)},
      {"contact_point_x_m", run(&ReconstructSample::contact_point_x_m)},
      {"patch_width_m", run(&ReconstructSample::patch_width_m)},
      {"damage_noise_m", own(&PosteriorSample::damage_noise_m)},
      {"damage_m", own(&PosteriorSample::damage_m)},
      {"ddamage_dv_s", own(&PosteriorSample::ddamage_dv_s)},
      {"approach_speed_mps", run(&ReconstructSample::approach_speed_mps)},
      {"closing_speed_mps", run(&ReconstructSample::closing_speed_mps)},
      {"target_delta_v_mps", run(&ReconstructSample::target_delta_v_mps)},
      {"peak_target_ax_mps2", run(&ReconstructSample::peak_target_ax_mps2)},
      {"evaluations", [](const Row& row) { return std::to_string(row.second->run.evaluations); }},
  });
  std::vector<Row> rows;
  for (std::size_t i = 0; i < r.samples.size(); ++i) rows.emplace_back(i, &r.samples[i]);
  return table.Text(rows);
}

std::string PosteriorMarkdown(const PosteriorResult& r) {
  const PosteriorOptions& o = r.options;
  std::string evidence;
  for (std::size_t i = 0; i < core::kEvidenceKinds; ++i) {
    const auto kind = static_cast<EvidenceKind>(i);
    if (!r.evidence[kind]) continue;
    evidence += std::string(evidence.empty() ? "" : "; ") + ItemText(kind, *r.evidence[kind]);
  }
  std::string inputs;
  for (std::size_t i = 0; i < r.inputs.size(); ++i) {
    const bool normal =
        r.inputs[i].range.distribution == core::UncertainRange::Distribution::kNormal;
    inputs += std::string(i ? ", " : "") + DisplayOf(r.inputs[i].path).name + " " +
              RangeText(r.inputs[i], r.scene_values[i]) + (normal ? " (truncated normal)" : "");
  }
  std::string md =
      "Posterior on " + r.scene_id + " (model " + models::ModelName(o.solve.model) + ", method " +
      PosteriorMethodName(o.method) + ", matching its " + MeasureName(MeasureOf(o.solve.model)) +
      "). Prior: approach speed uniform in " +
      core::Format("%.1f-%.1f km/h", r.prior_mps[0] / kKph_mps, r.prior_mps[1] / kKph_mps) +
      (r.evidence.approach_speed_prior_mps ? " (" + r.evidence.prior_written + ")"
                                           : " (the speed range)") +
      "; inputs: " + inputs + ". Evidence: " + evidence + ". " + std::to_string(o.samples) +
      " samples, seed " + std::to_string(o.seed) + "; " + std::to_string(r.solved) +
      " with a positive weight, effective sample size " +
      core::Format("%.1f", r.effective_samples) + ".\n\n";
  md += "| quantity (weighted) | 5 % | 50 % | 95 % |\n|---|---|---|---|\n";
  md += core::Format("| closing speed km/h | %.2f | %.2f | %.2f |\n",
                     r.closing_speed_mps.p5 / kKph_mps, r.closing_speed_mps.p50 / kKph_mps,
                     r.closing_speed_mps.p95 / kKph_mps);
  md += core::Format("| target delta-V km/h | %.2f | %.2f | %.2f |\n",
                     r.target_delta_v_mps.p5 / kKph_mps, r.target_delta_v_mps.p50 / kKph_mps,
                     r.target_delta_v_mps.p95 / kKph_mps);
  md += core::Format("| target peak a_x g | %.3f | %.3f | %.3f |\n\n",
                     r.peak_target_ax_mps2.p5 / kG_mps2, r.peak_target_ax_mps2.p50 / kG_mps2,
                     r.peak_target_ax_mps2.p95 / kG_mps2);
  return md;
}
}  // namespace sideswipe::report
