// The reconstruction's samples CSV and Markdown: see reconstruction_tables.h.
#include "report/reconstruction_tables.h"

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

using core::Format;
using core::units::kG_mps2;
using core::units::kKph_mps;
using studies::DisplayOf;
using studies::MeasureName;
using studies::MeasureOf;
using studies::RangeText;
using studies::ReconstructOptions;
using studies::ReconstructResult;
using studies::ReconstructSample;

std::string ReconstructSamplesCsv(const ReconstructResult& r) {
  // Samples in full precision, so that a run can be re-made from its row.
  using Row = std::pair<std::size_t, const ReconstructSample*>;
  auto number = [](double ReconstructSample::*field) {
    return [field](const Row& row) { return core::CsvNumber(row.second->*field, "%.17g"); };
  };
  const core::CsvTable<Row> table({
      {"sample", [](const Row& row) { return std::to_string(row.first); }},
      {"solved", [](const Row& row) { return core::CsvBool(row.second->solved); }},
      {"k_N_per_m", number(&ReconstructSample::k_N_per_m)},
      {"angle_rad", number(&ReconstructSample::angle_rad)},
      {"mu_slide", number(&ReconstructSample::mu_slide)},
      {"mu_tire", number(&ReconstructSample::mu_tire)},
      {"bullet_mass_kg", number(&ReconstructSample::bullet_mass_kg)},
      {"target_mass_kg", number(&ReconstructSample::target_mass_kg)},
      {"bullet_yaw_inertia_kgm2", number(&ReconstructSample::bullet_yaw_inertia_kgm2)},
      {"target_yaw_inertia_kgm2", number(&ReconstructSample::target_yaw_inertia_kgm2)},
      {"contact_point_x_m", number(&ReconstructSample::contact_point_x_m)},
      {"patch_width_m", number(&ReconstructSample::patch_width_m)},
      {"approach_speed_mps", number(&ReconstructSample::approach_speed_mps)},
      {"closing_speed_mps", number(&ReconstructSample::closing_speed_mps)},
      {"target_delta_v_mps", number(&ReconstructSample::target_delta_v_mps)},
      {"peak_target_ax_mps2", number(&ReconstructSample::peak_target_ax_mps2)},
      {"evaluations", [](const Row& row) { return std::to_string(row.second->evaluations); }},
  });
  std::vector<Row> rows;
  for (std::size_t i = 0; i < r.samples.size(); ++i) rows.emplace_back(i, &r.samples[i]);
  return table.Text(rows);
}

std::string ReconstructMarkdown(const ReconstructResult& r) {
  const ReconstructOptions& o = r.options;
  std::string ranges;
  for (std::size_t i = 0; i < r.inputs.size(); ++i) {
    ranges += std::string(i ? ", " : "") + DisplayOf(r.inputs[i].path).name + " " +
              RangeText(r.inputs[i], r.scene_values[i]);
  }
  std::string md = "Evidence: damage length " + Format("%.2f m", r.damage_length_m) + " on " +
                   r.scene_id + " (model " + models::ModelName(o.solve.model) + ", matching its " +
                   MeasureName(MeasureOf(o.solve.model)) + "). " + std::to_string(o.samples) +
                   " samples, seed " + std::to_string(o.seed) + "; inputs uniform: " + ranges +
                   ". Solved " + std::to_string(r.solved) + " of " + std::to_string(o.samples) +
                   " (speed range " + Format("%.1f", o.solve.speed_min_mps / kKph_mps) + "-" +
                   Format("%.1f km/h", o.solve.speed_max_mps / kKph_mps) + ").\n\n";
  md += "| quantity | 5 % | 50 % | 95 % |\n|---|---|---|---|\n";
  md += Format("| closing speed km/h | %.2f", r.closing_speed_mps.p5 / kKph_mps) +
        Format(" | %.2f", r.closing_speed_mps.p50 / kKph_mps) +
        Format(" | %.2f |\n", r.closing_speed_mps.p95 / kKph_mps);
  md += Format("| target delta-V km/h | %.2f", r.target_delta_v_mps.p5 / kKph_mps) +
        Format(" | %.2f", r.target_delta_v_mps.p50 / kKph_mps) +
        Format(" | %.2f |\n", r.target_delta_v_mps.p95 / kKph_mps);
  md += Format("| target peak a_x g | %.3f", r.peak_target_ax_mps2.p5 / kG_mps2) +
        Format(" | %.3f", r.peak_target_ax_mps2.p50 / kG_mps2) +
        Format(" | %.3f |\n\n", r.peak_target_ax_mps2.p95 / kG_mps2);
  return md;
}
}  // namespace sideswipe::report
