// The 3-D scene's section (see scene3d_section.h).
#include "report/scene3d_section.h"

#include <cmath>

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
}

}  // namespace sideswipe::report
