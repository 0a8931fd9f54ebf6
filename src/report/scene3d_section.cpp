// The 3-D scene's section (see scene3d_section.h).
#include "report/scene3d_section.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {
namespace {

using core::Format;
using core::units::kDeg_rad;
using core::units::kG_mps2;
using core::units::kKph_mps;

double Diff(double planar, double bullet) { return 100.0 * (bullet - planar) / std::abs(planar); }

std::string Cell(double planar, double bullet, const char* format) {
  return Format(format, planar) + " / " + Format(format, bullet) +
         Format(" (%+.1f %%)", Diff(planar, bullet));
}

void AppendRollStudy(const studies::RollStudy& r, std::string& markdown) {
  if (!r.error.empty()) {
    markdown += r.id + ": suspension run failed: " + r.error + "\n\n";
    return;
  }
  const core::Summary& planar = r.planar;
  const core::Summary& sum = r.suspension;
  markdown += Format(
      "**%s** (suspension %.1f Hz, damping ratio %.2f): target roll peaks at %+.2f deg at "
      "%.3f s (%+.2f deg at common velocity, %.3f s); the striking corner's trace on the door "
      "has dropped by %.1f mm at common velocity and by at most %.1f mm over the contact (at "
      "common velocity the struck side of the door has risen %.1f mm, and the bullet, rolling "
      "the other way, has lifted its striking corner %.1f mm).\n\n",
      r.id.c_str(), r.suspension_frequency_hz, r.suspension_damping_ratio,
      r.peak_roll_rad / kDeg_rad, r.peak_roll_t_s, r.roll_at_common_velocity_rad / kDeg_rad,
      sum.contact.time_to_common_velocity_s, -1000.0 * r.drop_at_common_velocity_m,
      -1000.0 * r.lowest_drop_m, 1000.0 * r.door_rise_at_common_velocity_m,
      1000.0 * r.corner_rise_at_common_velocity_m);
  markdown += "| quantity | planar | 3-D suspension | difference |\n|---|---|---|---|\n";
  auto row = [&](const std::string& name, const char* format, double p, double b) {
    const std::string difference =
        std::abs(p) > 1e-3 ? Format("%+.1f %%", Diff(p, b)) : Format(format, b - p);
    markdown += "| " + name + " | " + Format(format, p) + " | " + Format(format, b) + " | " +
                difference + " |\n";
  };
  const double early_planar_N = r.early_mean_force_planar_N;
  const double early_bullet_N = r.early_mean_force_scene3d_N;
  row(Format("mean normal force, first %.1f s [N]", r.early_window_s), "%.0f", early_planar_N,
      early_bullet_N);
  row("peak normal force [N]", "%.0f", planar.contact.peak_normal_force_N,
      sum.contact.peak_normal_force_N);
  row("target peak a_x [g]", "%.3f", planar.target.peak_ax_mps2 / kG_mps2,
      sum.target.peak_ax_mps2 / kG_mps2);
  row("target peak a_y [g]", "%.3f", planar.target.peak_ay_mps2 / kG_mps2,
      sum.target.peak_ay_mps2 / kG_mps2);
  row("time to common velocity [s]", "%.3f", planar.contact.time_to_common_velocity_s,
      sum.contact.time_to_common_velocity_s);
  row("sliding distance [m]", "%.3f", planar.contact.sliding_distance_m,
      sum.contact.sliding_distance_m);
  markdown += Format(
      "\nEarly-contact force in the 3-D suspension scene is %s than in the planar model "
      "(%+.1f %% over the first %.1f s): %s.\n\n",
      early_bullet_N > early_planar_N ? "higher" : "lower", Diff(early_planar_N, early_bullet_N),
      r.early_window_s,
      early_bullet_N > early_planar_N
          ? "the scene reproduces the paper's observation of higher early force"
          : "the scene does not reproduce the paper's observation of higher early force (the "
            "two bodies roll away from each other at the contact height: a compliance in series "
            "with "
            "the contact spring, which lowers the overlap and so the force)");
}

/// "planar / 3-D (difference relative to the 3-D value)".
std::string RollCell(double planar, double scene3d, const char* format) {
  return Format(format, planar) + " / " + Format(format, scene3d) +
         Format(" (%+.1f %%)", Diff(scene3d, planar));
}

std::string Failed(bool within, const std::string& what) { return within ? "" : " " + what; }

/// The planar body roll against the 3-D suspension scene (issue 16; docs/body-roll.md), and what
/// roll does to the paper's tests.
void AppendRollChecks(const studies::Scene3dCrossValidation& v, std::string& markdown) {
  const scenes::RollCrossValidationTolerances& tol = v.roll_tolerances;
  markdown += "### Planar body roll against the 3-D suspension scene\n\n";
  markdown += Format(
      "The planar spring model with `[effects] body_roll = true` (docs/body-roll.md) against the "
      "3-D scene in suspension mode, the same scene, k and `[suspension]` data: the seven staged "
      "tests and the check scenes of data/roll. Cells: planar roll / 3-D (difference relative "
      "to the 3-D value). Tolerances: target peak a_x %.0f %%, target peak roll %.0f %%, time to "
      "common velocity %.0f %%, sliding distance %.0f %%, trace drop %.0f mm. The trace-drop "
      "column also gives the 3-D drop from the bodies' roll alone, in brackets.\n\n",
      100 * tol.peak_ax, 100 * tol.peak_roll, 100 * tol.common_velocity_time,
      100 * tol.sliding_distance, 1000 * tol.trace_drop_m);
  markdown +=
      "| scene | target peak a_x g | target peak roll deg | time to common velocity s | "
      "sliding m | trace drop mm [3-D roll only] | outside tolerance |\n"
      "|---|---|---|---|---|---|---|\n";
  int all_within = 0, rows = 0, drop_misses = 0;
  double largest_pitch_share_mm = 0.0;
  for (const studies::RollCheck& c : v.roll_checks) {
    ++rows;
    if (!c.error.empty()) {
      markdown += "| " + c.id + " | failed: " + c.error + " | | | | | all |\n";
      continue;
    }
    const core::Summary& p = c.planar;
    const core::Summary& b = c.scene3d;
    const studies::RollVerdict w = studies::JudgeRoll(c, tol);
    all_within += w.All() ? 1 : 0;
    drop_misses += w.trace_drop ? 0 : 1;
    largest_pitch_share_mm =
        std::max(largest_pitch_share_mm, 1000.0 * (c.scene3d_roll_drop_m - b.contact.trace_drop_m));
    std::string outside = Failed(w.peak_ax, "a_x") + Failed(w.peak_roll, "roll") +
                          Failed(w.common_velocity_time, "t_cv") +
                          Failed(w.sliding_distance, "sliding") +
                          Failed(w.trace_drop, "trace drop");
    markdown +=
        "| " + c.id + " | " +
        RollCell(p.target.peak_ax_mps2 / kG_mps2, b.target.peak_ax_mps2 / kG_mps2, "%.3f") + " | " +
        RollCell(p.target.peak_roll_rad / kDeg_rad, b.target.peak_roll_rad / kDeg_rad, "%.2f") +
        " | " +
        RollCell(p.contact.time_to_common_velocity_s, b.contact.time_to_common_velocity_s, "%.3f") +
        " | " + RollCell(p.contact.sliding_distance_m, b.contact.sliding_distance_m, "%.3f") +
        " | " +
        Format("%.1f / %.1f [%.1f]", 1000.0 * p.contact.trace_drop_m,
               1000.0 * b.contact.trace_drop_m, 1000.0 * c.scene3d_roll_drop_m) +
        " | " + (outside.empty() ? "none" : "**" + outside.substr(1) + "**") + " |\n";
  }
  markdown += Format("\n%d of %d scenes are within every tolerance. ", all_within, rows);
  if (drop_misses > 0) {
    markdown += Format(
        "The trace drop misses its %.0f mm on %d: the planar roll reproduces the 3-D drop that "
        "the two bodies' roll makes (the bracketed value), but the 3-D bodies also heave and "
        "pitch, which the planar model does not have. The door, tilted by the target's roll, "
        "pushes the striking corner up along its face normal (a vertical force of about F_n "
        "sin(phi_t)) and the bumper's friction pitches the bullet nose up, so the corner rises "
        "with the bullet's pitch and the door sinks; that takes up to %.1f mm off the roll-only "
        "drop. A pitch and heave degree of freedom (or that vertical force on quasi-static "
        "springs) would be the next step.",
        1000 * tol.trace_drop_m, drop_misses, largest_pitch_share_mm);
  }
  markdown += "\n\n";

  // What roll does to the paper's tests: the planar model with and without roll, and Table 3.
  markdown +=
      "### What body roll does to the paper's tests\n\n"
      "Each staged test at its scene stiffness (110 lbf/in, the middle of the paper's tuned "
      "range), the planar model flat / with body roll / Table 3; the early force is the mean "
      "normal force over the first " +
      Format("%.1f", v.roll_checks.empty() ? 0.2 : v.roll_checks.front().early_window_s) +
      " s, flat / roll (difference), and the 3-D suspension scene's in the last column.\n\n"
      "| test | peak a_x g | peak a_y g | delta-V km/h | duration s | early force N | 3-D early "
      "force N |\n|---|---|---|---|---|---|---|\n";
  int higher = 0, tests = 0;
  auto measured = [](const std::optional<double>& x, double scale, const char* format) {
    return x ? Format(format, *x / scale) : std::string("-");
  };
  for (const studies::RollCheck& c : v.roll_checks) {
    if (!c.error.empty() || !c.measured.peak_ax_g) continue;
    ++tests;
    higher += c.planar_early_force_N > c.flat_early_force_N ? 1 : 0;
    const core::Summary& f = c.flat;
    const core::Summary& p = c.planar;
    const core::MeasuredValues& m = c.measured;
    markdown +=
        "| " + c.id + " | " +
        Format("%.3f / %.3f / ", f.target.peak_ax_mps2 / kG_mps2, p.target.peak_ax_mps2 / kG_mps2) +
        measured(m.peak_ax_g, 1.0, "%.2f") + " | " +
        Format("%.3f / %.3f / ", f.target.peak_ay_mps2 / kG_mps2, p.target.peak_ay_mps2 / kG_mps2) +
        measured(m.peak_ay_g, 1.0, "%.2f") + " | " +
        Format("%.2f / %.2f / ", f.target.delta_v_mps / kKph_mps, p.target.delta_v_mps / kKph_mps) +
        measured(m.delta_v_mps, kKph_mps, "%.1f") + " | " +
        Format("%.3f / %.3f / ", f.contact.duration_s, p.contact.duration_s) +
        measured(m.duration_s, 1.0, "%.2f") + " | " +
        Format("%.0f / %.0f (%+.1f %%)", c.flat_early_force_N, c.planar_early_force_N,
               Diff(c.flat_early_force_N, c.planar_early_force_N)) +
        " | " + Format("%.0f", c.scene3d_early_force_N) + " |\n";
  }
  markdown +=
      Format("\nWith roll the early force is higher than the flat model's in %d of %d tests. ",
             higher, tests);
  markdown +=
      higher * 2 > tests
          ? "Roll accounts for the paper's observation of higher early force.\n\n"
          : "Roll does not account for the paper's observation of higher early force: the bodies "
            "lean away from each other at the contact height, a compliance in series with the "
            "contact spring, so the early force drops; the planar roll and the 3-D scene agree "
            "on that.\n\n";
}

}  // namespace

