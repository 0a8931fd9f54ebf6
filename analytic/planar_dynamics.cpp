// Planar model right-hand side and event functions: see planar_dynamics.h.
#include "analytic/planar_dynamics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "core/body_velocity.h"
#include "core/errors.h"
#include "core/units.h"

namespace sideswipe::analytic {
namespace {

constexpr int kStickSecantSteps = 4;                // stick solve refinement with driver inputs
constexpr double kStickRateTolerance_mps2 = 1e-12;  // relative tangential acceleration "zero"
/// Below this axle speed a sliding axle's direction is the car's travel (no velocity to follow).
constexpr double kSlideDirectionSpeed_mps = 1e-9;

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

/// The response at tangential force `tangent_N` of a vehicle whose response is affine in it, from
/// its responses at 0 and 1 N: each force and acceleration moves along the line through them;
/// what the tangential force does not move (loads, limits, the driver-input events) is r0's.
BodyWrench Sum(const BodyWrench& a, const BodyWrench& b) {
  return {a.fx_N + b.fx_N, a.fy_N + b.fy_N, a.mz_Nm + b.mz_Nm};
}

VehicleResponse AffineResponse(const VehicleResponse& r0, const VehicleResponse& r1,
                               double tangent_N) {
  auto at = [tangent_N](double y0, double y1) { return y0 + tangent_N * (y1 - y0); };
  VehicleResponse r = r0;
  r.ax_mps2 = at(r0.ax_mps2, r1.ax_mps2);
  r.ay_mps2 = at(r0.ay_mps2, r1.ay_mps2);
  r.v_dot_mps2 = at(r0.v_dot_mps2, r1.v_dot_mps2);
  r.r_dot_radps2 = at(r0.r_dot_radps2, r1.r_dot_radps2);
  r.front_force_N = at(r0.front_force_N, r1.front_force_N);
  r.rear_force_N = at(r0.rear_force_N, r1.rear_force_N);
  r.u_dot_mps2 = at(r0.u_dot_mps2, r1.u_dot_mps2);
  r.e_ddot_mps2 = at(r0.e_ddot_mps2, r1.e_ddot_mps2);
  r.rolling_force_N = at(r0.rolling_force_N, r1.rolling_force_N);
  r.tire_x_force_N = at(r0.tire_x_force_N, r1.tire_x_force_N);
  r.contact_power_W = at(r0.contact_power_W, r1.contact_power_W);
  r.other_power_W = at(r0.other_power_W, r1.other_power_W);
  r.contact_fx_N = at(r0.contact_fx_N, r1.contact_fx_N);
  r.contact_fy_N = at(r0.contact_fy_N, r1.contact_fy_N);
  return r;
}

/// The brush tires replace the grip constraint; a second lateral tire law (the diagnosis' tire-law
/// terms, synth's cornering tires) would act beside them: refused.
void RefuseSecondTireLaw(const core::Scenario& scenario) {
  const core::EffectsParams& e = scenario.effects;
  if (e.CorneringOn()) {
    throw core::InputError(scenario.source_file + ": effects.cornering_coefficient_per_rad",
                           std::to_string(e.cornering_coefficient_per_rad),
                           "0 (off) with tires.model = \"brush\", which has its own cornering "
                           "stiffness (tires.cornering_coefficient_per_rad)");
  }
  for (const core::GenericTerm& t : e.terms) {
    if (!core::IsLawPlace(t.place) || t.place == core::TermPlace::kContactFriction) continue;
    throw core::InputError(scenario.source_file + ": effects." + core::PlaceKey(t.place),
                           "\"" + core::FormatTerms(e.terms, t.place) + "\"",
                           "no tire-law term with tires.model = \"brush\" (the brush law is the "
                           "tires' lateral law)");
  }
}

/// One axle's brush constants from the [tires] section and its static load (brush_tire.h).
BrushAxle BrushAxleOf(const core::TireParams& tires, double load_N) {
  BrushAxle b;
  b.cornering_N_per_rad = tires.cornering_coefficient_per_rad * load_N;
  b.relaxation_m = tires.relaxation_length_m;
  const double spring_N_per_m = b.cornering_N_per_rad / b.relaxation_m;
  const double axle_mass_kg = load_N / core::units::kG_mps2;
  b.damping_N_s_per_m =
      2.0 * tires.standstill_damping_ratio * std::sqrt(spring_N_per_m * axle_mass_kg);
  b.fade_speed_mps = tires.damping_fade_speed_mps;
  // The full-grip sliding deflection 3 mu N sigma / C (brush_tire.h), of which the floor is a
  // share.
  b.min_sliding_deflection_m =
      kSlidingFloorShare * 3.0 * tires.mu * load_N * b.relaxation_m / b.cornering_N_per_rad;
  return b;
}

}  // namespace

PlanarDynamics::PlanarDynamics(const core::Scenario& scenario, const ContactPairGeometry& geometry,
                               ContactModel model)
    : axle_model_{AxleModel::FromVehicle(scenario.bullet, ExtraForces::AxleMu(scenario, 0)),
                  AxleModel::FromVehicle(scenario.target, ExtraForces::AxleMu(scenario, 1))},
      geometry_(geometry),
      friction_(scenario.contact.mu_slide),
      contact_law_(ContactLaw::Of(scenario.contact.law, scenario.effects)),
      effects_(scenario.effects),
      extra_(scenario, geometry),
      driver_{scenario.bullet_driver, scenario.target_driver} {
  if (model == ContactModel::kSmac) {
    RefuseContactLawEffects(scenario);
    smac_ = std::make_unique<SmacContact>(scenario, geometry);
  }
  const core::VehicleParams* vehicles[2] = {&scenario.bullet, &scenario.target};
  outline_ = {VehicleOutline::Of(scenario.bullet), VehicleOutline::Of(scenario.target)};
  striking_corner_ = NearestCorner(outline_[0], geometry.corner_x_m, geometry.corner_y_m);
  brush_ = scenario.tires.Brush();
  if (brush_) {
    RefuseSecondTireLaw(scenario);
    for (int v = 0; v < 2; ++v) {
      const AxleLoads loads = StaticAxleLoads(axle_model_[v]);
      for (int a = 0; a < 2; ++a) {
        brush_axle_[v][a] = BrushAxleOf(scenario.tires, loads[a]);
      }
    }
  }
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
    // A coasting car in a run to rest rolls against the tires' rolling resistance (docs/tires.md);
    // the effect, when on, is the diagnosis' own and replaces it.
    const double c_rr = effects_.RollingOn() ? effects_.rolling_resistance_c_rr
                        : scenario.solver.run_to_rest && !driver_[v].Any()
                            ? scenario.tires.rolling_resistance
                            : 0.0;
    rolling_limit_N_[v] = c_rr * vehicles[v]->mass_kg * core::units::kG_mps2;
    if (effects_.SprungOn()) {
      sprung_[v] = SprungMassModel::Of(vehicles[v]->mass_kg, effects_.sprung_frequency_hz,
                                       effects_.sprung_damping_ratio);
    }
  }
  if (extra_.roll_terms() && !effects_.BodyRollOn()) {
    for (const core::GenericTerm& t : effects_.terms) {
      if (!core::IsRollPlace(t.place)) continue;
      throw core::InputError(scenario.source_file + ": effects." + core::PlaceKey(t.place),
                             "\"" + core::FormatTerms(effects_.terms, t.place) + "\"",
                             "effects.body_roll = true (a roll moment needs the body's roll)");
    }
  }
  if (effects_.BodyRollOn()) {
    unrolled_height_m_ = ContactHeightOf(roll_[0], roll_[1], geometry_.corner_y_m,
                                         -geometry_.sigma * geometry_.half_width_m, 0.0, 0.0)
                             .height_m;
  }
}

