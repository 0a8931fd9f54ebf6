// The scene3d model's run loop: see scene3d_model.h.
#include "scenes/scene3d_model.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/trajectory_summary.h"
#include "scenes/scene_builder.h"
#include "scenes/scene_recorder.h"

namespace sideswipe::scenes {
namespace {

/// Both vehicles slower than this count as at rest [m/s] (the raycast suspension leaves a
/// residual jitter far below it).
constexpr double kRestSpeed_mps = 1e-3;

/// Planar speed |(u, v)| of `vehicle` [m/s].
double PlanarSpeed_mps(const SceneVehicle& vehicle) {
  const RigVehicleState s = vehicle.State();
  return std::hypot(s.planar.u_mps, s.planar.v_mps);
}

}  // namespace

void SimulateScene3dInto(const core::Scenario& scenario, core::Trajectory& out) {
  Scene3d scene(scenario);
  SceneRecorder recorder(scene, scenario.solver.output_hz, out);
  const core::SolverParams& sp = scenario.solver;
  out.samples.reserve(static_cast<std::size_t>(sp.end_time_s * sp.output_hz) + 2);
  std::string end_reason = "end time reached";
  const double sample_dt = 1.0 / sp.output_hz;
  while (true) {
    scene.world().Step();
    if (!scene.bullet().StateFinite() || !scene.target().StateFinite()) {
      std::ostringstream msg;
      msg << "scene3d model: the state became non-finite near t = " << scene.world().time_s()
          << " s";
      throw core::ModelError(msg.str());
    }
    const double t_s = recorder.last_sample_t_s();
    if (t_s >= sp.end_time_s - 0.5 * sample_dt) break;
    const VehicleContact& contact = scene.contact();
    if (contact.second_contact()) {
      end_reason = "stopped at a " + *contact.second_contact();
      break;
    }
    const bool active = contact.reading().state != core::ContactState::kOpen;
    if (contact.separated() && !active && t_s - contact.separation_t_s() >= sp.separation_hold_s) {
      end_reason = "vehicles stayed apart for the separation hold time";
      break;
    }
    if (!active && contact.reached_common_velocity() &&
        PlanarSpeed_mps(scene.bullet()) < kRestSpeed_mps &&
        PlanarSpeed_mps(scene.target()) < kRestSpeed_mps) {
      end_reason = "both vehicles at rest";
      break;
    }
  }
  recorder.Finish(end_reason, static_cast<int>(scene.world().steps()),
                  core::DamagePatchWidth_m(scenario));
}

core::Trajectory SimulateScene3d(const core::Scenario& scenario) {
  core::Trajectory out;
  SimulateScene3dInto(scenario, out);
  return out;
}

}  // namespace sideswipe::scenes
