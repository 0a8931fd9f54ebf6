// Records the 3-D scene into the rig's core::Trajectory (model "scene3d"): at every sample instant
// (a pre-tick hook, so the contact reading belongs to the recorded state) the poses, body
// velocities, roll, pitch and heave of both vehicles, the contact (overlap, forces in the target
// frame, position along the side, height above the ground) and the axle slip states. Accelerations
// are what a CG accelerometer of the planar model reads, the horizontal acceleration of the CG
// resolved on the heading (a_x = du/dt - v*r, a_y = dv/dt + u*r), by central differences of the
// recorded velocities after the run; gravity components from roll and pitch are left out so that
// the planar and 3-D peaks compare. Lateral axle tire forces are not recorded (left at zero).
#pragma once

#include <array>
#include <vector>

#include "core/trajectory.h"
#include "scenes/scene_builder.h"

namespace sideswipe::scenes {

class SceneRecorder {
 public:
  /// Registers a pre-tick hook on `scene`'s world that samples at `sample_hz` [Hz] into `out`.
  SceneRecorder(Scene3d& scene, double sample_hz, core::Trajectory& out);

  /// Time of the latest sample [s] (-1 before the first).
  double last_sample_t_s() const { return last_t_s_; }
  /// Fills accelerations, events, key instants, the contact episodes (their damage with
  /// `patch_width_m` [m]) and the energy budget; call once after the run.
  void Finish(const std::string& end_reason, int steps, double patch_width_m);

 private:
  void Sample(double t);
  /// The contact episodes and the energy budget at the end of the run.
  void KeepEpisodesAndEnergy(double patch_width_m);
  /// Both bodies' kinetic energy, translation and rotation [J].
  double KineticEnergy_J() const;

  Scene3d& scene_;
  core::Trajectory& out_;
  long steps_per_sample_ = 1;
  double last_t_s_ = -1.0;
  std::array<std::array<bool, 2>, 2> slipping_{};  ///< [bullet, target][front, rear]
  std::vector<std::array<double, 4>> inertial_v_;  ///< bullet vx, vy, target vx, vy [m/s]
  double kinetic_start_J_ = 0.0;                   ///< Kinetic energy at t = 0 [J].
};

}  // namespace sideswipe::scenes