RollInputs PlanarDynamics::RollTermInputs(const PlanarState& state,
                                          const ContactFrames& frames) const {
  RollInputs in;
  if (!effects_.BodyRollOn()) return in;
  for (int v = 0; v < 2; ++v) {
    in.roll_rad[static_cast<std::size_t>(v)] = state[kRigidStateSize + 2 * v];
    in.roll_rate_radps[static_cast<std::size_t>(v)] = state[kRigidStateSize + 2 * v + 1];
  }
  in.height_change_m = frames.height.height_m - unrolled_height_m_;
  return in;
}

AxleLoads PlanarDynamics::AxleLoadsAt(int vehicle, const PlanarState& /*state*/,
                                      double tire_fx_N) const {
  const AxleModel& am = axle_model_[vehicle];
  return WithLongitudinalTransfer(StaticAxleLoads(am), am, tire_fx_N);
}

BrushAxleForces PlanarDynamics::BrushAxles(int v, const PlanarState& state, double t_s,
                                           const std::array<double, 2>& limit_N,
                                           const std::array<double, 2>& wheel_fx_N,
                                           const std::array<bool, 2>& sliding,
                                           const std::array<double, 2>& slide_fy_N) const {
  const int o = 6 * v;
  const double u = state[o + 3], vl = state[o + 4], r = state[o + 5];
  const AxleModel& am = axle_model_[v];
  const double axle_vy[2] = {vl + r * am.a_m, vl - r * am.b_m};
  const double steer_rad = driver_[v].SteerOn() ? driver_[v].Steer_rad(t_s) : 0.0;
  BrushAxleForces out;
  for (int a = 0; a < 2; ++a) {
    const double delta = a == 0 ? steer_rad : 0.0;
    const double c = std::cos(delta), s = std::sin(delta);
    // The axle's velocity in its wheels' frame (x along the wheel, y to its right).
    const double u_w = u * c + axle_vy[a] * s, v_w = -u * s + axle_vy[a] * c;
    const double y = state[DeflectionIndex(v, a)];
    if (sliding[a]) {
      // Locked wheels slide along their velocity (slide_fy_N, body frame); the tread relaxes
      // over one relaxation length of sliding travel.
      out.lateral[a] = {false, slide_fy_N[a]};
      out.fx_N += wheel_fx_N[a];
      out.deflection_rate_mps[a] =
          -(std::abs(u_w) + std::abs(v_w)) / brush_axle_[v][a].relaxation_m * y;
      continue;
    }
    const BrushResult b = EvaluateBrush(brush_axle_[v][a], y, u_w, v_w, limit_N[a]);
    out.lateral[a] = {false, wheel_fx_N[a] * s + b.force_N * c};
    out.fx_N += wheel_fx_N[a] * c - b.force_N * s;
    out.deflection_rate_mps[a] = b.deflection_rate_mps;
  }
  return out;
}