void AppendScene3dSection(const ReportInput& input, std::string& markdown) {
  const studies::Scene3dCrossValidation& v = input.studies().scene3d;
  const scenes::CrossValidationTolerances& tol = v.tolerances;
  markdown += "## Bullet 3-D scene: cross-validation and roll study\n\n";
  markdown += Format(
      "Rigid mode (suspension so stiff that roll and pitch stay under 0.1 deg) against the "
      "planar model, each test at its scene stiffness. Cells: planar / Bullet (difference). "
      "Tolerances: peak target a_x %.0f %%, delta-V %.0f %%, sliding distance %.0f %%, time to "
      "common velocity %.0f %%.\n\n",
      100 * tol.peak_ax, 100 * tol.delta_v, 100 * tol.sliding_distance,
      100 * tol.common_velocity_time);
  markdown +=
      "| test | peak target a_x g | target delta-V km/h | bullet delta-V km/h | sliding "
      "m | time to common velocity s | largest roll deg | within |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const studies::Scene3dCheck& c : v.checks) {
    if (!c.error.empty()) {
      markdown += "| " + c.id + " | failed: " + c.error + " | | | | | | **no** |\n";
      continue;
    }
    const core::Summary& p = c.planar;
    const core::Summary& b = c.scene3d;
    markdown +=
        "| " + c.id + " | " +
        Cell(p.target.peak_ax_mps2 / kG_mps2, b.target.peak_ax_mps2 / kG_mps2, "%.3f") + " | " +
        Cell(p.target.delta_v_mps / kKph_mps, b.target.delta_v_mps / kKph_mps, "%.2f") + " | " +
        Cell(p.bullet.delta_v_mps / kKph_mps, b.bullet.delta_v_mps / kKph_mps, "%.2f") + " | " +
        Cell(p.contact.sliding_distance_m, b.contact.sliding_distance_m, "%.3f") + " | " +
        Cell(p.contact.time_to_common_velocity_s, b.contact.time_to_common_velocity_s, "%.3f") +
        " | " +
        Format("%.3f | %s |\n", c.largest_roll_rad / kDeg_rad,
               studies::WithinTolerances(c, tol) ? "yes" : "**no**");
  }
  markdown +=
      "\nThe 3-D scene: chassis boxes of each vehicle's length and width between its ground "
      "clearance and clearance + body height, the CG where the vehicle file puts it, raycast "
      "wheels at the real track and wheelbase (free rolling, lateral force limited by mu_tire "
      "times each wheel's load), Bullet's narrowphase manifold between the boxes turned into "
      "one overlap and one contact point by a pre-tick callback that calls the same force law "
      "and stick/slide friction as the planar model (stick regularised by a tangential "
      "spring).\n\n";
  markdown += "### Roll study (suspension mode)\n\n";
  for (const studies::RollStudy& r : v.roll) AppendRollStudy(r, markdown);
  AppendRollChecks(v, markdown);
}

}  // namespace sideswipe::report
