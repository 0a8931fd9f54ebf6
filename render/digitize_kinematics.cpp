// Poses, velocities and errors of the digitiser (see digitize_kinematics.h).
#include "render/digitize_kinematics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/sample_bracket.h"
#include "core/units.h"
#include "render/local_polynomial.h"

namespace sideswipe::render {
namespace {

DigitizedTrack TrackOf(const std::vector<std::array<MarkerObservation, 4>>& frames, int front,
                       int rear, const std::vector<double>& t_s, const DigitizeOptions& options) {
  const std::size_t n = frames.size();
  const double s = options.scale_m_per_px;
  DigitizedTrack track;
  track.found.assign(n, false);
  track.x_m.assign(n, 0.0);
  track.y_m.assign(n, 0.0);
  track.psi_rad.assign(n, 0.0);
  bool have_previous = false;
  double previous_psi = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const MarkerObservation& f = frames[k][front];
    const MarkerObservation& r = frames[k][rear];
    if (!f.found || !r.found) continue;
    track.found[k] = true;
    track.x_m[k] = 0.5 * (f.column_px + r.column_px) * s;
    track.y_m[k] = 0.5 * (f.row_px + r.row_px) * s;
    double psi = std::atan2(f.row_px - r.row_px, f.column_px - r.column_px);
    if (have_previous) {
      psi += 2.0 * M_PI * std::round((previous_psi - psi) / (2.0 * M_PI));
    }
    track.psi_rad[k] = psi;
    previous_psi = psi;
    have_previous = true;
  }
  const int half =
      std::max(static_cast<int>(std::lround(options.smoothing_half_window_s * options.fps)),
               options.polynomial_order);
  const LocalFit fx =
      FitLocalPolynomial(t_s, track.x_m, track.found, half, options.polynomial_order);
  const LocalFit fy =
      FitLocalPolynomial(t_s, track.y_m, track.found, half, options.polynomial_order);
  const LocalFit fpsi =
      FitLocalPolynomial(t_s, track.psi_rad, track.found, half, options.polynomial_order);
  track.u_mps.assign(n, 0.0);
  track.v_mps.assign(n, 0.0);
  track.velocity_valid.assign(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    if (!fx.valid[k] || !fy.valid[k] || !fpsi.valid[k]) continue;
    const double c = std::cos(fpsi.value[k]);
    const double sn = std::sin(fpsi.value[k]);
    // Inertial velocity into the body frame: R(psi)^T (dX/dt, dY/dt).
    track.u_mps[k] = c * fx.derivative[k] + sn * fy.derivative[k];
    track.v_mps[k] = -sn * fx.derivative[k] + c * fy.derivative[k];
    track.velocity_valid[k] = true;
  }
  return track;
}

/// Linear interpolation of `truth` at `t_s`; false after its last sample.
bool SampleAt(const core::Trajectory& truth, double t_s, core::Sample& out) {
  const std::vector<core::Sample>& samples = truth.samples;
  if (samples.empty() || t_s > samples.back().t_s + 1e-9 || t_s < samples.front().t_s - 1e-9) {
    return false;
  }
  const core::SampleBracket bracket = core::BracketSample(samples, t_s);
  const core::Sample& a = samples[bracket.i0];
  const core::Sample& b = samples[bracket.i1];
  const double w = bracket.weight;
  auto lerp = [w](const core::VehicleSample& p, const core::VehicleSample& q) {
    core::VehicleSample v;
    v.x_m = p.x_m + w * (q.x_m - p.x_m);
    v.y_m = p.y_m + w * (q.y_m - p.y_m);
    v.psi_rad = p.psi_rad + w * (q.psi_rad - p.psi_rad);
    v.u_mps = p.u_mps + w * (q.u_mps - p.u_mps);
    return v;
  };
  out.t_s = t_s;
  out.bullet = lerp(a.bullet, b.bullet);
  out.target = lerp(a.target, b.target);
  return true;
}

}  // namespace