CornerTouch PlanarDynamics::NearestTouch(const PlanarState& state, const PlanarMode& mode) const {
  CornerMask skip{};
  // The striking corner counts once its contact model has let it go for good.
  skip[0][striking_corner_] = mode.contact != ContactMode::kEnded || striking_corner_always_out_;
  for (const SecondContact& sc : mode.second) {
    if (sc.active) skip[sc.corner_vehicle][sc.corner] = true;
  }
  const char* end_face = striking_corner_ < 2 ? "front" : "rear";
  return NearestCornerTouch(outline_, Body(state, 0), Body(state, 1), skip,
                            striking_corner_always_out_ ? "" : end_face, geometry_.sigma);
}

SecondContact PlanarDynamics::StartSecondContact(const CornerTouch& touch, const PlanarState& state,
                                                 const PlanarMode& mode, double t_s) const {
  static const char* kName[2] = {"bullet", "target"};
  const int owner = touch.vehicle, struck = 1 - touch.vehicle;
  const PlanarBodyState own = Body(state, owner), other = Body(state, struck);
  const core::PlanarVector c = outline_[owner].Corner(touch.corner);
  const core::PlanarVector r = core::BodyToInertial(own.psi_rad, c.x, c.y);
  const std::string side = NearestSide(outline_[struck], other, {own.x_m + r.x, own.y_m + r.y});
  std::ostringstream what;
  what << "a second contact at t = " << t_s << " s: the " << kName[owner] << "'s "
       << CornerName(touch.corner) << " corner enters the " << kName[struck] << "'s " << side;
  auto refuse = [&](const std::string& why) {
    const char* model = smac_                         ? "smac model"
                        : striking_corner_always_out_ ? "impulse model's run-out"
                                                      : "spring model";
    throw core::ModelError(std::string(model) + ": " + what.str() + "; " + why +
                           " (docs/model.md \"Contact episodes\"); the cars would pass through "
                           "each other, so the run stops");
  };
  if (side == "front" || side == "rear") {
    refuse(
        "a second contact applies the contact law at a corner against a left or right side, "
        "not a front or rear end");
  }
  if (striking_corner_always_out_) {
    refuse(
        "the impulse model has no contact force law to apply there; run --model spring or "
        "--model smac");
  }
  bool free_slot = false;
  for (const SecondContact& held : mode.second) free_slot = free_slot || !held.active;
  if (!free_slot) {
    refuse(std::to_string(kMaxSecondContacts) +
           " second contacts are already held, and more at once are not modelled");
  }
  SecondContact sc;
  sc.active = true;
  sc.corner_vehicle = owner;
  sc.corner = touch.corner;
  sc.geometry.corner_x_m = c.x;
  sc.geometry.corner_y_m = c.y;
  sc.geometry.sigma = side == "left" ? 1.0 : -1.0;
  sc.geometry.half_width_m = outline_[struck].half_width_m;
  sc.geometry.side_front_x_m = outline_[struck].front_x_m;
  sc.geometry.side_rear_x_m = outline_[struck].rear_x_m;
  return sc;
}

ContactKinematics PlanarDynamics::SecondKinematics(const PlanarState& state,
                                                   const SecondContact& second) const {
  const int owner = second.corner_vehicle;
  return ComputeContactKinematics(second.geometry, Body(state, owner), Body(state, 1 - owner));
}

