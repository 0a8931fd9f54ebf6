// The running reduction of a run's samples (see sample_reduction.h). Every comparison and
// arithmetic step is the one trajectory_summary.cpp made over stored samples before this file
// existed, in the same order, except the heading's cos and sin (see AddVehicle), which moves the
// summary's velocities by round-off only.
#include "core/sample_reduction.h"

#include <algorithm>
#include <cmath>

#include "core/trajectory.h"

namespace sideswipe::core {
namespace {

/// Signed value of largest magnitude seen so far: `x` replaces `peak` when larger in magnitude.
void KeepSignedPeak(double x, double& peak) {
  if (std::abs(x) > std::abs(peak)) peak = x;
}

/// Largest heading change between samples turned by the angle-addition formulas [rad]: their
/// series' first omitted terms, d^8/8! and d^9/9!, stay below 1e-20 (at 1 kHz: 10 rad/s).
constexpr double kSmallTurn_rad = 1e-2;
/// Samples between fresh std::cos/std::sin of the heading, so that the round-off of the turned
/// values (an ulp or two a turn) never grows past some 1e-14 [-].
constexpr int kTrigRefreshSamples = 32;

}  // namespace

void SampleReduction::Reset(double sample_hz, std::size_t expected_samples) {
  sample_hz_ = sample_hz;
  count_ = 0;
  pad_ = static_cast<std::size_t>(std::lround(kPreContactPad_s * sample_hz));
  last_t_s_ = 0.0;
  vehicle_[0] = vehicle_[1] = VehicleReduction{};
  trig_[0] = trig_[1] = HeadingTrig{};
  max_crush_m_ = trace_drop_m_ = 0.0;
  accelerations_.reserve((pad_ + expected_samples) * kLanes);
  accelerations_.assign(pad_ * kLanes, 0.0);
}

void SampleReduction::Clear() {
  Reset(0.0);
  accelerations_.clear();
}

void SampleReduction::AddVehicle(const VehicleSample& s, VehicleReduction& r, HeadingTrig& trig) {
  KeepSignedPeak(s.ax_mps2, r.peak_ax_raw_mps2);
  if (s.ay_mps2 > r.max_ay_raw_mps2) r.max_ay_raw_mps2 = s.ay_mps2;
  if (s.ay_mps2 < r.min_ay_raw_mps2) r.min_ay_raw_mps2 = s.ay_mps2;
  KeepSignedPeak(s.r_radps, r.peak_yaw_rate_radps);
  KeepSignedPeak(s.roll_rad, r.peak_roll_rad);
  // Inertial CG velocity V = R(psi) (u, v). The heading moves little between samples, so its
  // cos and sin are the previous sample's turned by the step d (Taylor series of cos d and sin d),
  // refreshed from the library every kTrigRefreshSamples: the same values to round-off, without
  // two library calls per vehicle and sample (they were a tenth of a study run's time).
  const double d = s.psi_rad - trig.psi_rad;
  if (trig.age < 0 || trig.age >= kTrigRefreshSamples || !(std::abs(d) <= kSmallTurn_rad)) {
    trig = {s.psi_rad, std::cos(s.psi_rad), std::sin(s.psi_rad), 0};
  } else {
    const double d2 = d * d;
    const double cos_d =
        1.0 - d2 * (1.0 / 2.0) * (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0)));
    const double sin_d =
        d * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0) * (1.0 - d2 * (1.0 / 42.0))));
    const double c0 = trig.cos_psi, s0 = trig.sin_psi;
    trig = {s.psi_rad, c0 * cos_d - s0 * sin_d, s0 * cos_d + c0 * sin_d, trig.age + 1};
  }
  const double c = trig.cos_psi;
  const double sn = trig.sin_psi;
  const double vx = c * s.u_mps - sn * s.v_mps, vy = sn * s.u_mps + c * s.v_mps;
  if (count_ == 0) {
    r.v0_x_mps = vx;
    r.v0_y_mps = vy;
  }
  const double dx = vx - r.v0_x_mps, dy = vy - r.v0_y_mps;
  const double dv = std::sqrt(dx * dx + dy * dy);
  r.delta_v_peak_mps = std::max(r.delta_v_peak_mps, dv);
  r.delta_v_end_mps = dv;
  r.last_x_m = s.x_m;
  r.last_y_m = s.y_m;
  r.last_psi_rad = s.psi_rad;
  r.last_u_mps = s.u_mps;
  r.last_v_mps = s.v_mps;
}

void SampleReduction::Add(const Sample& sample) {
  AddVehicle(sample.bullet, vehicle_[0], trig_[0]);
  AddVehicle(sample.target, vehicle_[1], trig_[1]);
  max_crush_m_ = std::max(max_crush_m_, sample.contact.max_crush_m);
  if (sample.contact.state != ContactState::kOpen) {
    trace_drop_m_ = std::max(trace_drop_m_, sample.contact.trace_drop_m);
  }
  const double row[kLanes] = {sample.bullet.ax_mps2, sample.bullet.ay_mps2, sample.target.ax_mps2,
                              sample.target.ay_mps2};
  accelerations_.insert(accelerations_.end(), row, row + kLanes);
  last_t_s_ = sample.t_s;
  ++count_;
}

}  // namespace sideswipe::core
