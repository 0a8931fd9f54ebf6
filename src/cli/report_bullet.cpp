// The Bullet scene's report section: see report_bullet.h.
// Trace drop: the damage trace is drawn on the target's door by the bullet's striking corner. A
// point of that corner at a fixed height on the bullet rises by heave_b - c_y sin(roll_b) +
// c_x sin(pitch_b) (c: the corner in the bullet's body frame); the door under it rises by
// heave_t + sigma (w_t/2) sin(roll_t) + s sin(pitch_t) (sigma = +1 for the left side, s the
// contact position). Their difference is how far the trace has moved on the door since first
// contact; negative: the trace bends downward (small-angle formulas, the angles are a few deg).
#include "cli/report_bullet.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "analytic/impact_setup.h"
#include "core/errors.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "models/model_run.h"

namespace sideswipe::cli {
namespace {

using core::units::kDeg_rad;
using core::units::kG_mps2;
using core::units::kKph_mps;

/// Issue 5 tolerances, relative [-].
constexpr double kAxTolerance = 0.05, kDeltaVTolerance = 0.03, kSlidingTolerance = 0.05,
                 kCommonVelocityTolerance = 0.10;
/// "Early contact": the first part of the pulse, before roll has built up fully [s].
constexpr double kEarlyWindow_s = 0.2;
/// Tests of the roll study (a slow and a fast one of the O series).
const char* const kRollStudyTests[] = {"O3", "O6"};

double Diff(double planar, double bullet) { return 100.0 * (bullet - planar) / std::abs(planar); }

std::string Cell(double planar, double bullet, const char* format, double tolerance, bool& pass) {
  const double d = Diff(planar, bullet);
  pass = pass && std::abs(d) < 100.0 * tolerance;
  return Format(format, planar) + " / " + Format(format, bullet) + Format(" (%+.1f %%)", d);
}

/// Mean of the normal force over [0, window] [N].
double EarlyMeanForce_N(const core::Trajectory& t, double window_s) {
  double sum = 0.0;
  int n = 0;
  for (const core::Sample& s : t.samples) {
    if (s.t_s > window_s) break;
    sum += s.contact.normal_force_N;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

void AppendRollStudy(const core::Scenario& rigid_scene, const core::Summary& planar,
                     const core::Trajectory& planar_t, std::string& markdown) {
  core::Scenario s = rigid_scene;
  s.scene3d.mode = core::Scene3dParams::Mode::kSuspension;
  const core::Trajectory t = models::Run(s, models::ModelKind::kScene3d);
  const core::Summary sum = core::Summarize(t, s);
  const analytic::ContactPairGeometry g = analytic::PlaceVehicles(s).geometry;
  double peak_roll = 0.0, peak_roll_t = 0.0, roll_at_cv = 0.0, lowest_drop = 0.0, drop_at_cv = 0.0,
         door_rise_at_cv = 0.0, corner_rise_at_cv = 0.0;
  for (const core::Sample& x : t.samples) {
    if (std::abs(x.target.roll_rad) > std::abs(peak_roll)) {
      peak_roll = x.target.roll_rad;
      peak_roll_t = x.t_s;
    }
    if (x.contact.state == core::ContactState::kOpen) continue;
    const double corner_rise_m = x.bullet.heave_m - g.corner_y_m * std::sin(x.bullet.roll_rad) +
                                 g.corner_x_m * std::sin(x.bullet.pitch_rad);
    const double door_rise_m = x.target.heave_m +
                               g.sigma * g.half_width_m * std::sin(x.target.roll_rad) +
                               x.contact.position_m * std::sin(x.target.pitch_rad);
    const double drop = corner_rise_m - door_rise_m;
    lowest_drop = std::min(lowest_drop, drop);
    if (sum.contact.reached_common_velocity &&
        std::abs(x.t_s - sum.contact.time_to_common_velocity_s) < 0.5 / t.sample_hz) {
      roll_at_cv = x.target.roll_rad;
      drop_at_cv = drop;
      door_rise_at_cv = door_rise_m;
      corner_rise_at_cv = corner_rise_m;
    }
  }
  const double early_planar_N = EarlyMeanForce_N(planar_t, kEarlyWindow_s);
  const double early_bullet_N = EarlyMeanForce_N(t, kEarlyWindow_s);
  markdown += Format(
      "**%s** (suspension %.1f Hz, damping ratio %.2f): target roll peaks at %+.2f deg at "
      "%.3f s (%+.2f deg at common velocity, %.3f s); the striking corner's trace on the door "
      "has dropped by %.1f mm at common velocity and by at most %.1f mm over the contact (at "
      "common velocity the struck side of the door has risen %.1f mm, and the bullet, rolling "
      "the other way, has lifted its striking corner %.1f mm).\n\n",
      s.id.c_str(), s.scene3d.suspension_frequency_hz, s.scene3d.suspension_damping_ratio,
      peak_roll / kDeg_rad, peak_roll_t, roll_at_cv / kDeg_rad,
      sum.contact.time_to_common_velocity_s, -1000.0 * drop_at_cv, -1000.0 * lowest_drop,
      1000.0 * door_rise_at_cv, 1000.0 * corner_rise_at_cv);
  markdown += "| quantity | planar | 3-D suspension | difference |\n|---|---|---|---|\n";
  auto row = [&](const char* name, const char* format, double p, double b) {
    const std::string difference =
        std::abs(p) > 1e-3 ? Format("%+.1f %%", Diff(p, b)) : Format(format, b - p);
    markdown += Format("| %s | ", name) + Format(format, p) + " | " + Format(format, b) + " | " +
                difference + " |\n";
  };
  row(Format("mean normal force, first %.1f s [N]", kEarlyWindow_s).c_str(), "%.0f", early_planar_N,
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
      kEarlyWindow_s,
      early_bullet_N > early_planar_N
          ? "the scene reproduces the paper's observation of higher early force"
          : "the scene does not reproduce the paper's observation of higher early force (the "
            "two bodies roll away from each other at the contact height: a compliance in series "
            "with "
            "the contact spring, which lowers the overlap and so the force)");
}

}  // namespace

void AppendBulletSceneSection(const ReproduceResults& results, std::string& markdown) {
  markdown += "## Bullet 3-D scene: cross-validation and roll study\n\n";
  markdown +=
      "Rigid mode (suspension so stiff that roll and pitch stay under 0.1 deg) against the "
      "planar model, each test at its scene stiffness. Cells: planar / Bullet (difference). "
      "Tolerances: peak target a_x 5 %, delta-V 3 %, sliding distance 5 %, time to common "
      "velocity 10 %.\n\n";
  markdown +=
      "| test | peak target a_x g | target delta-V km/h | bullet delta-V km/h | sliding "
      "m | time to common velocity s | largest roll deg | within |\n"
      "|---|---|---|---|---|---|---|---|\n";
  std::vector<std::pair<const SceneRun*, core::Trajectory>> planar_runs;
  for (const SceneRun& run : results.runs) {
    core::Scenario rigid = run.scenario;
    rigid.scene3d.mode = core::Scene3dParams::Mode::kRigid;
    try {
      const core::Trajectory planar_t = models::Run(rigid, models::ModelKind::kSpring);
      const core::Summary p = core::Summarize(planar_t, rigid);
      const core::Trajectory bullet_t = models::Run(rigid, models::ModelKind::kScene3d);
      const core::Summary b = core::Summarize(bullet_t, rigid);
      double roll = 0.0;
      for (const core::Sample& x : bullet_t.samples) {
        roll = std::max({roll, std::abs(x.target.roll_rad), std::abs(x.bullet.roll_rad)});
      }
      bool pass = b.contact.reached_common_velocity;
      std::string line = "| " + rigid.id + " | ";
      line += Cell(p.target.peak_ax_mps2 / kG_mps2, b.target.peak_ax_mps2 / kG_mps2, "%.3f",
                   kAxTolerance, pass) +
              " | ";
      line += Cell(p.target.delta_v_mps / kKph_mps, b.target.delta_v_mps / kKph_mps, "%.2f",
                   kDeltaVTolerance, pass) +
              " | ";
      line += Cell(p.bullet.delta_v_mps / kKph_mps, b.bullet.delta_v_mps / kKph_mps, "%.2f",
                   kDeltaVTolerance, pass) +
              " | ";
      line += Cell(p.contact.sliding_distance_m, b.contact.sliding_distance_m, "%.3f",
                   kSlidingTolerance, pass) +
              " | ";
      line += Cell(p.contact.time_to_common_velocity_s, b.contact.time_to_common_velocity_s, "%.3f",
                   kCommonVelocityTolerance, pass) +
              " | ";
      line += Format("%.3f | %s |\n", roll / kDeg_rad, pass ? "yes" : "**no**");
      markdown += line;
      for (const char* id : kRollStudyTests) {
        if (rigid.id == id) planar_runs.emplace_back(&run, planar_t);
      }
    } catch (const core::ModelError& e) {
      markdown += "| " + rigid.id + " | failed: " + e.what() + " | | | | | | **no** |\n";
    }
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
  for (const auto& [run, planar_t] : planar_runs) {
    core::Scenario rigid = run->scenario;
    const core::Summary planar = core::Summarize(planar_t, rigid);
    try {
      AppendRollStudy(rigid, planar, planar_t, markdown);
    } catch (const core::ModelError& e) {
      markdown += rigid.id + ": suspension run failed: " + e.what() + "\n\n";
    }
  }
}

}  // namespace sideswipe::cli