void PlanarDynamics::AddSecondContact(const PlanarState& state, const PlanarMode& mode,
                                      ContactFrames& frames, PlanarEvaluation& e) const {
  for (int i = 0; i < kMaxSecondContacts; ++i) {
    e.event[kSecondContactEnds + i] = 1.0;
    if (mode.second[i].active) AddSecondContactIn(i, state, mode.second[i], frames, e);
  }
}

void PlanarDynamics::AddSecondContactIn(int slot, const PlanarState& state, const SecondContact& sc,
                                        ContactFrames& frames, PlanarEvaluation& e) const {
  const int owner = sc.corner_vehicle, struck = 1 - owner;
  const ContactKinematics kin = SecondKinematics(state, sc);
  const ContactPairGeometry& g = sc.geometry;
  e.second_kin[slot] = kin;
  // The scene's law on its loading curve (no memory, no first-pair effects or terms).
  const double normal_N =
      std::max(contact_law_.Force_N(kin.overlap_m, kin.overlap_rate_mps, false), 0.0);
  e.second_normal_N[slot] = normal_N;
  const double slip = std::clamp(kin.tangential_slip_mps / kSecondFrictionSpeed_mps, -1.0, 1.0);
  const double tangent_N = friction_.SlidingForce_N(normal_N, 1) * slip;
  // As the first pair: (tangent, sigma*normal) on the side's owner at P, the third law at the
  // corner.
  BodyWrench on_struck{tangent_N, g.sigma * normal_N, 0.0};
  on_struck.mz_Nm = kin.p_x_m * on_struck.fy_N - kin.contact_point_y_m * on_struck.fx_N;
  BodyWrench on_owner;
  TargetToBulletForce(kin.cos_theta, kin.sin_theta, on_struck.fx_N, on_struck.fy_N, on_owner.fx_N,
                      on_owner.fy_N);
  on_owner.mz_Nm = g.corner_x_m * on_owner.fy_N - g.corner_y_m * on_owner.fx_N;
  frames.second_on[struck] = Sum(frames.second_on[struck], on_struck);
  frames.second_on[owner] = Sum(frames.second_on[owner], on_owner);
  e.second_force_N[slot] =
      core::BodyToInertial(state[6 * struck + 2], on_struck.fx_N, on_struck.fy_N);
  e.event[kSecondContactEnds + slot] =
      std::min({kin.overlap_m, g.side_front_x_m - kin.p_x_m, kin.p_x_m - g.side_rear_x_m});
}

double PlanarDynamics::StrikingCornerClearance_m(const PlanarState& state) const {
  const PlanarBodyState bullet = Body(state, 0);
  const core::PlanarVector c = outline_[0].Corner(striking_corner_);
  const core::PlanarVector r = core::BodyToInertial(bullet.psi_rad, c.x, c.y);
  return Clearance_m(outline_[1], Body(state, 1), {bullet.x_m + r.x, bullet.y_m + r.y});
}

