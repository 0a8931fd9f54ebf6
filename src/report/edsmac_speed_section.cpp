// EDSMAC-speed report section (see edsmac_speed_section.h).
#include "report/edsmac_speed_section.h"

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {
namespace {

using core::CsvNumber;
using core::Format;

using core::units::kDeg_rad;
using core::units::kG_mps2;
using core::units::kKph_mps;
using core::units::kLbfPerIn_N_per_m;

/// "8.07 (8.07 - 8.31)" for a bracket, "8.07" for a root, "6.60 (step 0.464 -> 0.558 m)" where
/// one step of the crushed extent jumps over the damage, the note when unsolved.
std::string SpeedCell(const studies::SpeedSolution& s) {
  if (!s.solved) return "none: " + s.note;
  std::string cell = Format("%.2f", s.approach_speed_mps / kKph_mps);
  if (s.on_step()) {
    return cell + Format(" (step %.3f -> ", s.step_below_m) + Format("%.3f m)", s.step_above_m);
  }
  if (s.bracketed()) {
    cell +=
        Format(" (%.2f - ", s.speed_lo_mps / kKph_mps) + Format("%.2f)", s.speed_hi_mps / kKph_mps);
  }
  return cell;
}

}  // namespace

std::string EdsmacSpeedCsv(const studies::EdsmacSpeedStudy& study) {
  using Row = studies::EdsmacSpeedRow;
  const double angle_deg = study.angle_rad / kDeg_rad;
  // A failed row keeps its id, angle and error; every other cell is empty.
  auto ok = [](std::string (*cell)(const Row&)) {
    return [cell](const Row& r) { return r.error.empty() ? cell(r) : std::string(); };
  };
  auto smac = [](std::string (*cell)(const Row&)) {
    return
        [cell](const Row& r) { return r.error.empty() && r.smac.solved ? cell(r) : std::string(); };
  };
  const core::CsvTable<Row> table({
      {"id", [](const Row& r) { return r.id; }},
      {"angle_deg", [angle_deg](const Row&) { return CsvNumber(angle_deg); }},
      {"test_speed_kph", ok([](const Row& r) { return CsvNumber(r.test_speed_mps / kKph_mps); })},
      {"spring_speed_kph", ok([](const Row& r) {
         return r.spring.solved ? CsvNumber(r.spring.approach_speed_mps / kKph_mps) : std::string();
       })},
      {"spring_k_lbf_per_in",
       ok([](const Row& r) { return CsvNumber(r.spring_k_N_per_m / kLbfPerIn_N_per_m); })},
      {"smac_speed_kph",
       smac([](const Row& r) { return CsvNumber(r.smac.approach_speed_mps / kKph_mps); })},
      {"smac_speed_lo_kph",
       smac([](const Row& r) { return CsvNumber(r.smac.speed_lo_mps / kKph_mps); })},
      {"smac_speed_hi_kph",
       smac([](const Row& r) { return CsvNumber(r.smac.speed_hi_mps / kKph_mps); })},
      {"smac_bracketed", smac([](const Row& r) { return core::CsvBool(r.smac.bracketed()); })},
      {"smac_step_below_m", smac([](const Row& r) {
         return r.smac.on_step() ? CsvNumber(r.smac.step_below_m) : std::string();
       })},
      {"smac_step_above_m", smac([](const Row& r) {
         return r.smac.on_step() ? CsvNumber(r.smac.step_above_m) : std::string();
       })},
      {"smac_over_test",
       smac([](const Row& r) { return CsvNumber(r.smac.approach_speed_mps / r.test_speed_mps); })},
      {"damage_length_m", ok([](const Row& r) { return CsvNumber(r.measured_damage_m); })},
      {"smac_half_ray_width_m",
       ok([](const Row& r) { return CsvNumber(r.smac_half_ray_width_m); })},
      {"smac_peak_ax_g", ok([](const Row& r) { return CsvNumber(r.smac_peak_ax_mps2 / kG_mps2); })},
      {"test_peak_ax_g", ok([](const Row& r) { return CsvNumber(r.measured_peak_ax_g); })},
      {"error",
       [](const Row& r) { return r.error.empty() ? std::string() : core::CsvQuoted(r.error); }},
  });
  return table.Text(study.rows);
}

void AppendEdsmacSpeedSection(const ReportInput& input, std::string& markdown) {
  markdown += "## EDSMAC run iteratively: the speed that reproduces the damage\n\n";
  const std::optional<studies::PaperReproduction>& reproduction = input.studies().reproduction;
  if (!reproduction || !reproduction->edsmac_speed) {
    markdown += "(The EDSMAC-speed study was not run.)\n\n";
    return;
  }
  const studies::EdsmacSpeedStudy& study = *reproduction->edsmac_speed;
  markdown += Format(
      "The paper remarks that EDSMAC, run iteratively to find the speed that matches the "
      "observed damage length, would substantially overestimate the speed. Tested here: at "
      "%.0f deg, the approach speed at which `--model smac` at the scene's generic crush "
      "stiffnesses reproduces the measured damage length with its own crushed extent, against "
      "the test's speed and the speed at which the spring model at the scene's stiffness "
      "reproduces the sliding distance (within 1 mm). The crushed extent moves by one ray's "
      "width (2 deg rays) at a time, so where no 1 mm root exists the smac speed is the bracket "
      "of speeds giving the measured length within half a ray's width (in brackets; the value "
      "shown lies inside it); where one step of the extent jumps over the measured length, the "
      "speed of that step, interpolated within it (the extent below and above it in brackets). "
      "Peak a_x: the target's filtered peak at the smac speed.\n\n",
      study.angle_rad / kDeg_rad);
  markdown +=
      "| test | damage m | test km/h | spring km/h | smac km/h | smac / test | smac peak a_x g | "
      "test peak a_x g |\n|---|---|---|---|---|---|---|---|\n";
  for (const studies::EdsmacSpeedRow& r : study.rows) {
    if (!r.error.empty()) {
      markdown += "| " + r.id + " | failed: " + r.error + " | | | | | | |\n";
      continue;
    }
    markdown += Format("| %s | %.2f", r.id.c_str(), r.measured_damage_m) +
                Format(" | %.2f", r.test_speed_mps / kKph_mps) + " | " + SpeedCell(r.spring) +
                " | " + SpeedCell(r.smac) + " | " +
                (r.smac.solved ? Format("%.2f", r.smac.approach_speed_mps / r.test_speed_mps)
                               : std::string("-")) +
                Format(" | %.3f", r.smac_peak_ax_mps2 / kG_mps2) + " | " +
                (r.measured_peak_ax_g ? Format("%.2f", *r.measured_peak_ax_g) : std::string("-")) +
                " |\n";
  }
  if (study.solved > 0) {
    markdown += Format("\nOn average the smac speed is %.2f times the test's speed: ",
                       study.mean_smac_over_test);
    markdown += study.mean_smac_over_test > 1.0
                    ? "the paper's remark holds, matching damage with EDSMAC-style crush at "
                      "generic stiffness overestimates the speed."
                    : "the paper's remark does NOT hold here.";
  }
  markdown += " Written to edsmac_speed.csv.\n\n";
}

std::vector<std::string> WriteEdsmacSpeedFiles(const ReportInput& input,
                                               const std::filesystem::path& out) {
  const std::optional<studies::PaperReproduction>& reproduction = input.studies().reproduction;
  if (reproduction && reproduction->edsmac_speed) {
    core::WriteFileAtomically(out / "edsmac_speed.csv",
                              EdsmacSpeedCsv(*reproduction->edsmac_speed));
  }
  return {};
}

}  // namespace sideswipe::report
