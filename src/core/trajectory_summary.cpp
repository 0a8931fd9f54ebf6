// Summary of a recorded trajectory (docs/model.md "Outputs"; see trajectory_summary.h).
// Filtering: a_x and a_y of each vehicle, with 0.1 s of zero acceleration prepended (the vehicles
// coast before first contact, so the filter sees the pulse start from rest as the test data did),
// run through the zero-phase 2nd-order Butterworth low-pass at solver.filter_hz, then trimmed back.
// Lateral peaks: the target's peak a_y is the largest in the direction of the contact's push
// (+ for a strike on its left side, - on its right); the bullet is pushed the other way in its own
// frame, so its push sign is the opposite. The largest of the other sign is reported beside it.
// delta-V: |V(t) - V(0)| of the inertial CG velocity V = R(psi) (u, v).
#include "core/trajectory_summary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/butterworth_filter.h"
#include "core/errors.h"

namespace sideswipe::core {
namespace {

/// Zero acceleration prepended before t = 0 for the filter [s].
constexpr double kPreContactPad_s = 0.1;
/// Patch width used for the damage length when the scene gives none [m] (mid of 0.10-0.20 m).
constexpr double kDefaultPatchWidth_m = 0.15;

/// Signed value of largest magnitude seen so far: `x` replaces `peak` when larger in magnitude.
void KeepSignedPeak(double x, double& peak) {
  if (std::abs(x) > std::abs(peak)) peak = x;
}

/// Largest value with the sign of `sign` (+1 or -1) seen so far, signed (0 when there is none).
void KeepPeakWithSign(double x, double sign, double& peak) {
  if (x * sign > peak * sign) peak = x;
}

/// Lanes of the filtered accelerations: bullet a_x, a_y, target a_x, a_y.
constexpr std::size_t kFilterLanes = 4;

/// The filtered a_x and a_y of the bullet and the target, interleaved (sample i of lane j at
/// (pad + i) * 4 + j, lanes as kFilterLanes), filtered together (FiltFiltInterleaved: the same
/// values as one signal at a time). Returns the pad in samples.
std::size_t FilteredAccelerations(const Trajectory& trajectory, double cutoff_hz,
                                  std::vector<double>& filtered) {
  const std::vector<Sample>& samples = trajectory.samples;
  const auto pad = static_cast<std::size_t>(std::lround(kPreContactPad_s * trajectory.sample_hz));
  filtered.assign((pad + samples.size()) * kFilterLanes, 0.0);
  double* row = filtered.data() + pad * kFilterLanes;
  for (const Sample& s : samples) {
    row[0] = s.bullet.ax_mps2;
    row[1] = s.bullet.ay_mps2;
    row[2] = s.target.ax_mps2;
    row[3] = s.target.ay_mps2;
    row += kFilterLanes;
  }
  FiltFiltInterleaved(DesignButterworthLowPass(cutoff_hz, trajectory.sample_hz), kFilterLanes,
                      filtered);
  return pad;
}

/// Inertial CG velocity (X, Y) of a vehicle sample [m/s].
std::array<double, 2> InertialVelocity(const VehicleSample& s) {
  const double c = std::cos(s.psi_rad);
  const double sn = std::sin(s.psi_rad);
  return {c * s.u_mps - sn * s.v_mps, sn * s.u_mps + c * s.v_mps};
}

/// The summary of the vehicle `Sample::*vehicle`, in one pass over the samples; its filtered
/// a_x and a_y are lanes `lane` and `lane + 1` of `filtered` (FilteredAccelerations).
VehicleSummary SummarizeVehicle(const Trajectory& trajectory, VehicleSample Sample::*vehicle,
                                double push_sign, const std::vector<double>& filtered,
                                std::size_t pad, std::size_t lane, bool reached_common_velocity,
                                double delta_v_common_mps) {
  const std::vector<Sample>& samples = trajectory.samples;
  const std::array<double, 2> v0 = InertialVelocity(samples.front().*vehicle);
  VehicleSummary summary;
  const double* row = filtered.data() + pad * kFilterLanes + lane;
  for (const Sample& sample : samples) {
    const VehicleSample& s = sample.*vehicle;
    KeepSignedPeak(s.ax_mps2, summary.peak_ax_raw_mps2);
    KeepPeakWithSign(s.ay_mps2, push_sign, summary.peak_ay_raw_mps2);
    KeepSignedPeak(row[0], summary.peak_ax_mps2);
    KeepPeakWithSign(row[1], push_sign, summary.peak_ay_mps2);
    KeepPeakWithSign(row[1], -push_sign, summary.peak_ay_opposite_mps2);
    KeepSignedPeak(s.r_radps, summary.peak_yaw_rate_radps);
    KeepSignedPeak(s.roll_rad, summary.peak_roll_rad);
    row += kFilterLanes;
    const std::array<double, 2> v = InertialVelocity(s);
    const double dx = v[0] - v0[0], dy = v[1] - v0[1];
    const double dv = std::sqrt(dx * dx + dy * dy);
    summary.delta_v_peak_mps = std::max(summary.delta_v_peak_mps, dv);
    summary.delta_v_end_mps = dv;
  }
  summary.delta_v_mps = reached_common_velocity ? delta_v_common_mps : summary.delta_v_end_mps;
  const VehicleSample& last = samples.back().*vehicle;
  summary.final_x_m = last.x_m;
  summary.final_y_m = last.y_m;
  summary.final_psi_rad = last.psi_rad;
  summary.final_speed_mps = std::hypot(last.u_mps, last.v_mps);
  return summary;
}

}  // namespace

Summary Summarize(const Trajectory& trajectory, const Scenario& scenario) {
  if (trajectory.samples.empty()) {
    throw ModelError("Summarize: the " + trajectory.model + " trajectory has no samples");
  }
  if (!(trajectory.sample_hz > 2.0 * scenario.solver.filter_hz)) {
    throw ModelError("Summarize: sample rate " + std::to_string(trajectory.sample_hz) +
                     " Hz is not above twice the filter cut-off " +
                     std::to_string(scenario.solver.filter_hz) + " Hz");
  }
  const KeyInstants& key = trajectory.key;
  const double target_push = scenario.impact.struck_side == StruckSide::kLeft ? 1.0 : -1.0;
  std::vector<double> filtered;
  const std::size_t pad = FilteredAccelerations(trajectory, scenario.solver.filter_hz, filtered);
  Summary summary;
  summary.target = SummarizeVehicle(trajectory, &Sample::target, target_push, filtered, pad, 2,
                                    key.reached_common_velocity, key.target_delta_v_common_mps);
  summary.bullet = SummarizeVehicle(trajectory, &Sample::bullet, -target_push, filtered, pad, 0,
                                    key.reached_common_velocity, key.bullet_delta_v_common_mps);

  const double last_t_s = trajectory.samples.back().t_s;
  ContactSummary& c = summary.contact;
  c.reached_common_velocity = key.reached_common_velocity;
  c.time_to_common_velocity_s = key.reached_common_velocity ? key.common_velocity_t_s : last_t_s;
  c.separated = key.separated;
  c.duration_s = key.separated ? key.separation_t_s : last_t_s;
  c.sliding_distance_m = key.max_position_m - key.min_position_m;
  c.patch_width_m = scenario.measured.patch_width_m.value_or(kDefaultPatchWidth_m);
  c.damage_length_m = c.sliding_distance_m + c.patch_width_m;
  // Crush model: the damage is the crushed extent of the target's side, each crushed ray standing
  // for its width of outline (EDSMAC reads damage length off its crush profile the same way).
  double crushed_lo_m = std::numeric_limits<double>::infinity();
  double crushed_hi_m = -std::numeric_limits<double>::infinity();
  for (const CrushPoint& p : trajectory.target_crush) {
    if (!(p.crush_m > 0.0)) continue;
    crushed_lo_m = std::min(crushed_lo_m, p.position_m - 0.5 * p.width_m);
    crushed_hi_m = std::max(crushed_hi_m, p.position_m + 0.5 * p.width_m);
  }
  if (!trajectory.target_crush.empty()) {
    c.damage_length_m = crushed_hi_m > crushed_lo_m ? crushed_hi_m - crushed_lo_m : 0.0;
  }
  c.peak_normal_force_N = key.peak_normal_force_N;
  c.peak_overlap_m = key.peak_overlap_m;
  for (const Sample& s : trajectory.samples) {
    c.max_crush_m = std::max(c.max_crush_m, s.contact.max_crush_m);
    if (s.contact.state != ContactState::kOpen) {
      c.trace_drop_m = std::max(c.trace_drop_m, s.contact.trace_drop_m);
    }
  }
  summary.end_time_s = last_t_s;
  summary.end_reason = key.end_reason;
  return summary;
}

}  // namespace sideswipe::core
