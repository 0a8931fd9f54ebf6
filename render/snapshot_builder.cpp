// Snapshots of a recorded run (see snapshot_builder.h).
#include "render/snapshot_builder.h"

#include <algorithm>
#include <cmath>

#include "core/butterworth_filter.h"
#include "core/errors.h"
#include "core/sample_bracket.h"
#include "core/units.h"
#include "render/marker_palette.h"

namespace sideswipe::render {
namespace {

VehicleSnapshot TemplateOf(const core::VehicleParams& v, const std::string& label, Rgb8 color,
                           const std::array<Rgb8, 2>& markers, const SnapshotOptions& options) {
  VehicleSnapshot s;
  s.label = label;
  s.length_m = v.length_m;
  s.width_m = v.width_m;
  s.height_m = v.height_m > 0.0 ? v.height_m : 1.4;
  s.front_x_m = v.FrontX_m();
  s.rear_x_m = v.RearX_m();
  s.body_color = color;
  const double a = v.cg_to_front_axle_m;
  const double b = v.CgToRearAxle_m();
  s.wheels_body_m = {Point2{a, -0.5 * v.track_front_m}, Point2{a, 0.5 * v.track_front_m},
                     Point2{-b, -0.5 * v.track_rear_m}, Point2{-b, 0.5 * v.track_rear_m}};
  s.markers_body_m = {Point2{0.5 * options.marker_spacing_m, 0.0},
                      Point2{-0.5 * options.marker_spacing_m, 0.0}};
  s.marker_radius_m = options.marker_radius_m;
  s.marker_colors = markers;
  s.wheel_radius_m = v.wheel_radius_m > 0.0 ? v.wheel_radius_m : s.wheel_radius_m;
  s.cg_height_m = v.cg_height_m > 0.0 ? v.cg_height_m : 0.38 * s.height_m;
  // The body heights of the 3-D scene's chassis box (sill to beltline), kept inside the overall
  // height with at least kMinGlass_m of glass above the beltline (docs/rendering.md "Vehicles").
  constexpr double kMinGlass_m = 0.3;
  constexpr double kMinBody_m = 0.3;
  s.sill_height_m = std::clamp(v.ground_clearance_m, 0.08, 0.5 * s.height_m);
  s.belt_height_m = std::clamp(s.sill_height_m + v.body_height_m, s.sill_height_m + kMinBody_m,
                               std::max(s.height_m - kMinGlass_m, s.sill_height_m + kMinBody_m));
  return s;
}

/// Linear interpolation of the vehicle state between two samples, weight `w` of `b`.
void SetPose(const core::VehicleSample& a, const core::VehicleSample& b, double w,
             VehicleSnapshot& out) {
  auto lerp = [w](double p, double q) { return p + w * (q - p); };
  out.x_m = lerp(a.x_m, b.x_m);
  out.y_m = lerp(a.y_m, b.y_m);
  out.psi_rad = lerp(a.psi_rad, b.psi_rad);
  out.speed_mps = std::hypot(lerp(a.u_mps, b.u_mps), lerp(a.v_mps, b.v_mps));
  out.roll_rad = lerp(a.roll_rad, b.roll_rad);
  out.pitch_rad = lerp(a.pitch_rad, b.pitch_rad);
  out.heave_m = lerp(a.heave_m, b.heave_m);
}

std::vector<double> FilteredAx(const core::Trajectory& trajectory, bool target, double cutoff_hz) {
  std::vector<double> ax;
  ax.reserve(trajectory.samples.size());
  for (const core::Sample& s : trajectory.samples) {
    ax.push_back(target ? s.target.ax_mps2 : s.bullet.ax_mps2);
  }
  if (cutoff_hz > 0.0 && cutoff_hz < 0.5 * trajectory.sample_hz && ax.size() > 2) {
    return core::LowPassZeroPhase(ax, cutoff_hz, trajectory.sample_hz);
  }
  return ax;
}

bool InContact(const core::ContactSample& c) {
  return c.state != core::ContactState::kOpen || c.overlap_m > 0.0;
}

}  // namespace

SnapshotBuilder::SnapshotBuilder(const core::Scenario& scenario, const core::Trajectory& trajectory,
                                 const SnapshotOptions& options)
    : trajectory_(trajectory) {
  if (trajectory_.samples.empty()) {
    throw core::InputError("trajectory of " + scenario.id + " has no samples to render");
  }
  // The approach before first contact (t < 0) is drawn too: one time line from the run's start.
  const std::size_t contact_index = trajectory_.approach.size();
  trajectory_.samples.insert(trajectory_.samples.begin(), trajectory_.approach.begin(),
                             trajectory_.approach.end());
  trajectory_.approach.clear();
  title_ = options.title.empty() ? scenario.id + " " + trajectory.model : options.title;
  model_ = trajectory.model;
  // The road lies along the target as it was at first contact.
  const core::VehicleSample& target0 = trajectory_.samples[contact_index].target;
  road_.origin_m = {target0.x_m, target0.y_m};
  road_.heading_rad = target0.psi_rad;
  bullet_template_ = TemplateOf(scenario.bullet, "bullet", options.bullet_color,
                                {kBulletFrontMarker, kBulletRearMarker}, options);
  target_template_ = TemplateOf(scenario.target, "target", options.target_color,
                                {kTargetFrontMarker, kTargetRearMarker}, options);
  const bool left = scenario.impact.struck_side == core::StruckSide::kLeft;
  side_y_m_ = (left ? -0.5 : 0.5) * scenario.target.width_m;
  road_.struck_side_sign = left ? -1.0 : 1.0;
  inward_normal_y_ = left ? 1.0 : -1.0;
  target_ax_filtered_mps2_ = FilteredAx(trajectory_, true, scenario.solver.filter_hz);
  bullet_ax_filtered_mps2_ = FilteredAx(trajectory_, false, scenario.solver.filter_hz);
  // The dented stretch of the profile and one undamaged point either side of it.
  const std::vector<core::CrushPoint>& crush = trajectory_.target_crush;
  constexpr double kMinDrawnCrush_m = 0.0005;
  std::size_t first = crush.size(), last = 0;
  for (std::size_t i = 0; i < crush.size(); ++i) {
    if (crush[i].crush_m < kMinDrawnCrush_m) continue;
    first = std::min(first, i);
    last = i;
  }
  for (std::size_t i = first > 0 ? first - 1 : 0;
       first < crush.size() && i <= last + 1 && i < crush.size(); ++i) {
    const core::CrushPoint& p = crush[i];
    crush_outline_and_depth_target_m_.push_back(
        {Point2{p.x_m, p.y_m},
         Point2{-p.crush_m * std::cos(p.ray_angle_rad), -p.crush_m * std::sin(p.ray_angle_rad)}});
    final_max_crush_m_ = std::max(final_max_crush_m_, p.crush_m);
  }
  double height_sum_m = 0.0;
  int height_count = 0;
  for (const core::Sample& s : trajectory_.samples) {
    if (!InContact(s.contact) || !(s.contact.height_m > 0.0)) continue;
    height_sum_m += s.contact.height_m;
    ++height_count;
  }
  contact_height_m_ = height_count > 0 ? height_sum_m / height_count : 0.0;
  for (const core::Sample& s : trajectory_.samples) {
    has_roll_ = has_roll_ || s.bullet.roll_rad != 0.0 || s.target.roll_rad != 0.0;
  }
  if (trajectory_.has_forces) {
    for (const core::Sample& s : trajectory_.samples) {
      if (!InContact(s.contact)) continue;
      if (trace_.empty() ||
          std::abs(s.contact.position_m - trace_.back().position_m) >= options.trace_step_m) {
        trace_.push_back({s.t_s, s.contact.position_m});
      }
    }
  }
}

double SnapshotBuilder::EndTime_s() const { return trajectory_.samples.back().t_s; }

double SnapshotBuilder::StartTime_s() const { return trajectory_.samples.front().t_s; }

double SnapshotBuilder::PeakContactForceTime_s(double until_s) const {
  double best_N = 0.0;
  double best_t_s = 0.0;
  for (const core::Sample& s : trajectory_.samples) {
    if (s.t_s > until_s) break;
    const double f_N = std::hypot(s.contact.normal_force_N, s.contact.tangent_force_N);
    if (f_N > best_N) {
      best_N = f_N;
      best_t_s = s.t_s;
    }
  }
  return best_t_s;
}

FrameSnapshot SnapshotBuilder::At(double t_s) const {
  const std::vector<core::Sample>& samples = trajectory_.samples;
  t_s = std::clamp(t_s, samples.front().t_s, samples.back().t_s);
  const core::SampleBracket bracket = core::BracketSample(samples, t_s);
  const std::size_t i0 = bracket.i0, i1 = bracket.i1;
  const core::Sample& a = samples[i0];
  const core::Sample& b = samples[i1];
  const double w = bracket.weight;
  // The nearer sample decides discrete quantities (contact state).
  const core::Sample& nearest = w < 0.5 ? a : b;
  auto lerp = [w](double p, double q) { return p + w * (q - p); };

  FrameSnapshot frame;
  frame.bullet = bullet_template_;
  frame.target = target_template_;
  SetPose(a.bullet, b.bullet, w, frame.bullet);
  SetPose(a.target, b.target, w, frame.target);
  frame.bullet.ax_mps2 = lerp(bullet_ax_filtered_mps2_[i0], bullet_ax_filtered_mps2_[i1]);
  frame.target.ax_mps2 = lerp(target_ax_filtered_mps2_[i0], target_ax_filtered_mps2_[i1]);

  ContactSnapshot& contact = frame.contact;
  contact.height_m = contact_height_m_;
  for (const TracePoint& p : trace_) {
    if (p.t_s > t_s) break;
    contact.damage_trace_target_m.push_back({p.position_m, side_y_m_});
  }
  if (trajectory_.has_forces && InContact(nearest.contact)) {
    const double s_m = lerp(a.contact.position_m, b.contact.position_m);
    if (!contact.damage_trace_target_m.empty()) {
      contact.damage_trace_target_m.push_back({s_m, side_y_m_});
    }
    const double fn_N = lerp(a.contact.normal_force_N, b.contact.normal_force_N);
    const double ft_N = lerp(a.contact.tangent_force_N, b.contact.tangent_force_N);
    const VehicleSnapshot& t = frame.target;
    const double c = std::cos(t.psi_rad);
    const double s = std::sin(t.psi_rad);
    // Body to inertial: R(psi) = [[c, -s], [s, c]] (docs/model.md "Frames and signs").
    contact.active = true;
    contact.point_inertial_m = {t.x_m + c * s_m - s * side_y_m_, t.y_m + s * s_m + c * side_y_m_};
    const double fx_body_N = ft_N;
    const double fy_body_N = inward_normal_y_ * fn_N;
    contact.force_on_target_inertial_N = {c * fx_body_N - s * fy_body_N,
                                          s * fx_body_N + c * fy_body_N};
  }

  if (!crush_outline_and_depth_target_m_.empty() && !contact.damage_trace_target_m.empty()) {
    const double now_m = lerp(a.contact.max_crush_m, b.contact.max_crush_m);
    const double fraction =
        final_max_crush_m_ > 0.0 && now_m > 0.0 ? std::min(now_m / final_max_crush_m_, 1.0) : 1.0;
    for (const auto& [outline, depth] : crush_outline_and_depth_target_m_) {
      contact.crush_profile_target_m.push_back(
          {outline.x + fraction * depth.x, outline.y + fraction * depth.y});
    }
  }

  frame.road = road_;
  frame.run_has_roll = has_roll_;
  frame.hud.model = model_;
  frame.hud.title = title_;
  frame.hud.t_s = t_s;
  frame.hud.bullet_speed_kph = frame.bullet.speed_mps / core::units::kKph_mps;
  frame.hud.target_speed_kph = frame.target.speed_mps / core::units::kKph_mps;
  frame.hud.target_ax_g = frame.target.ax_mps2 / core::units::kG_mps2;
  return frame;
}

}  // namespace sideswipe::render
