// Recording of the 3-D scene into a core::Trajectory: see scene_recorder.h.
#include "scenes/scene_recorder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/body_velocity.h"

namespace sideswipe::scenes {
namespace {

const char* kVehicleName[2] = {"bullet", "target"};
const char* kAxleName[2] = {"front", "rear"};

void Fill(const RigVehicleState& state, core::VehicleSample& s) {
  s.x_m = state.planar.x_m;
  s.y_m = state.planar.y_m;
  s.psi_rad = state.planar.psi_rad;
  s.u_mps = state.planar.u_mps;
  s.v_mps = state.planar.v_mps;
  s.r_radps = state.planar.r_radps;
  s.roll_rad = state.attitude.roll_rad;
  s.pitch_rad = state.attitude.pitch_rad;
  s.heave_m = state.heave_m;
  s.front_axle = state.front_axle_slips ? core::AxleState::kSlip : core::AxleState::kGrip;
  s.rear_axle = state.rear_axle_slips ? core::AxleState::kSlip : core::AxleState::kGrip;
}

/// Linear interpolation of inertial velocity component `k` at time t.
double VelocityAt(const std::vector<std::array<double, 4>>& v, double sample_hz, double t, int k) {
  const double x = t * sample_hz;
  const auto n = static_cast<long>(v.size());
  const long i = std::clamp(static_cast<long>(std::floor(x)), 0L, std::max(0L, n - 2));
  const double f = std::clamp(x - static_cast<double>(i), 0.0, 1.0);
  if (n < 2) return v.empty() ? 0.0 : v[0][k];
  return (1.0 - f) * v[i][k] + f * v[i + 1][k];
}

}  // namespace

SceneRecorder::SceneRecorder(Scene3d& scene, double sample_hz, core::Trajectory& out)
    : scene_(scene), out_(out) {
  steps_per_sample_ = std::max(1L, std::lround(1.0 / (sample_hz * scene.world().time_step_s())));
  out_.model = "scene3d";
  out_.sample_hz = sample_hz;
  out_.has_forces = true;
  out_.samples.clear();
  out_.events.clear();
  out_.key = core::KeyInstants{};
  out_.target_crush.clear();
  out_.bullet_crush.clear();
  out_.contacts.clear();
  out_.energy.reset();
  kinetic_start_J_ = KineticEnergy_J();
  scene.world().AddPreTickHook([this](double) {
    if (scene_.world().steps() % steps_per_sample_ == 0) Sample(scene_.world().time_s());
  });
}

void SceneRecorder::Sample(double t) {
  core::Sample& s = out_.samples.emplace_back();
  s.t_s = t;
  const RigVehicleState b = scene_.bullet().State(), tg = scene_.target().State();
  Fill(b, s.bullet);
  Fill(tg, s.target);
  const ContactReading& c = scene_.contact().reading();
  s.contact.state = c.state;
  s.contact.overlap_m = c.overlap_m;
  s.contact.normal_force_N = c.normal_force_N;
  s.contact.tangent_force_N = c.tangent_force_N;
  s.contact.position_m = c.position_m;
  s.contact.height_m = c.height_m;
  // Trace drop (docs/body-roll.md): the struck side's rise at the contact minus the striking
  // corner's, from heave, roll and pitch.
  const analytic::ContactPairGeometry& g = scene_.setup().geometry;
  const double corner_rise_m = b.heave_m - g.corner_y_m * std::sin(b.attitude.roll_rad) +
                               g.corner_x_m * std::sin(b.attitude.pitch_rad);
  const double door_rise_m = tg.heave_m +
                             g.sigma * g.half_width_m * std::sin(tg.attitude.roll_rad) +
                             c.position_m * std::sin(tg.attitude.pitch_rad);
  s.contact.trace_drop_m = door_rise_m - corner_rise_m;
  inertial_v_.push_back(
      {b.inertial_vx_mps, b.inertial_vy_mps, tg.inertial_vx_mps, tg.inertial_vy_mps});
  // Tire slip events, at sample resolution.
  const core::VehicleSample* vs[2] = {&s.bullet, &s.target};
  for (int v = 0; v < 2; ++v) {
    const bool now[2] = {vs[v]->front_axle == core::AxleState::kSlip,
                         vs[v]->rear_axle == core::AxleState::kSlip};
    for (int a = 0; a < 2; ++a) {
      if (now[a] != slipping_[v][a] && !out_.samples.empty() && out_.samples.size() > 1) {
        out_.events.push_back({t, std::string(kVehicleName[v]) + " " + kAxleName[a] + " axle " +
                                      (now[a] ? "slips" : "grips")});
      }
      slipping_[v][a] = now[a];
    }
  }
  last_t_s_ = t;
}

void SceneRecorder::Finish(const std::string& end_reason, int steps, double patch_width_m) {
  std::vector<core::Sample>& samples = out_.samples;
  const auto n = static_cast<long>(samples.size());
  const double dt = 1.0 / out_.sample_hz;
  for (long i = 0; i < n; ++i) {
    const long lo = std::max(0L, i - 1), hi = std::min(n - 1, i + 1);
    const double span = (hi - lo) * dt;
    for (int v = 0; v < 2; ++v) {
      core::VehicleSample& s = v == 0 ? samples[i].bullet : samples[i].target;
      if (hi == lo) continue;
      const double ax = (inertial_v_[hi][2 * v] - inertial_v_[lo][2 * v]) / span;
      const double ay = (inertial_v_[hi][2 * v + 1] - inertial_v_[lo][2 * v + 1]) / span;
      const core::PlanarVector a_body = core::InertialToBody(s.psi_rad, ax, ay);
      s.ax_mps2 = a_body.x;
      s.ay_mps2 = a_body.y;
      const double r_hi = v == 0 ? samples[hi].bullet.r_radps : samples[hi].target.r_radps;
      const double r_lo = v == 0 ? samples[lo].bullet.r_radps : samples[lo].target.r_radps;
      s.yaw_accel_radps2 = (r_hi - r_lo) / span;
    }
  }

  const VehicleContact& contact = scene_.contact();
  for (const ContactEvent& e : contact.events()) out_.events.push_back({e.t_s, e.what});
  std::stable_sort(out_.events.begin(), out_.events.end(),
                   [](const core::Event& a, const core::Event& b) { return a.t_s < b.t_s; });
  core::KeyInstants& key = out_.key;
  key.reached_common_velocity = contact.reached_common_velocity();
  if (key.reached_common_velocity && !inertial_v_.empty()) {
    key.common_velocity_t_s = contact.common_velocity_t_s();
    for (int v = 0; v < 2; ++v) {
      const double dvx = VelocityAt(inertial_v_, out_.sample_hz, key.common_velocity_t_s, 2 * v) -
                         inertial_v_[0][2 * v];
      const double dvy =
          VelocityAt(inertial_v_, out_.sample_hz, key.common_velocity_t_s, 2 * v + 1) -
          inertial_v_[0][2 * v + 1];
      (v == 0 ? key.bullet_delta_v_common_mps : key.target_delta_v_common_mps) =
          std::hypot(dvx, dvy);
    }
  }
  key.separated = contact.separated();
  key.separation_t_s = contact.separation_t_s();
  key.separation_reason = contact.separation_reason();
  key.min_position_m = contact.min_position_m();
  key.max_position_m = contact.max_position_m();
  key.peak_normal_force_N = contact.peak_normal_force_N();
  key.peak_overlap_m = contact.peak_overlap_m();
  key.end_reason = end_reason;
  key.steps = steps;
  KeepEpisodesAndEnergy(patch_width_m);
}

void SceneRecorder::KeepEpisodesAndEnergy(double patch_width_m) {
  const VehicleContact& contact = scene_.contact();
  out_.contacts = contact.episodes();
  for (core::ContactEpisode& ep : out_.contacts) {
    if (ep.applied) ep.damage_length_m += patch_width_m;
    // The struck car's delta-V up to the episode's common velocity, else its end.
    const bool sticks = contact.reached_common_velocity() &&
                        contact.common_velocity_t_s() >= ep.start_s &&
                        contact.common_velocity_t_s() <= ep.end_s;
    const double until_s = sticks ? contact.common_velocity_t_s() : ep.end_s;
    ep.target_delta_v_mps = std::hypot(VelocityAt(inertial_v_, out_.sample_hz, until_s, 2) -
                                           VelocityAt(inertial_v_, out_.sample_hz, ep.start_s, 2),
                                       VelocityAt(inertial_v_, out_.sample_hz, until_s, 3) -
                                           VelocityAt(inertial_v_, out_.sample_hz, ep.start_s, 3));
  }
  // The energy budget: the contact's work is measured; the tires', the ground's and the
  // suspensions' (with the bodies' height and their springs) close it together.
  core::EnergyBudget e;
  e.kinetic_before_J = kinetic_start_J_;
  e.kinetic_after_J = KineticEnergy_J();
  const ContactReading& r = contact.reading();
  e.stored_J = r.state != core::ContactState::kOpen
                   ? contact.law().StoredEnergy_J(r.overlap_m, r.normal_force_N)
                   : 0.0;
  e.contact_J = contact.work_J() - e.stored_J;
  e.tires_J = e.kinetic_before_J - e.kinetic_after_J - e.contact_J - e.stored_J;
  e.closed_by_remainder = true;
  out_.energy = e;
}

double SceneRecorder::KineticEnergy_J() const {
  double energy_J = 0.0;
  for (const SceneVehicle* v : {&scene_.bullet(), &scene_.target()}) {
    const btRigidBody& b = v->body();
    const btVector3 w = b.getAngularVelocity();
    const btVector3 iw = b.getInvInertiaTensorWorld().inverse() * w;
    energy_J += 0.5 * b.getLinearVelocity().length2() / b.getInvMass() + 0.5 * w.dot(iw);
  }
  return energy_J;
}

}  // namespace sideswipe::scenes
