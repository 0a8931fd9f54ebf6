// EDSMAC-speed report section (see report_edsmac_speed.h).
#include "cli/report_edsmac_speed.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "core/units.h"

namespace sideswipe::cli {
namespace {

using core::units::kDeg_rad;
using core::units::kG_mps2;
using core::units::kKph_mps;
using core::units::kLbfPerIn_N_per_m;

/// "8.07 (8.07 - 8.31)" for a bracket, "8.07" for a root, the note when unsolved.
std::string SpeedCell(const studies::SpeedSolution& s) {
  if (!s.solved) return "none: " + s.note;
  std::string cell = Format("%.2f", s.approach_speed_mps / kKph_mps);
  if (s.bracketed()) {
    cell +=
        Format(" (%.2f - ", s.speed_lo_mps / kKph_mps) + Format("%.2f)", s.speed_hi_mps / kKph_mps);
  }
  return cell;
}

}  // namespace

std::string EdsmacSpeedCsv(const studies::EdsmacSpeedStudy& study) {
  std::string csv =
      "id,angle_deg,test_speed_kph,spring_speed_kph,spring_k_lbf_per_in,smac_speed_kph,"
      "smac_speed_lo_kph,smac_speed_hi_kph,smac_bracketed,smac_over_test,damage_length_m,"
      "smac_half_ray_width_m,smac_peak_ax_g,test_peak_ax_g,error\n";
  for (const studies::EdsmacSpeedRow& r : study.rows) {
    csv += r.id + Format(",%.6g", study.angle_rad / kDeg_rad);
    if (!r.error.empty()) {
      csv += ",,,,,,,,,,,,,\"" + r.error + "\"\n";
      continue;
    }
    csv += Format(",%.6g", r.test_speed_mps / kKph_mps);
    csv += r.spring.solved ? Format(",%.6g", r.spring.approach_speed_mps / kKph_mps) : ",";
    csv += Format(",%.6g", r.spring_k_N_per_m / kLbfPerIn_N_per_m);
    if (r.smac.solved) {
      csv += Format(",%.6g", r.smac.approach_speed_mps / kKph_mps) +
             Format(",%.6g", r.smac.speed_lo_mps / kKph_mps) +
             Format(",%.6g", r.smac.speed_hi_mps / kKph_mps) +
             (r.smac.bracketed() ? ",true" : ",false") +
             Format(",%.6g", r.smac.approach_speed_mps / r.test_speed_mps);
    } else {
      csv += ",,,,,";
    }
    csv += Format(",%.6g", r.measured_damage_m) + Format(",%.6g", r.smac_half_ray_width_m) +
           Format(",%.6g", r.smac_peak_ax_mps2 / kG_mps2) +
           (r.measured_peak_ax_g ? Format(",%.6g", *r.measured_peak_ax_g) : std::string(",")) +
           ",\n";
  }
  return csv;
}

void AppendEdsmacSpeedSection(const ReproduceResults& results, std::string& markdown) {
  markdown += "## EDSMAC run iteratively: the speed that reproduces the damage\n\n";
  if (!results.studies || !results.studies->edsmac_speed) {
    markdown += "(The EDSMAC-speed study was not run.)\n\n";
    return;
  }
  const studies::EdsmacSpeedStudy& study = *results.studies->edsmac_speed;
  markdown += Format(
      "The paper remarks that EDSMAC, run iteratively to find the speed that matches the "
      "observed damage length, would substantially overestimate the speed. Tested here: at "
      "%.0f deg, the approach speed at which `--model smac` at the scene's generic crush "
      "stiffnesses reproduces the measured damage length with its own crushed extent, against "
      "the test's speed and the speed at which the spring model at the scene's stiffness "
      "reproduces the sliding distance (within 1 mm). The crushed extent moves by one ray's "
      "width (2 deg rays) at a time, so where no 1 mm root exists the smac speed is the bracket "
      "of speeds giving the measured length within half a ray's width (in brackets; the value "
      "shown lies inside it). Peak a_x: the target's filtered peak at the smac speed.\n\n",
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
  core::WriteFileAtomically(std::filesystem::path(results.out_dir) / "edsmac_speed.csv",
                            EdsmacSpeedCsv(study));
}

}  // namespace sideswipe::cli
