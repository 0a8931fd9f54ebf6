// The impulse model's run (see impulse_model.h).
#include "analytic/impulse_model.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/body_velocity.h"

namespace sideswipe::analytic {
namespace {

ImpulseBody BodyOf(const core::VehicleParams& vehicle, const PlanarBodyState& state) {
  ImpulseBody b;
  b.mass_kg = vehicle.mass_kg;
  b.yaw_inertia_kgm2 = vehicle.yaw_inertia_kgm2;
  b.cg_m = {state.x_m, state.y_m};
  b.velocity_mps = core::BodyToInertial(state.psi_rad, state.u_mps, state.v_mps);
  b.yaw_rate_radps = state.r_radps;
  return b;
}

PlanarBodyState WithVelocity(PlanarBodyState state, const ImpulseVelocity& after) {
  const core::PlanarVector body =
      core::InertialToBody(state.psi_rad, after.velocity_mps.x, after.velocity_mps.y);
  state.u_mps = body.x;
  state.v_mps = body.y;
  state.r_radps = after.yaw_rate_radps;
  return state;
}

void SetPreImpact(core::VehicleSample& s, const PlanarBodyState& b) {
  s.u_mps = b.u_mps;
  s.v_mps = b.v_mps;
  s.r_radps = b.r_radps;
  s.ax_mps2 = s.ay_mps2 = s.yaw_accel_radps2 = 0.0;
  s.front_axle_force_N = s.rear_axle_force_N = 0.0;
  s.front_axle = s.rear_axle = core::AxleState::kGrip;
}

double SpeedChange_mps(const ImpulseBody& before, const ImpulseVelocity& after) {
  return std::hypot(after.velocity_mps.x - before.velocity_mps.x,
                    after.velocity_mps.y - before.velocity_mps.y);
}

double KineticEnergy_J(const ImpulseBody& b) {
  return 0.5 * b.mass_kg *
             (b.velocity_mps.x * b.velocity_mps.x + b.velocity_mps.y * b.velocity_mps.y) +
         0.5 * b.yaw_inertia_kgm2 * b.yaw_rate_radps * b.yaw_rate_radps;
}

/// |velocity of the striking corner relative to the target's material point there| [m/s].
double ClosingSpeed_mps(const ImpulseProblem& p) {
  auto point_velocity = [&p](const ImpulseBody& b) {
    // V + r x (P - CG) in the plane: r * (-(P_y - CG_y), P_x - CG_x).
    return core::PlanarVector{b.velocity_mps.x - b.yaw_rate_radps * (p.centre_m.y - b.cg_m.y),
                              b.velocity_mps.y + b.yaw_rate_radps * (p.centre_m.x - b.cg_m.x)};
  };
  const core::PlanarVector vb = point_velocity(p.bullet), vt = point_velocity(p.target);
  return std::hypot(vb.x - vt.x, vb.y - vt.y);
}

}  // namespace

ImpulseProblem ImpulseProblemAtFirstContact(const core::Scenario& scenario, ImpactSetup* setup) {
  const ImpactSetup placed = PlaceVehicles(scenario);
  if (setup) *setup = placed;
  return ImpulseProblemAt(scenario, placed);
}

ImpulseProblem ImpulseProblemAt(const core::Scenario& scenario, const ImpactSetup& placed) {
  ImpulseProblem p;
  p.bullet = BodyOf(scenario.bullet, placed.bullet);
  p.target = BodyOf(scenario.target, placed.target);
  const core::PlanarVector corner = core::BodyToInertial(
      placed.bullet.psi_rad, placed.geometry.corner_x_m, placed.geometry.corner_y_m);
  p.centre_m = {placed.bullet.x_m + corner.x, placed.bullet.y_m + corner.y};
  // The struck side's inward normal is (0, sigma) in the target frame (contact_geometry.h).
  p.normal = core::BodyToInertial(placed.target.psi_rad, 0.0, placed.geometry.sigma);
  p.restitution = scenario.impulse.restitution;
  p.mode = scenario.impulse.ratio_mode == core::ImpulseParams::RatioMode::kSticking
               ? ImpulseRatioMode::kSticking
               : ImpulseRatioMode::kSliding;
  p.mu = scenario.impulse.Mu(scenario.contact.mu_slide);
  return p;
}

void SimulateImpulseInto(const core::Scenario& scenario, const PlanarOptions& options,
                         core::Trajectory& out) {
  SimulateImpulseFromInto(scenario, PlaceVehicles(scenario), options, out);
}

void SimulateImpulseFromInto(const core::Scenario& scenario, const ImpactSetup& start,
                             const PlanarOptions& options, core::Trajectory& out) {
  ImpactSetup setup = start;
  const ImpulseProblem problem = ImpulseProblemAt(scenario, setup);
  const ImpulseSolution solution = SolveImpulse(problem);
  const PlanarBodyState bullet_before = setup.bullet, target_before = setup.target;
  setup.bullet = WithVelocity(setup.bullet, solution.bullet);
  setup.target = WithVelocity(setup.target, solution.target);
  SimulatePlanarFreeInto(scenario, setup, options, out);
  if (!out.samples.empty()) {
    SetPreImpact(out.samples.front().bullet, bullet_before);
    SetPreImpact(out.samples.front().target, target_before);
    out.samples.front().contact = core::ContactSample{};
  }
  out.events.insert(out.events.begin(), core::Event{0.0, "impulse"});
  char detail[240];
  std::snprintf(detail, sizeof detail,
                "impulse: P_n %.1f N s, P_t/P_n %.3f (%s; sticking needs %.3f), energy lost %.0f J",
                solution.normal_impulse_Ns, solution.ratio,
                solution.sticks ? "sticks" : "slides at mu", solution.sticking_ratio,
                solution.energy_loss_J);
  out.events.insert(out.events.begin() + 1, core::Event{0.0, detail});
  // delta-V is the impulse's: the key instants carry it as the summary's delta-V (at t = 0).
  out.key.reached_common_velocity = true;
  out.key.common_velocity_t_s = 0.0;
  out.key.target_delta_v_common_mps = SpeedChange_mps(problem.target, solution.target);
  out.key.bullet_delta_v_common_mps = SpeedChange_mps(problem.bullet, solution.bullet);
  out.key.min_position_m = out.key.max_position_m = 0.0;
  out.key.peak_normal_force_N = 0.0;
  out.key.peak_overlap_m = 0.0;
  out.has_pulse = false;
  out.model = "impulse";
  // The energy budget from before the impulse: the impulse's loss is the contact's, and its one
  // episode is the instant t = 0 with the impulse on the struck car.
  if (out.energy) {
    const double before_J = KineticEnergy_J(problem.bullet) + KineticEnergy_J(problem.target);
    out.energy->contact_J += before_J - out.energy->kinetic_before_J;
    out.energy->kinetic_before_J = before_J;
  }
  core::ContactEpisode episode;
  episode.ended = true;
  episode.corner = std::string("bullet ") + (setup.geometry.corner_y_m > 0.0 ? "right " : "left ") +
                   (setup.geometry.corner_x_m > 0.0 ? "front" : "rear");
  episode.side = std::string("target ") + (setup.geometry.sigma > 0.0 ? "left" : "right");
  episode.damage_length_m = 0.0;  // no sliding: the impulse model gives no damage length
  episode.impulse_Ns = {
      problem.target.mass_kg * (solution.target.velocity_mps.x - problem.target.velocity_mps.x),
      problem.target.mass_kg * (solution.target.velocity_mps.y - problem.target.velocity_mps.y)};
  episode.closing_speed_mps = ClosingSpeed_mps(problem);
  episode.target_delta_v_mps = out.key.target_delta_v_common_mps;
  out.contacts.insert(out.contacts.begin(), episode);
}

}  // namespace sideswipe::analytic