double PlanarDynamics::TireEnergy_J(const PlanarState& state) const {
  if (!brush_) return 0.0;
  double energy_J = 0.0;
  for (int v = 0; v < 2; ++v) {
    const double limit_N[2] = {axle_model_[v].front_limit_N, axle_model_[v].rear_limit_N};
    for (int a = 0; a < 2; ++a) {
      energy_J += BrushEnergy_J(brush_axle_[v][a], state[DeflectionIndex(v, a)], limit_N[a]);
    }
  }
  return energy_J;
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

void PlanarDynamics::Respond(const PlanarState& state, const PlanarMode& mode, double t_s,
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
  RespondToWrenches(state, mode, t_s, frames, on_bullet, on_target, out);
}

void PlanarDynamics::RespondToWrenches(const PlanarState& state, const PlanarMode& mode, double t_s,
                                       const ContactFrames& frames, const BodyWrench& on_bullet,
                                       const BodyWrench& on_target,
                                       std::array<VehicleResponse, 2>& out) const {
  // The first pair's wrenches, a second contact's, then the generic terms and truths.
  const BodyWrench contact_total[2] = {Sum(on_bullet, frames.second_on[0]),
                                       Sum(on_target, frames.second_on[1])};
  BodyWrench bullet_total = contact_total[0], target_total = contact_total[1];
  const RollInputs roll = RollTermInputs(state, frames);
  extra_.AddBodyWrenches(Body(state, 0), Body(state, 1), bullet_total, target_total, roll);
  // Body roll: the contact's body-y force acts at the contact height (body_roll.h), and the
  // generic terms' roll moments join it.
  double roll_Nm[2] = {on_bullet.fy_N * frames.roll_arm_m[0],
                       on_target.fy_N * frames.roll_arm_m[1]};
  if (extra_.roll_terms()) {
    for (int v = 0; v < 2; ++v) {
      roll_Nm[v] += extra_.RollMoment_Nm(v, Body(state, 0), Body(state, 1), on_target, roll);
    }
  }
  out[0] = SolveVehicle(0, state, mode, t_s, bullet_total, frames.offset_m[0], roll_Nm[0]);
  out[1] = SolveVehicle(1, state, mode, t_s, target_total, frames.offset_m[1], roll_Nm[1]);
  // The energy bookkeeping: each wrench's power on the twist of the body it acts on (the contact
  // on the frames the contact sees, the generic terms on the bodies they were evaluated on).
  const BodyWrench* first[2] = {&on_bullet, &on_target};
  const BodyWrench* total[2] = {&bullet_total, &target_total};
  const PlanarBodyState* contact_body[2] = {&frames.bullet, &frames.target};
  for (int v = 0; v < 2; ++v) {
    const BodyWrench& c = contact_total[v];
    const PlanarBodyState& b = *contact_body[v];
    out[v].contact_fx_N = first[v]->fx_N;
    out[v].contact_fy_N = first[v]->fy_N;
    out[v].contact_power_W = c.fx_N * b.u_mps + c.fy_N * b.v_mps + c.mz_Nm * b.r_radps;
    const PlanarBodyState rigid = Body(state, v);
    out[v].other_power_W = (total[v]->fx_N - c.fx_N) * rigid.u_mps +
                           (total[v]->fy_N - c.fy_N) * rigid.v_mps +
                           (total[v]->mz_Nm - c.mz_Nm) * rigid.r_radps;
  }
}

VehicleResponse PlanarDynamics::SolveVehicle(int v, const PlanarState& state,
                                             const PlanarMode& mode, double t_s,
                                             const BodyWrench& wrench, double offset_m,
                                             double contact_roll_Nm) const {
  if (DriverOn(v)) return SolveDrivenVehicle(v, state, mode, t_s, wrench);
  const int o = 6 * v;
  const double u = state[o + 3], vl = state[o + 4], r = state[o + 5];
  const AxleModel& am = axle_model_[v];
  VehicleResponse out;
  const bool sprung = effects_.SprungOn();
  double e = 0.0, e_rate = 0.0;
  // Brush tires: the axles' forces follow from the state; they join the wrench and replace the
  // grip solve's modes (every axle a known force).
  BrushAxleForces tire;
  BodyWrench w = wrench;
  if (brush_) {
    tire = BrushAxles(v, state, t_s, {am.front_limit_N, am.rear_limit_N}, {0.0, 0.0});
    w.fx_N += tire.fx_N;
    out.deflection_rate_mps = tire.deflection_rate_mps;
    out.tire_fx_N = tire.fx_N;
  }
  auto solve = [&](const AxleModel& model, const BodyWrench& on) {
    return brush_ ? SolveAxleForces(model, tire.lateral, on, u, r)
                  : SolveAxleForces(model, mode.axle[v][0], mode.axle[v][1], on, u, r);
  };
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
    static_cast<AxleResponse&>(out) = solve(axis, on_axis);
    out.e_ddot_mps2 = c.RollAcceleration(out.ay_mps2, rm.AxisInertia_kgm2());
    // The CG moves along body y by h sin(phi): its rate enters the longitudinal balance.
    e_rate = rm.Arm_m() * std::cos(phi) * phi_rate;
    out.ax_mps2 = (w.fx_N + 2.0 * am.mass_kg * r * e_rate) / am.mass_kg;
  } else if (!sprung) {
    static_cast<AxleResponse&>(out) = solve(am, w);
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
    static_cast<AxleResponse&>(out) = solve(wheels, on_wheels);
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
  out.tire_x_force_N =
      (brush_ ? tire.fx_N : 0.0) + (mode.roll[v] != RollMode::kFree ? out.rolling_force_N : 0.0);
  if (sprung) {
    // Accelerometer on the body: body velocity (u - r*e, v + de/dt) in the rotating frame.
    out.ax_mps2 = out.u_dot_mps2 - out.r_dot_radps2 * e - r * e_rate - (vl + e_rate) * r;
    out.ay_mps2 = out.v_dot_mps2 + out.e_ddot_mps2 + (u - r * e) * r;
  }
  return out;
}

VehicleResponse PlanarDynamics::SolveDrivenVehicle(int v, const PlanarState& state,
                                                   const PlanarMode& mode, double t_s,
                                                   const BodyWrench& w) const {
  const int o = 6 * v;
  const double u = state[o + 3], vl = state[o + 4], r = state[o + 5];
  const AxleModel& am = axle_model_[v];
  const core::DriverInputs& d = driver_[v];
  const double mu = am.mu_tire, m = am.mass_kg;
  const bool active = mode.driver_phase[v] == 1;
  // Demands: brakes as a deceleration shared between the axles, drive at the driven axle.
  const double brake_mps2 = active && !d.brakes_locked ? d.BrakeDemand_mps2(t_s) : 0.0;
  const double share_f =
      d.brake_front_share >= 0.0
          ? d.brake_front_share
          : std::clamp(
                (am.b_m + am.cg_height_m * brake_mps2 / core::units::kG_mps2) / (am.a_m + am.b_m),
                0.0, 1.0);
  const double infinite = std::numeric_limits<double>::infinity();
  const bool locked = active && d.brakes_locked;
  const std::array<double, 2> brake_N = {locked ? infinite : m * brake_mps2 * share_f,
                                         locked ? infinite : m * brake_mps2 * (1.0 - share_f)};
  std::array<double, 2> drive_N{0.0, 0.0};
  if (active) drive_N[static_cast<int>(d.driven_axle)] = d.DriveDemand_N(t_s);
  const double axle_vy[2] = {vl + r * am.a_m, vl - r * am.b_m};
  // The loads are affine in the total longitudinal tire force (AxleLoadsAt, the one place).
  const AxleLoads n0 = AxleLoadsAt(v, state, 0.0), n1 = AxleLoadsAt(v, state, 1.0);
  const double slope[2] = {n1.front_N - n0.front_N, n1.rear_N - n0.rear_N};
  auto load = [&](int a, double x_total) { return std::max(n0[a] + slope[a] * x_total, 0.0); };

  VehicleResponse out;
  std::array<double, 2> fx{0.0, 0.0}, slide_fy{0.0, 0.0};
  double x_total = 0.0;
  if (mode.tire[v][0] == TireMode::kHeld) {
    // At rest: the tires hold du/dt = 0; the brakes carry what the drive does not.
    x_total = -m * vl * r - w.fx_N;
    const double hold_N = x_total - drive_N[0] - drive_N[1];
    const double total_load = load(0, x_total) + load(1, x_total);
    const double hold_share_f = locked ? load(0, x_total) / total_load : share_f;
    const double hold[2] = {hold_N * hold_share_f, hold_N * (1.0 - hold_share_f)};
    double margin = infinite;
    for (int a = 0; a < 2; ++a) {
      fx[a] = hold[a] + drive_N[a];
      margin = std::min(
          {margin, brake_N[a] - std::abs(hold[a]), mu * load(a, x_total) - std::abs(fx[a])});
    }
    out.stop_event = margin;
    out.hold_force_N = hold_N;
  } else {
    // Moving: braked and rolling axles give their demand; sliding ones mu*N along their velocity,
    // N moved by the total force itself (solved in closed form).
    double known = 0.0, coefficient = 0.0;
    double cos_slide[2] = {0.0, 0.0}, sin_slide[2] = {0.0, 0.0};
    bool braking = false;
    for (int a = 0; a < 2; ++a) {
      const TireMode tm = mode.tire[v][a];
      if (tm == TireMode::kSliding) {
        const double speed = std::hypot(u, axle_vy[a]);
        cos_slide[a] = speed > kSlideDirectionSpeed_mps ? u / speed : mode.travel[v];
        sin_slide[a] = speed > kSlideDirectionSpeed_mps ? axle_vy[a] / speed : 0.0;
        known -= mu * n0[a] * cos_slide[a];
        coefficient -= mu * slope[a] * cos_slide[a];
        braking = true;
      } else {
        fx[a] = drive_N[a] - (tm == TireMode::kBraked ? mode.travel[v] * brake_N[a] : 0.0);
        known += fx[a];
        braking = braking || tm == TireMode::kBraked;
      }
    }
    x_total = known / (1.0 - coefficient);
    for (int a = 0; a < 2; ++a) {
      const double circle_N = mu * load(a, x_total);
      if (mode.tire[v][a] == TireMode::kSliding) {
        fx[a] = -circle_N * cos_slide[a];
        slide_fy[a] = -circle_N * sin_slide[a];
        out.tire_event[a] = d.brakes_locked ? 1.0 : brake_N[a] - circle_N * std::abs(cos_slide[a]);
      } else {
        out.tire_event[a] = mode.tire[v][a] == TireMode::kBraked && brake_N[a] > 0.0
                                ? circle_N - std::abs(fx[a])
                                : 1.0;
        fx[a] = std::clamp(fx[a], -circle_N, circle_N);  // a spinning or about-to-lock wheel
      }
    }
    x_total = fx[0] + fx[1];
    out.stop_event = braking ? mode.travel[v] * u : 1.0;
  }
  BodyWrench with_tires = w;
  const double loads[2] = {load(0, x_total), load(1, x_total)};
  const AxleModel circles =
      am.WithLimits(LateralLimit_N(mu, loads[0], fx[0]), LateralLimit_N(mu, loads[1], fx[1]));
  std::array<AxleLateral, 2> lateral;
  const double limit[2] = {circles.front_limit_N, circles.rear_limit_N};
  if (brush_) {
    // Brush tires: the lateral force of each rolling axle from its deflection within what the
    // friction circle leaves; a locked axle slides along its velocity as with Coulomb tires.
    const std::array<bool, 2> sliding = {mode.tire[v][0] == TireMode::kSliding,
                                         mode.tire[v][1] == TireMode::kSliding};
    const BrushAxleForces t =
        BrushAxles(v, state, t_s, {limit[0], limit[1]}, fx, sliding, slide_fy);
    lateral = t.lateral;
    with_tires.fx_N += t.fx_N;
    out.deflection_rate_mps = t.deflection_rate_mps;
    out.tire_fx_N = t.fx_N;
  } else {
    with_tires.fx_N += fx[0] + fx[1];
  }
  for (int a = 0; a < 2; ++a) {
    if (!brush_) {  // the brush law has set lateral[a]
      if (mode.tire[v][a] == TireMode::kSliding) {
        lateral[a] = {false, slide_fy[a]};
      } else if (circles.TiresOff()) {
        lateral[a] = {false, 0.0};
      } else {
        lateral[a].grip = mode.axle[v][a] == AxleMode::kGrip;
        lateral[a].force_N = lateral[a].grip ? 0.0 : SlipSign(mode.axle[v][a]) * limit[a];
      }
    }
    out.axle_fx_N[a] = fx[a];
    out.axle_load_N[a] = loads[a];
    out.lateral_limit_N[a] = limit[a];
  }
  static_cast<AxleResponse&>(out) = SolveAxleForces(circles, lateral, with_tires, u, r);
  if (mode.tire[v][0] == TireMode::kHeld) out.ax_mps2 = -vl * r;
  out.u_dot_mps2 = out.ax_mps2 + vl * r;
  out.rolling_force_N = fx[0] + fx[1];
  out.tire_x_force_N = brush_ ? out.tire_fx_N : out.rolling_force_N;
  return out;
}

PlanarEvaluation PlanarDynamics::Evaluate(const PlanarState& state, const PlanarMode& mode,
                                          double t_s) const {
  if (smac_) return EvaluateSmac(state, mode, t_s);
  PlanarEvaluation e;
  ContactFrames frames = Frames(state);
  AddSecondContact(state, mode, frames, e);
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
  bool affine_stick = false;  // e.vehicle already holds the response at the stick force
  const RollInputs roll = RollTermInputs(state, frames);
  if (active)
    e.normal_N =
        std::max(e.normal_N + extra_.NormalExtra_N(bullet, target, e.kin, e.normal_N, roll), 0.0);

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
      Respond(state, mode, t_s, frames, e.kin, e.normal_N, 0.0, r0);
      Respond(state, mode, t_s, frames, e.kin, e.normal_N, 1.0, r1);
      // Without driver inputs and extra terms it is affine exactly, so the response at the stick
      // force is the same combination of these two (no third solve).
      affine_stick = !DriverOn(0) && !DriverOn(1) && !extra_.any();
      auto rate = [&](const std::array<VehicleResponse, 2>& r) {
        return TangentialSlipRate(geometry_, e.kin, bullet, target,
                                  {r[0].ax_mps2, r[0].ay_mps2, r[0].r_dot_radps2},
                                  {r[1].ax_mps2, r[1].ay_mps2, r[1].r_dot_radps2});
      };
      const double rate0 = rate(r0);
      const double slope = rate(r1) - rate0;
      e.tangent_N = slope != 0.0 ? -rate0 / slope : 0.0;
      if (affine_stick) {
        for (int v = 0; v < 2; ++v) e.vehicle[v] = AffineResponse(r0[v], r1[v], e.tangent_N);
      }
      if (DriverOn(0) || DriverOn(1)) {
        // A held car's friction circle makes the response slightly non-affine: secant steps.
        double t_prev = 1.0, g_prev = rate(r1);
        for (int i = 0; i < kStickSecantSteps; ++i) {
          Respond(state, mode, t_s, frames, e.kin, e.normal_N, e.tangent_N, r0);
          const double g = rate(r0);
          if (std::abs(g) < kStickRateTolerance_mps2 || g == g_prev) break;
          const double next = e.tangent_N - g * (e.tangent_N - t_prev) / (g - g_prev);
          t_prev = e.tangent_N;
          g_prev = g;
          e.tangent_N = next;
        }
      }
      break;
    }
    case ContactMode::kOpen:
    case ContactMode::kEnded:
      break;
  }
  if (active && mode.contact != ContactMode::kStuck) {  // generic terms, truth friction law
    e.tangent_N += extra_.TangentExtra_N(bullet, target, e.kin, e.normal_N, e.tangent_N, roll);
  }
  if (!affine_stick) Respond(state, mode, t_s, frames, e.kin, e.normal_N, e.tangent_N, e.vehicle);
  e.contact_position_m = e.kin.p_x_m;
  e.contact_overlap_m = e.kin.overlap_m;
  FinishVehicles(state, mode, t_s, trig, e);

  switch (mode.contact) {
    case ContactMode::kSlidePositive:
      e.event[kFriction] = e.kin.tangential_slip_mps;
      break;
    case ContactMode::kSlideNegative:
      e.event[kFriction] = -e.kin.tangential_slip_mps;
      break;
    case ContactMode::kStuck:  // the friction-law terms scale the limit (generic_force_terms.h)
      e.event[kFriction] = friction_.StickMargin_N(
          e.normal_N * extra_.FrictionScale(bullet, target, e.kin, e.normal_N, e.tangent_N, roll),
          e.tangent_N);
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

void PlanarDynamics::FinishVehicles(const PlanarState& state, const PlanarMode& mode, double t_s,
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
    e.derivative[DeflectionIndex(v, 0)] = resp.deflection_rate_mps[0];
    e.derivative[DeflectionIndex(v, 1)] = resp.deflection_rate_mps[1];
    // The energy bookkeeping (docs/model.md "The energy budget"): the work the body does on each
    // group of forces is minus their power on it.
    const AxleModel& axles = axle_model_[v];
    const double tire_power_W = resp.tire_x_force_N * u +
                                resp.front_force_N * (vl + r * axles.a_m) +
                                resp.rear_force_N * (vl - r * axles.b_m);
    if (v == 0) {
      e.derivative[kContactWorkIndex] = 0.0;
      e.derivative[kTireWorkIndex] = 0.0;
      e.derivative[kOtherWorkIndex] = 0.0;
    }
    e.derivative[kContactWorkIndex] -= resp.contact_power_W;
    e.derivative[kTireWorkIndex] -= tire_power_W;
    e.derivative[kOtherWorkIndex] -= resp.other_power_W;
    if (v == 1) {
      const core::PlanarVector impulse_rate =
          core::BodyToInertial(c, s, resp.contact_fx_N, resp.contact_fy_N);
      e.derivative[kImpulseIndex] = impulse_rate.x;
      e.derivative[kImpulseIndex + 1] = impulse_rate.y;
    }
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
      if (brush_ || am.TiresOff() || mode.tire[v][a] == TireMode::kSliding) {
        // A sliding axle's lateral force follows its velocity, a brush axle's its deflection: no
        // grip or slip mode to switch.
        g = 1.0;
      } else if (mode.axle[v][a] == AxleMode::kGrip) {
        g = (DriverOn(v) ? resp.lateral_limit_N[a] : axle_limit[a]) - std::abs(axle_force[a]);
      } else {
        g = -SlipSign(mode.axle[v][a]) * axle_velocity[a];
      }
      e.event[kBulletFrontTire + 2 * v + a] = resp.tire_event[a];
    }
    e.event[kBulletStop + v] = resp.stop_event;
    if (v == 1) {
      // Second contacts (outline_contact.h): the striking corner counts once its contact model
      // has let it go for good.
      e.event[kOutlineTouch] =
          outline_event_ ? NearestTouch(state, mode).clearance_m + kSecondContactDepth_m : 1.0;
      for (int i = 0; i < kMaxSecondContacts; ++i) {
        e.derivative[kSecondImpulseIndex + 2 * i] = e.second_force_N[i].x;
        e.derivative[kSecondImpulseIndex + 2 * i + 1] = e.second_force_N[i].y;
      }
    }
    double& window = e.event[kBulletDriver + v];
    window = 1.0;
    if (DriverOn(v) && mode.driver_phase[v] == 0) window = driver_[v].start_s - t_s;
    if (DriverOn(v) && mode.driver_phase[v] == 1 && std::isfinite(driver_[v].end_s)) {
      window = driver_[v].end_s - t_s;
    }
  }
}

PlanarEvaluation PlanarDynamics::EvaluateSmac(const PlanarState& state, const PlanarMode& mode,
                                              double t_s) const {
  PlanarEvaluation e;
  ContactFrames frames = Frames(state);
  AddSecondContact(state, mode, frames, e);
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
  RespondToWrenches(state, mode, t_s, frames, on_bullet, on_target, e.vehicle);
  FinishVehicles(state, mode, t_s, trig, e);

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
