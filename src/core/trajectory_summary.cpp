// Summary of a recorded trajectory (docs/model.md "Outputs"; see trajectory_summary.h).
// Filtering: a_x and a_y of each vehicle, with 0.1 s of zero acceleration prepended (the vehicles
// coast before first contact, so the filter sees the pulse start from rest as the test data did),
// run through the zero-phase 2nd-order Butterworth low-pass at solver.filter_hz, then trimmed back.
// Lateral peaks: the target's peak a_y is the largest in the direction of the contact's push
// (+ for a strike on its left side, - on its right); the bullet is pushed the other way in its own
// frame, so its push sign is the opposite. The largest of the other sign is reported beside it.
// delta-V: |V(t) - V(0)| of the inertial CG velocity V = R(psi) (u, v).
// Everything read per sample comes from a core::SampleReduction: the trajectory's own (a run that
// kept no samples, Recording::kSummary) or one built here from the stored samples.
#include "core/trajectory_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/butterworth_filter.h"
#include "core/errors.h"
#include "core/sample_reduction.h"

namespace sideswipe::core {
namespace {

/// Patch width used for the damage length when the scene gives none [m] (mid of 0.10-0.20 m).
constexpr double kDefaultPatchWidth_m = 0.15;
constexpr std::size_t kLanes = SampleReduction::kLanes;

/// Signed value of largest magnitude seen so far: `x` replaces `peak` when larger in magnitude.
void KeepSignedPeak(double x, double& peak) {
  if (std::abs(x) > std::abs(peak)) peak = x;
}

/// Largest value with the sign of `sign` (+1 or -1) seen so far, signed (0 when there is none).
void KeepPeakWithSign(double x, double sign, double& peak) {
  if (x * sign > peak * sign) peak = x;
}

/// The reduction's accelerations filtered (FiltFiltInterleaved: the same values as one signal at
/// a time), in `filtered`, same layout (lanes as SampleReduction::kLanes).
void FilterAccelerations(const SampleReduction& r, double cutoff_hz,
                         std::vector<double>& filtered) {
  filtered = r.accelerations();
  FiltFiltInterleaved(DesignButterworthLowPass(cutoff_hz, r.sample_hz()), kLanes, filtered);
}

/// The summary of one vehicle from its reduction; its filtered a_x and a_y are lanes `lane` and
/// `lane + 1` of `filtered` (FilterAccelerations).
VehicleSummary SummarizeVehicle(const SampleReduction& reduction, const VehicleReduction& r,
                                double push_sign, const std::vector<double>& filtered,
                                std::size_t lane, bool reached_common_velocity,
                                double delta_v_common_mps) {
  VehicleSummary summary;
  summary.peak_ax_raw_mps2 = r.peak_ax_raw_mps2;
  summary.peak_ay_raw_mps2 = push_sign > 0.0 ? r.max_ay_raw_mps2 : r.min_ay_raw_mps2;
  summary.peak_yaw_rate_radps = r.peak_yaw_rate_radps;
  summary.peak_roll_rad = r.peak_roll_rad;
  const double* row = filtered.data() + reduction.pad() * kLanes + lane;
  for (std::size_t i = 0; i < reduction.size(); ++i, row += kLanes) {
    KeepSignedPeak(row[0], summary.peak_ax_mps2);
    KeepPeakWithSign(row[1], push_sign, summary.peak_ay_mps2);
    KeepPeakWithSign(row[1], -push_sign, summary.peak_ay_opposite_mps2);
  }
  summary.delta_v_peak_mps = r.delta_v_peak_mps;
  summary.delta_v_end_mps = r.delta_v_end_mps;
  summary.delta_v_mps = reached_common_velocity ? delta_v_common_mps : summary.delta_v_end_mps;
  summary.final_x_m = r.last_x_m;
  summary.final_y_m = r.last_y_m;
  summary.final_psi_rad = r.last_psi_rad;
  summary.final_speed_mps = std::hypot(r.last_u_mps, r.last_v_mps);
  return summary;
}

/// Time of the last sample whose filtered target |a_x| exceeds kPulseEndFraction of `peak_mps2`
/// (0 when there is no pulse) [s].
double PulseEnd_s(const SampleReduction& reduction, const std::vector<double>& filtered,
                  double peak_mps2) {
  const double threshold = kPulseEndFraction * peak_mps2;
  const double* row = filtered.data() + reduction.pad() * kLanes + 2;  // target a_x lane
  std::size_t last = 0;
  for (std::size_t i = 0; i < reduction.size(); ++i, row += kLanes) {
    if (std::abs(row[0]) > threshold) last = i;
  }
  return peak_mps2 > 0.0 ? static_cast<double>(last) / reduction.sample_hz() : 0.0;
}

Summary SummarizeReduction(const SampleReduction& reduction, const Trajectory& trajectory,
                           const Scenario& scenario) {
  if (!(reduction.sample_hz() > 2.0 * scenario.solver.filter_hz)) {
    throw ModelError("Summarize: sample rate " + std::to_string(reduction.sample_hz()) +
                     " Hz is not above twice the filter cut-off " +
                     std::to_string(scenario.solver.filter_hz) + " Hz");
  }
  const KeyInstants& key = trajectory.key;
  const double target_push = scenario.impact.struck_side == StruckSide::kLeft ? 1.0 : -1.0;
  thread_local std::vector<double> filtered;  // reused: a Monte Carlo summarises every sample
  FilterAccelerations(reduction, scenario.solver.filter_hz, filtered);
  Summary summary;
  summary.target = SummarizeVehicle(reduction, reduction.target(), target_push, filtered, 2,
                                    key.reached_common_velocity, key.target_delta_v_common_mps);
  summary.bullet = SummarizeVehicle(reduction, reduction.bullet(), -target_push, filtered, 0,
                                    key.reached_common_velocity, key.bullet_delta_v_common_mps);
  // A run to rest goes on through the braking after the contact: without a common velocity its
  // delta-V is the contact's, at the first separation, not the end's (docs/model.md "Run to rest").
  if (scenario.solver.run_to_rest && !key.reached_common_velocity &&
      key.delta_v_at_separation_mps) {
    summary.bullet.delta_v_mps = (*key.delta_v_at_separation_mps)[0];
    summary.target.delta_v_mps = (*key.delta_v_at_separation_mps)[1];
  }
  summary.bullet.rest = key.rest[0];
  summary.target.rest = key.rest[1];
  summary.bullet.max_yaw_change_rad = key.max_yaw_change_rad[0];
  summary.target.max_yaw_change_rad = key.max_yaw_change_rad[1];

  const double last_t_s = reduction.last_t_s();
  ContactSummary& c = summary.contact;
  c.reached_common_velocity = key.reached_common_velocity;
  c.time_to_common_velocity_s = key.reached_common_velocity ? key.common_velocity_t_s : last_t_s;
  c.separated = key.separated;
  c.duration_s = key.separated ? key.separation_t_s : last_t_s;
  c.delta_t_s = PulseEnd_s(reduction, filtered, std::abs(summary.target.peak_ax_mps2));
  c.end_normal_force_N = key.end_normal_force_N;
  c.sliding_distance_m = key.max_position_m - key.min_position_m;
  c.patch_width_m = DamagePatchWidth_m(scenario);
  c.damage_length_m = c.sliding_distance_m + c.patch_width_m;
  // Crush model: the damage is the crushed extent of the target's side.
  if (!trajectory.target_crush.empty())
    c.damage_length_m = CrushedExtent_m(trajectory.target_crush);
  c.peak_normal_force_N = key.peak_normal_force_N;
  c.peak_overlap_m = key.peak_overlap_m;
  c.max_crush_m = reduction.max_crush_m();
  c.trace_drop_m = reduction.trace_drop_m();
  summary.end_time_s = last_t_s;
  summary.end_reason = key.end_reason;
  summary.checks = PhysicsChecks(trajectory, scenario);
  return summary;
}

}  // namespace

double DamagePatchWidth_m(const Scenario& scenario) {
  return scenario.measured.patch_width_m.value_or(kDefaultPatchWidth_m);
}

double CrushedExtent_m(const std::vector<CrushPoint>& profile,
                       const std::vector<CrushPoint>& before) {
  // Each crushed ray stands for its width of outline (EDSMAC reads damage length off its crush
  // profile the same way).
  double lo_m = std::numeric_limits<double>::infinity();
  double hi_m = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const CrushPoint& p = profile[i];
    const double earlier_m = i < before.size() ? before[i].max_crush_m : 0.0;
    if (!(p.crush_m > 0.0) || !(p.max_crush_m > earlier_m)) continue;
    lo_m = std::min(lo_m, p.position_m - 0.5 * p.width_m);
    hi_m = std::max(hi_m, p.position_m + 0.5 * p.width_m);
  }
  return hi_m > lo_m ? hi_m - lo_m : 0.0;
}

Summary Summarize(const Trajectory& trajectory, const Scenario& scenario) {
  if (trajectory.samples.empty()) {
    if (trajectory.reduction.empty()) {
      throw ModelError("Summarize: the " + trajectory.model + " trajectory has no samples");
    }
    return SummarizeReduction(trajectory.reduction, trajectory, scenario);
  }
  thread_local SampleReduction reduction;  // reused: its buffer is a run's accelerations
  reduction.Reset(trajectory.sample_hz, trajectory.samples.size());
  for (const Sample& s : trajectory.samples) reduction.Add(s);
  return SummarizeReduction(reduction, trajectory, scenario);
}

}  // namespace sideswipe::core
