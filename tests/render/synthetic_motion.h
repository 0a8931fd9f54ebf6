// Test helper: trajectories with known kinematics for the renderer and digitiser tests, and a
// scenario with the shipped vehicles for their dimensions.
#pragma once

#include <cmath>
#include <functional>
#include <string>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::testing {

/// Body velocities of one vehicle as functions of time: u [m/s], v [m/s], r [rad/s].
struct BodyMotion {
  double x0_m = 0.0, y0_m = 0.0, psi0_rad = 0.0;
  std::function<double(double)> u_mps, v_mps, r_radps;
};

/// Integrates both motions (midpoint rule, 10 us steps) into a trajectory sampled at `sample_hz`
/// for `duration_s`, kinematics only.
inline core::Trajectory IntegrateMotion(const BodyMotion& bullet, const BodyMotion& target,
                                        double duration_s, double sample_hz = 1000.0) {
  core::Trajectory trajectory;
  trajectory.model = "synthetic";
  trajectory.sample_hz = sample_hz;
  trajectory.has_forces = false;
  struct State {
    double x, y, psi;
  };
  State sb{bullet.x0_m, bullet.y0_m, bullet.psi0_rad};
  State st{target.x0_m, target.y0_m, target.psi0_rad};
  const int substeps = 100;
  const double h = 1.0 / (sample_hz * substeps);
  const int samples = static_cast<int>(std::lround(duration_s * sample_hz)) + 1;
  auto step = [h](const BodyMotion& m, State& s, double t) {
    const double tm = t + 0.5 * h;
    const double psi_m = s.psi + 0.5 * h * m.r_radps(t);
    const double u = m.u_mps(tm), v = m.v_mps(tm);
    s.x += h * (std::cos(psi_m) * u - std::sin(psi_m) * v);
    s.y += h * (std::sin(psi_m) * u + std::cos(psi_m) * v);
    s.psi += h * m.r_radps(tm);
  };
  auto record = [](const BodyMotion& m, const State& s, double t) {
    core::VehicleSample v;
    v.x_m = s.x;
    v.y_m = s.y;
    v.psi_rad = s.psi;
    v.u_mps = m.u_mps(t);
    v.v_mps = m.v_mps(t);
    v.r_radps = m.r_radps(t);
    return v;
  };
  for (int i = 0; i < samples; ++i) {
    const double t = i / sample_hz;
    core::Sample sample;
    sample.t_s = t;
    sample.bullet = record(bullet, sb, t);
    sample.target = record(target, st, t);
    trajectory.samples.push_back(sample);
    for (int k = 0; k < substeps; ++k) {
      step(bullet, sb, t + k * h);
      step(target, st, t + k * h);
    }
  }
  return trajectory;
}

}  // namespace sideswipe::testing