void DigitizeOptions::Validate() const {
  if (!(scale_m_per_px > 0.0) || !std::isfinite(scale_m_per_px)) {
    throw core::InputError("--scale-mm-per-px", std::to_string(scale_m_per_px * 1000.0),
                           "a positive scale");
  }
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw core::InputError("--fps", std::to_string(fps), "a positive frame rate");
  }
  if (!(smoothing_half_window_s > 0.0)) {
    throw core::InputError("smoothing half window", std::to_string(smoothing_half_window_s),
                           "a positive time in s");
  }
}

DigitizedRun DigitizeMarkers(const std::vector<std::array<MarkerObservation, 4>>& frames,
                             const DigitizeOptions& options) {
  options.Validate();
  DigitizedRun run;
  for (std::size_t k = 0; k < frames.size(); ++k) run.t_s.push_back(k / options.fps);
  run.bullet = TrackOf(frames, 0, 1, run.t_s, options);
  run.target = TrackOf(frames, 2, 3, run.t_s, options);
  return run;
}

DigitizeComparison CompareWithTrajectory(const DigitizedRun& run, const core::Trajectory& truth,
                                         const DigitizeOptions& options) {
  std::vector<core::Sample> at(run.t_s.size());
  std::vector<bool> have(run.t_s.size(), false);
  for (std::size_t k = 0; k < run.t_s.size(); ++k) have[k] = SampleAt(truth, run.t_s[k], at[k]);

  // One translation for the camera, shared by both vehicles.
  DigitizeComparison out;
  double sum_x = 0.0, sum_y = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < run.t_s.size(); ++k) {
    if (!have[k]) continue;
    for (auto [track, sim] :
         {std::pair{&run.bullet, &at[k].bullet}, std::pair{&run.target, &at[k].target}}) {
      if (!track->found[k]) continue;
      sum_x += sim->x_m - track->x_m[k];
      sum_y += sim->y_m - track->y_m[k];
      ++count;
    }
  }
  if (count == 0) {
    throw core::InputError("digitize --compare: no frame with markers lies within the run");
  }
  out.offset_x_m = sum_x / count;
  out.offset_y_m = sum_y / count;

  auto errors = [&](const DigitizedTrack& track, bool target) {
    TrackErrors e;
    double p2 = 0.0, h2 = 0.0, u2 = 0.0;
    int velocity_frames = 0;
    for (std::size_t k = 0; k < run.t_s.size(); ++k) {
      if (!have[k] || !track.found[k]) continue;
      const core::VehicleSample& sim = target ? at[k].target : at[k].bullet;
      const double dx = track.x_m[k] + out.offset_x_m - sim.x_m;
      const double dy = track.y_m[k] + out.offset_y_m - sim.y_m;
      const double d2 = dx * dx + dy * dy;
      p2 += d2;
      e.max_position_px = std::max(e.max_position_px, std::sqrt(d2) / options.scale_m_per_px);
      const double dpsi = std::remainder(track.psi_rad[k] - sim.psi_rad, 2.0 * M_PI);
      h2 += dpsi * dpsi;
      ++e.frames;
      if (track.velocity_valid[k]) {
        const double du = track.u_mps[k] - sim.u_mps;
        u2 += du * du;
        ++velocity_frames;
      }
    }
    if (e.frames > 0) {
      e.position_rms_m = std::sqrt(p2 / e.frames);
      e.position_rms_px = e.position_rms_m / options.scale_m_per_px;
      e.heading_rms_deg = std::sqrt(h2 / e.frames) / core::units::kDeg_rad;
    }
    if (velocity_frames > 0) {
      e.forward_speed_rms_kph = std::sqrt(u2 / velocity_frames) / core::units::kKph_mps;
    }
    return e;
  };
  out.bullet = errors(run.bullet, false);
  out.target = errors(run.target, true);
  return out;
}

}  // namespace sideswipe::render
