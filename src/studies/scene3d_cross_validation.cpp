// The 3-D scene against the planar model (see scene3d_cross_validation.h).
#include "studies/scene3d_cross_validation.h"

#include <algorithm>
#include <cmath>

#include "analytic/impact_setup.h"
#include "core/errors.h"
#include "models/model_run.h"

namespace sideswipe::studies {
namespace {

/// "Early contact": the first part of the pulse, before roll has built up fully [s].
constexpr double kEarlyWindow_s = 0.2;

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

bool Within(double planar, double scene3d, double tolerance) {
  return scenes::RelativeDifference(planar, scene3d) < tolerance;
}

RollStudy RunRollStudy(const core::Scenario& rigid_scene, const core::Summary& planar,
                       const core::Trajectory& planar_t) {
  RollStudy r;
  r.id = rigid_scene.id;
  r.planar = planar;
  r.early_window_s = kEarlyWindow_s;
  core::Scenario s = rigid_scene;
  s.scene3d.mode = core::Scene3dParams::Mode::kSuspension;
  r.suspension_frequency_hz = s.suspension.ride[1].frequency_hz;
  r.suspension_damping_ratio = s.suspension.ride[1].damping_ratio;
  try {
    const core::Trajectory t = models::Run(s, models::ModelKind::kScene3d);
    r.suspension = core::Summarize(t, s);
    const analytic::ContactPairGeometry g = analytic::PlaceVehicles(s).geometry;
    for (const core::Sample& x : t.samples) {
      if (std::abs(x.target.roll_rad) > std::abs(r.peak_roll_rad)) {
        r.peak_roll_rad = x.target.roll_rad;
        r.peak_roll_t_s = x.t_s;
      }
      if (x.contact.state == core::ContactState::kOpen) continue;
      const double corner_rise_m = x.bullet.heave_m - g.corner_y_m * std::sin(x.bullet.roll_rad) +
                                   g.corner_x_m * std::sin(x.bullet.pitch_rad);
      const double door_rise_m = x.target.heave_m +
                                 g.sigma * g.half_width_m * std::sin(x.target.roll_rad) +
                                 x.contact.position_m * std::sin(x.target.pitch_rad);
      const double drop = corner_rise_m - door_rise_m;
      r.lowest_drop_m = std::min(r.lowest_drop_m, drop);
      if (r.suspension.contact.reached_common_velocity &&
          std::abs(x.t_s - r.suspension.contact.time_to_common_velocity_s) < 0.5 / t.sample_hz) {
        r.roll_at_common_velocity_rad = x.target.roll_rad;
        r.drop_at_common_velocity_m = drop;
        r.door_rise_at_common_velocity_m = door_rise_m;
        r.corner_rise_at_common_velocity_m = corner_rise_m;
      }
    }
    r.early_mean_force_planar_N = EarlyMeanForce_N(planar_t, kEarlyWindow_s);
    r.early_mean_force_scene3d_N = EarlyMeanForce_N(t, kEarlyWindow_s);
  } catch (const core::ModelError& e) {
    r.error = e.what();
  }
  return r;
}

}  // namespace

RollCheck RunRollCheck(const core::Scenario& scenario) {
  RollCheck r;
  r.id = scenario.id;
  r.measured = scenario.measured;
  r.early_window_s = kEarlyWindow_s;
  try {
    core::Scenario flat = scenario;
    flat.effects.body_roll = false;
    const core::Trajectory flat_t = models::Run(flat, models::ModelKind::kSpring);
    r.flat = core::Summarize(flat_t, flat);
    r.flat_early_force_N = EarlyMeanForce_N(flat_t, kEarlyWindow_s);
    core::Scenario planar = scenario;
    planar.effects.body_roll = true;
    const core::Trajectory planar_t = models::Run(planar, models::ModelKind::kSpring);
    r.planar = core::Summarize(planar_t, planar);
    core::Scenario suspension = scenario;
    suspension.effects.body_roll = false;
    suspension.scene3d.mode = core::Scene3dParams::Mode::kSuspension;
    const core::Trajectory t = models::Run(suspension, models::ModelKind::kScene3d);
    r.scene3d = core::Summarize(t, suspension);
    r.planar_early_force_N = EarlyMeanForce_N(planar_t, kEarlyWindow_s);
    r.scene3d_early_force_N = EarlyMeanForce_N(t, kEarlyWindow_s);
    const analytic::ContactPairGeometry g = analytic::PlaceVehicles(suspension).geometry;
    for (const core::Sample& x : t.samples) {
      if (x.contact.state == core::ContactState::kOpen) continue;
      const double roll_drop_m = g.sigma * g.half_width_m * std::sin(x.target.roll_rad) +
                                 g.corner_y_m * std::sin(x.bullet.roll_rad);
      r.scene3d_roll_drop_m = std::max(r.scene3d_roll_drop_m, roll_drop_m);
    }
  } catch (const core::ModelError& e) {
    r.error = e.what();
  } catch (const core::InputError& e) {
    r.error = e.what();
  }
  return r;
}

RollVerdict JudgeRoll(const RollCheck& c, const scenes::RollCrossValidationTolerances& tol) {
  RollVerdict v;
  if (!c.error.empty()) return v;
  auto within = [](double planar, double scene3d, double tolerance) {
    return std::abs(planar - scene3d) <= tolerance * std::abs(scene3d);
  };
  v.peak_ax = within(c.planar.target.peak_ax_mps2, c.scene3d.target.peak_ax_mps2, tol.peak_ax);
  v.peak_roll =
      within(c.planar.target.peak_roll_rad, c.scene3d.target.peak_roll_rad, tol.peak_roll);
  v.common_velocity_time =
      c.scene3d.contact.reached_common_velocity &&
      within(c.planar.contact.time_to_common_velocity_s,
             c.scene3d.contact.time_to_common_velocity_s, tol.common_velocity_time);
  v.sliding_distance = within(c.planar.contact.sliding_distance_m,
                              c.scene3d.contact.sliding_distance_m, tol.sliding_distance);
  v.trace_drop =
      std::abs(c.planar.contact.trace_drop_m - c.scene3d.contact.trace_drop_m) <= tol.trace_drop_m;
  return v;
}

bool WithinTolerances(const Scene3dCheck& c, const scenes::CrossValidationTolerances& tol) {
  return c.error.empty() && c.scene3d.contact.reached_common_velocity &&
         Within(c.planar.target.peak_ax_mps2, c.scene3d.target.peak_ax_mps2, tol.peak_ax) &&
         Within(c.planar.target.delta_v_mps, c.scene3d.target.delta_v_mps, tol.delta_v) &&
         Within(c.planar.bullet.delta_v_mps, c.scene3d.bullet.delta_v_mps, tol.delta_v) &&
         Within(c.planar.contact.sliding_distance_m, c.scene3d.contact.sliding_distance_m,
                tol.sliding_distance) &&
         Within(c.planar.contact.time_to_common_velocity_s,
                c.scene3d.contact.time_to_common_velocity_s, tol.common_velocity_time);
}

Scene3dCrossValidation RunScene3dCrossValidation(const std::vector<core::Scenario>& scenarios,
                                                 const std::vector<std::string>& roll_tests,
                                                 const std::vector<core::Scenario>& roll_scenes) {
  Scene3dCrossValidation result;
  for (const core::Scenario& s : scenarios) result.roll_checks.push_back(RunRollCheck(s));
  for (const core::Scenario& s : roll_scenes) result.roll_checks.push_back(RunRollCheck(s));
  for (const core::Scenario& scenario : scenarios) {
    core::Scenario rigid = scenario;
    rigid.scene3d.mode = core::Scene3dParams::Mode::kRigid;
    Scene3dCheck check;
    check.id = rigid.id;
    try {
      const core::Trajectory planar_t = models::Run(rigid, models::ModelKind::kSpring);
      check.planar = core::Summarize(planar_t, rigid);
      const core::Trajectory scene3d_t = models::Run(rigid, models::ModelKind::kScene3d);
      check.scene3d = core::Summarize(scene3d_t, rigid);
      for (const core::Sample& x : scene3d_t.samples) {
        check.largest_roll_rad = std::max(
            {check.largest_roll_rad, std::abs(x.target.roll_rad), std::abs(x.bullet.roll_rad)});
      }
      if (std::find(roll_tests.begin(), roll_tests.end(), rigid.id) != roll_tests.end()) {
        result.roll.push_back(RunRollStudy(rigid, check.planar, planar_t));
      }
    } catch (const core::ModelError& e) {
      check.error = e.what();
    }
    result.checks.push_back(std::move(check));
  }
  return result;
}

}  // namespace sideswipe::studies
