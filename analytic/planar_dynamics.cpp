// Planar model right-hand side and event functions: see planar_dynamics.h.
#include "analytic/planar_dynamics.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/body_velocity.h"
#include "core/errors.h"
#include "core/units.h"

namespace sideswipe::analytic {
namespace {

/// The contact-law effects the crush contact would need a law for: refused (it has its own).
void RefuseContactLawEffects(const core::Scenario& scenario) {
  const core::EffectsParams& e = scenario.effects;
  if (!e.ContactLawOn()) return;
  const auto [key, value] =
      e.DampingOn()       ? std::pair{"contact_damping_N_s_per_m", e.contact_damping_N_s_per_m}
      : e.ProgressiveOn() ? std::pair{"progressive_stiffness_N_per_m2", e.progressive_k2_N_per_m2}
                          : std::pair{"ku_over_k", e.hysteresis_ku_over_k};
  throw core::InputError(scenario.source_file + ": effects." + key, std::to_string(value),
                         "0 (off) with the crush contact, whose force law is its own");
}

}  // namespace

PlanarDynamics::PlanarDynamics(const core::Scenario& scenario, const ContactPairGeometry& geometry,
                               ContactModel model)
    : axle_model_{AxleModel::FromVehicle(scenario.bullet, ExtraForces::AxleMu(scenario)),
                  AxleModel::FromVehicle(scenario.target, ExtraForces::AxleMu(scenario))},
      geometry_(geometry),
      friction_(scenario.contact.mu_slide),
      contact_law_(ContactLaw::Of(scenario.contact.law, scenario.effects)),
      effects_(scenario.effects),
      extra_(scenario, geometry) {
  if (model == ContactModel::kSmac) {
    RefuseContactLawEffects(scenario);
    smac_ = std::make_unique<SmacContact>(scenario, geometry);
  }
  const core::VehicleParams* vehicles[2] = {&scenario.bullet, &scenario.target};
  if (effects_.BodyRollOn() && effects_.SprungOn()) {
    throw core::InputError(scenario.source_file + ": effects.sprung_frequency_hz",
                           std::to_string(effects_.sprung_frequency_hz) + " Hz",
                           "0 (off) with effects.body_roll, the other model of the body's give on "
                           "its wheels (docs/body-roll.md)");
  }
  for (int v = 0; v < 2; ++v) {
    if (effects_.BodyRollOn()) {
      const std::string key = std::string(v == 0 ? "bullet" : "target") + "_ride_frequency_hz";
      roll_[v] =
          BodyRollModel::Of(*vehicles[v], scenario.suspension.ride[v], scenario.suspension,
                            scenario.source_file + ": suspension.ride_frequency_hz (" + key + ")");
    }
    rolling_limit_N_[v] =
        effects_.rolling_resistance_c_rr * vehicles[v]->mass_kg * core::units::kG_mps2;
    if (effects_.SprungOn()) {
      sprung_[v] = SprungMassModel::Of(vehicles[v]->mass_kg, effects_.sprung_frequency_hz,
                                       effects_.sprung_damping_ratio);
    }
  }
}

ContactFrames PlanarDynamics::Frames(const PlanarState& state) const {
  ContactFrames f;
  if (effects_.SprungOn()) {
    f.bullet = ContactBody(state, 0);
    f.target = ContactBody(state, 1);
    f.offset_m = {state[kRigidStateSize], state[kRigidStateSize + 2]};
    return f;
  }
  f.bullet = Body(state, 0);
  f.target = Body(state, 1);
  if (!effects_.BodyRollOn()) return f;
  const double phi[2] = {state[kRigidStateSize], state[kRigidStateSize + 2]};
  const double phi_rate[2] = {state[kRigidStateSize + 1], state[kRigidStateSize + 3]};
  f.height = ContactHeightOf(roll_[0], roll_[1], geometry_.corner_y_m,
                             -geometry_.sigma * geometry_.half_width_m, phi[0], phi[1]);
  // The striking corner's and the struck side's roll axes at their x (the target's at its CG).
  const double axis_m[2] = {roll_[0].RollCentreAt_m(geometry_.corner_x_m),
                            roll_[1].RollCentreAt_m(0.0)};
  PlanarBodyState* body[2] = {&f.bullet, &f.target};
  for (int v = 0; v < 2; ++v) {
    const double lever_m = f.height.height_m - axis_m[v];
    const double e = lever_m * std::sin(phi[v]);
    f.roll_arm_m[v] = lever_m * std::cos(phi[v]);
    const double e_rate = f.roll_arm_m[v] * phi_rate[v];
    PlanarBodyState& b = *body[v];
    b.x_m -= std::sin(b.psi_rad) * e;
    b.y_m += std::cos(b.psi_rad) * e;
    b.u_mps -= b.r_radps * e;
    b.v_mps += e_rate;
    f.offset_m[v] = e;
  }
  return f;
}

void PlanarDynamics::CommitStep(const PlanarState& state) {
  const ContactFrames f = Frames(state);
  if (smac_) {
    smac_->Commit(f.bullet, f.target);
  } else if (contact_law_.HasMemory()) {
    contact_law_.Commit(ComputeContactKinematics(geometry_, f.bullet, f.target).overlap_m);
  }
}

void PlanarDynamics::Respond(const PlanarState& state, const PlanarMode& mode,
                             const ContactFrames& frames, const ContactKinematics& kin,
                             double normal_N, double tangent_N,
                             std::array<VehicleResponse, 2>& out) const {
  const ContactPairGeometry& g = geometry_;
  // Target: force (tangent, sigma*normal) at P = (p_x, P_y); Mz = px*Fy - py*Fx.
  BodyWrench on_target;
  on_target.fx_N = tangent_N;
  on_target.fy_N = g.sigma * normal_N;
  on_target.mz_Nm = kin.p_x_m * on_target.fy_N - kin.contact_point_y_m * on_target.fx_N;
  // Bullet: -R(theta)^T (Fx, Fy) at the corner (paper eq. 3 read as Newton's third law).
  BodyWrench on_bullet;
  TargetToBulletForce(kin.cos_theta, kin.sin_theta, on_target.fx_N, on_target.fy_N, on_bullet.fx_N,
                      on_bullet.fy_N);
  on_bullet.mz_Nm = g.corner_x_m * on_bullet.fy_N - g.corner_y_m * on_bullet.fx_N;
  RespondToWrenches(state, mode, frames, on_bullet, on_target, out);
}

void PlanarDynamics::RespondToWrenches(const PlanarState& state, const PlanarMode& mode,
                                       const ContactFrames& frames, const BodyWrench& on_bullet,
                                       const BodyWrench& on_target,
                                       std::array<VehicleResponse, 2>& out) const {
  BodyWrench bullet_total = on_bullet, target_total = on_target;  // + generic terms, truths
  extra_.AddBodyWrenches(Body(state, 0), Body(state, 1), bullet_total, target_total);
  // Body roll: the contact's body-y force acts at the contact height (body_roll.h).
  out[0] = SolveVehicle(0, state, mode, bullet_total, frames.offset_m[0],
                        on_bullet.fy_N * frames.roll_arm_m[0]);
  out[1] = SolveVehicle(1, state, mode, target_total, frames.offset_m[1],
                        on_target.fy_N * frames.roll_arm_m[1]);
}

VehicleResponse PlanarDynamics::SolveVehicle(int v, const PlanarState& state,
                                             const PlanarMode& mode, const BodyWrench& w,
                                             double offset_m, double contact_roll_Nm) const {
  const int o = 6 * v;
  const double u = state[o + 3], vl = state[o + 4], r = state[o + 5];
  const AxleModel& am = axle_model_[v];
  VehicleResponse out;
  const bool sprung = effects_.SprungOn();
  double e = 0.0, e_rate = 0.0;
  if (effects_.BodyRollOn()) {
    // Table 1 on the roll axis' point with the roll equation eliminated (body_roll.h).
    const BodyRollModel& rm = roll_[v];
    const double phi = state[kRigidStateSize + 2 * v],
                 phi_rate = state[kRigidStateSize + 2 * v + 1];
    const RollCoupling c = CoupleRoll(rm, phi, phi_rate, w.fy_N, contact_roll_Nm);
    AxleModel axis = am;
    axis.mass_kg = c.effective_mass_kg;
    // The contact moment is about the contact frame; about the axis point it gains -e*F_x.
    const BodyWrench on_axis{w.fx_N, c.lateral_force_N, w.mz_Nm - offset_m * w.fx_N};
    static_cast<AxleResponse&>(out) =
        SolveAxleForces(axis, mode.axle[v][0], mode.axle[v][1], on_axis, u, r);
    out.e_ddot_mps2 = c.RollAcceleration(out.ay_mps2, rm.AxisInertia_kgm2());
    // The CG moves along body y by h sin(phi): its rate enters the longitudinal balance.
    e_rate = rm.Arm_m() * std::cos(phi) * phi_rate;
    out.ax_mps2 = (w.fx_N + 2.0 * am.mass_kg * r * e_rate) / am.mass_kg;
  } else if (!sprung) {
    static_cast<AxleResponse&>(out) =
        SolveAxleForces(am, mode.axle[v][0], mode.axle[v][1], w, u, r);
  } else {
    // Wheels: Table 1 with the unsprung mass under the suspension force; limits from total weight.
    const SprungMassModel& sm = sprung_[v];
    e = state[kRigidStateSize + 2 * v];
    e_rate = state[kRigidStateSize + 2 * v + 1];
    const double suspension_N = sm.Force_N(e, e_rate);
    AxleModel wheels = am;
    wheels.mass_kg = sm.unsprung_kg;
    // The contact moment is about the body CG; about the wheels' reference it gains -e*F_x.
    const BodyWrench on_wheels{w.fx_N, suspension_N, w.mz_Nm - offset_m * w.fx_N};
    static_cast<AxleResponse&>(out) =
        SolveAxleForces(wheels, mode.axle[v][0], mode.axle[v][1], on_wheels, u, r);
    out.ax_mps2 = (w.fx_N + 2.0 * sm.sprung_kg * r * e_rate) / am.mass_kg;
    out.e_ddot_mps2 = (w.fy_N - suspension_N) / sm.sprung_kg - out.v_dot_mps2 - (u - r * e) * r;
  }
  switch (mode.roll[v]) {
    case RollMode::kRest:
      // Static: whatever holds du/dt = 0 (checked against c_rr*W by the kBulletRoll+v event).
      out.rolling_force_N = am.mass_kg * (-vl * r - out.ax_mps2);
      out.ax_mps2 = -vl * r;
      break;
    case RollMode::kForward:
    case RollMode::kBackward:
      out.rolling_force_N = RollingForce_N(mode.roll[v], rolling_limit_N_[v]);
      out.ax_mps2 += out.rolling_force_N / am.mass_kg;
      break;
    case RollMode::kFree:
      break;
  }
  out.u_dot_mps2 = out.ax_mps2 + vl * r;
  if (sprung) {
    // Accelerometer on the body: body velocity (u - r*e, v + de/dt) in the rotating frame.
    out.ax_mps2 = out.u_dot_mps2 - out.r_dot_radps2 * e - r * e_rate - (vl + e_rate) * r;
    out.ay_mps2 = out.v_dot_mps2 + out.e_ddot_mps2 + (u - r * e) * r;
  }
  return out;
}

PlanarEvaluation PlanarDynamics::Evaluate(const PlanarState& state, const PlanarMode& mode) const {
  if (smac_) return EvaluateSmac(state, mode);
  PlanarEvaluation e;
  const ContactFrames frames = Frames(state);
  const PlanarBodyState& bullet = frames.bullet;
  const PlanarBodyState& target = frames.target;
  e.height = frames.height;
  const HeadingTrig trig = HeadingTrig::Of(bullet.psi_rad, target.psi_rad);
  e.kin = ComputeContactKinematics(geometry_, bullet, target, trig);
  const bool active = IsActive(mode.contact);
  if (active || mode.contact == ContactMode::kOpen) {
    e.raw_normal_N = contact_law_.Force_N(e.kin.overlap_m, e.kin.overlap_rate_mps, mode.unloading);
  }
  if (active) e.normal_N = std::max(e.raw_normal_N, 0.0);
  if (active)
    e.normal_N =
        std::max(e.normal_N + extra_.NormalExtra_N(bullet, target, e.kin, e.normal_N), 0.0);

  switch (mode.contact) {
    case ContactMode::kSlidePositive:
      e.tangent_N = friction_.SlidingForce_N(e.normal_N, +1);
      break;
    case ContactMode::kSlideNegative:
      e.tangent_N = friction_.SlidingForce_N(e.normal_N, -1);
      break;
    case ContactMode::kStuck: {
      // The response is affine in the tangential force: find the force that makes dv_t/dt = 0.
      std::array<VehicleResponse, 2> r0, r1;
      Respond(state, mode, frames, e.kin, e.normal_N, 0.0, r0);
      Respond(state, mode, frames, e.kin, e.normal_N, 1.0, r1);
      auto rate = [&](const std::array<VehicleResponse, 2>& r) {
        return TangentialSlipRate(geometry_, e.kin, bullet, target,
                                  {r[0].ax_mps2, r[0].ay_mps2, r[0].r_dot_radps2},
                                  {r[1].ax_mps2, r[1].ay_mps2, r[1].r_dot_radps2});
      };
      const double rate0 = rate(r0);
      const double slope = rate(r1) - rate0;
      e.tangent_N = slope != 0.0 ? -rate0 / slope : 0.0;
      break;
    }
    case ContactMode::kOpen:
    case ContactMode::kEnded:
      break;
  }
  if (active && mode.contact != ContactMode::kStuck) {  // generic terms, truth friction law
    e.tangent_N += extra_.TangentExtra_N(bullet, target, e.kin, e.normal_N, e.tangent_N);
  }
  Respond(state, mode, frames, e.kin, e.normal_N, e.tangent_N, e.vehicle);
  e.contact_position_m = e.kin.p_x_m;
  e.contact_overlap_m = e.kin.overlap_m;
  FinishVehicles(state, mode, trig, e);

  switch (mode.contact) {
    case ContactMode::kSlidePositive:
      e.event[kFriction] = e.kin.tangential_slip_mps;
      break;
    case ContactMode::kSlideNegative:
      e.event[kFriction] = -e.kin.tangential_slip_mps;
      break;
    case ContactMode::kStuck:
      e.event[kFriction] = friction_.StickMargin_N(e.normal_N, e.tangent_N);
      break;
    default:
      e.event[kFriction] = 1.0;
  }
  if (active) {
    e.event[kActivation] = e.raw_normal_N;
  } else if (mode.contact == ContactMode::kOpen) {
    e.event[kActivation] = e.kin.overlap_m > 0.0 ? -e.raw_normal_N : -e.kin.overlap_m;
  } else {
    e.event[kActivation] = 1.0;
  }
  e.event[kSideEnds] =
      mode.contact == ContactMode::kEnded
          ? 1.0
          : std::min(geometry_.side_front_x_m - e.kin.p_x_m, e.kin.p_x_m - geometry_.side_rear_x_m);
  e.event[kOverlapPeak] = !contact_law_.Hysteresis() || !active ? 1.0
                          : mode.unloading ? contact_law_.max_overlap_m() - e.kin.overlap_m
                                           : e.kin.overlap_rate_mps;
  return e;
}

void PlanarDynamics::FinishVehicles(const PlanarState& state, const PlanarMode& mode,
                                    const HeadingTrig& trig, PlanarEvaluation& e) const {
  for (int v = 0; v < 2; ++v) {
    const int o = 6 * v;
    const double u = state[o + 3], vl = state[o + 4], r = state[o + 5];
    const double c = v == 0 ? trig.cos_bullet : trig.cos_target;
    const double s = v == 0 ? trig.sin_bullet : trig.sin_target;
    const VehicleResponse& resp = e.vehicle[v];
    const core::PlanarVector velocity = core::BodyToInertial(c, s, u, vl);
    e.derivative[o + 0] = velocity.x;
    e.derivative[o + 1] = velocity.y;
    e.derivative[o + 2] = r;
    e.derivative[o + 3] = resp.u_dot_mps2;
    e.derivative[o + 4] = resp.v_dot_mps2;
    e.derivative[o + 5] = resp.r_dot_radps2;
    e.derivative[kRigidStateSize + 2 * v] = state[kRigidStateSize + 2 * v + 1];
    e.derivative[kRigidStateSize + 2 * v + 1] = resp.e_ddot_mps2;
    double& roll_event = e.event[kBulletRoll + v];
    switch (mode.roll[v]) {
      case RollMode::kForward:
        roll_event = u;
        break;
      case RollMode::kBackward:
        roll_event = -u;
        break;
      case RollMode::kRest:
        roll_event = rolling_limit_N_[v] - std::abs(resp.rolling_force_N);
        break;
      case RollMode::kFree:
        roll_event = 1.0;
        break;
    }
    const AxleModel& am = axle_model_[v];
    const double axle_velocity[2] = {vl + r * am.a_m, vl - r * am.b_m};
    const double axle_force[2] = {resp.front_force_N, resp.rear_force_N};
    const double axle_limit[2] = {am.front_limit_N, am.rear_limit_N};
    for (int a = 0; a < 2; ++a) {
      double& g = e.event[2 * v + a];
      if (am.TiresOff()) {
        g = 1.0;
      } else if (mode.axle[v][a] == AxleMode::kGrip) {
        g = axle_limit[a] - std::abs(axle_force[a]);
      } else {
        g = -SlipSign(mode.axle[v][a]) * axle_velocity[a];
      }
    }
  }
}

PlanarEvaluation PlanarDynamics::EvaluateSmac(const PlanarState& state,
                                              const PlanarMode& mode) const {
  PlanarEvaluation e;
  const ContactFrames frames = Frames(state);
  const PlanarBodyState& bullet = frames.bullet;
  const PlanarBodyState& target = frames.target;
  e.height = frames.height;
  const HeadingTrig trig = HeadingTrig::Of(bullet.psi_rad, target.psi_rad);
  e.kin = ComputeContactKinematics(geometry_, bullet, target, trig);
  const bool active = IsActive(mode.contact);
  SmacForces f;
  if (active || mode.contact == ContactMode::kOpen) f = smac_->Evaluate(bullet, target, trig);
  BodyWrench on_bullet, on_target;
  if (active) {
    on_bullet = f.on_bullet;
    on_target = f.on_target;
    e.normal_N = f.normal_N;
    e.tangent_N = f.tangent_N;
    e.raw_normal_N = f.normal_N;
  }
  e.contact_position_m = f.loaded_rays > 0 ? f.position_m : e.kin.p_x_m;
  e.contact_overlap_m = f.max_overlap_m;
  RespondToWrenches(state, mode, frames, on_bullet, on_target, e.vehicle);
  FinishVehicles(state, mode, trig, e);

  // Sliding speed at the interface (before any ray loads: the striking corner's).
  const double slip = f.loaded_rays > 0 ? f.slip_mps : e.kin.tangential_slip_mps;
  const double zetav = smac_->params().zetav_mps;
  switch (mode.contact) {
    case ContactMode::kSlidePositive:
    case ContactMode::kSlideNegative:
      e.event[kFriction] = std::abs(slip) - zetav;
      break;
    case ContactMode::kStuck:
      e.event[kFriction] = zetav - std::abs(slip);
      break;
    default:
      e.event[kFriction] = 1.0;
  }
  if (active) {
    e.event[kActivation] = f.has_measure ? f.activation_m : -1.0;
  } else if (mode.contact == ContactMode::kOpen) {
    e.event[kActivation] = f.has_measure ? -f.activation_m : 1.0;
  } else {
    e.event[kActivation] = 1.0;
  }
  e.event[kSideEnds] = 1.0;  // the rays follow the outlines round the side's ends
  e.event[kOverlapPeak] = 1.0;
  return e;
}

}  // namespace sideswipe::analytic
