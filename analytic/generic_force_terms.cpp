// Forces beyond the library's effects: see generic_force_terms.h.
#include "analytic/generic_force_terms.h"

#include <algorithm>
#include <cmath>

#include "analytic/impact_setup.h"
#include "core/units.h"

namespace sideswipe::analytic {

double FeatureValue(int feature, const TermInputs& in, int vehicle) {
  const PlanarBodyState& b = in.body[static_cast<std::size_t>(vehicle)];
  const PlanarBodyState& b0 = in.at_start[static_cast<std::size_t>(vehicle)];
  const double c = in.in_contact ? 1.0 : 0.0;
  const double fn = c * in.normal_N, ft = c * in.tangent_N;
  const double sgn_vs = c * std::tanh(in.slip_mps / kSignSpeedScale_mps);
  switch (feature) {
    case 0:
      return b.u_mps - b0.u_mps;
    case 1:
      return b.v_mps - b0.v_mps;
    case 2:
      return b.r_radps;
    case 3:
      return b.u_mps;
    case 4:
      return b.v_mps;
    case 5:
      return std::tanh(b.u_mps / kSignSpeedScale_mps);
    case 6:
      return std::tanh(b.v_mps / kSignSpeedScale_mps);
    case 7:
      return std::tanh(b.r_radps / kSignRateScale_radps);
    case 8:
      return c;
    case 9:
      return c * in.overlap_m;
    case 10:
      return c * in.overlap_rate_mps;
    case 11:
      return fn;
    case 12:
      return ft;
    case 13:
      return c * in.travel_m;
    case 14:
      return c * in.slip_mps;
    case 15:
      return sgn_vs;
    case 16:
      return fn * in.overlap_m;
    case 17:
      return fn * in.overlap_rate_mps;
    case 18:
      return fn * in.travel_m;
    case 19:
      return fn * in.slip_mps;
    case 20:
      return fn * sgn_vs;
    case 21:
      return ft * in.travel_m;
    case 22:
      return c * std::abs(in.slip_mps);
    case 23:
      return std::atan(in.axle_vy_mps / in.axle_speed_mps);
    case 24:
      return std::atan(in.axle_vy_mps / in.axle_speed_mps) * in.axle_load_N;
    case 25:
      return in.axle_vy_mps;
    case 26:
      return in.axle_vy_mps * in.axle_load_N;
    // Truth features (core/generic_terms.cpp): a quadratic drag's speed term, the sign of the
    // overlap rate, the normal force while the bumpers unload (smoothed as the signs).
    case 27:
      return b.u_mps * std::abs(b.u_mps);
    case 28:
      return c * std::tanh(in.overlap_rate_mps / kSignSpeedScale_mps);
    case 29:
      return fn * 0.5 * (1.0 - std::tanh(in.overlap_rate_mps / kSignSpeedScale_mps));
    // Roll features (core/generic_terms.cpp): of the vehicle the term acts on, and the contact
    // height's change.
    case 30:
      return in.roll.roll_rad[static_cast<std::size_t>(vehicle)];
    case 31:
      return in.roll.roll_rate_radps[static_cast<std::size_t>(vehicle)];
    case 32:
      return fn * in.roll.roll_rad[static_cast<std::size_t>(vehicle)];
    case 33:
      return c * in.roll.height_change_m;
    case 34:
      return fn * in.roll.height_change_m;
    case 35:
      return ft * in.roll.height_change_m;
    case 36:
      return fn * in.roll.roll_rad[1];
    default:
      return 0.0;
  }
}

namespace {

/// The tire-law terms of `vehicle`: its terms at its tire place, and the cornering-tire truth.
std::vector<core::GenericTerm> TireTerms(const core::EffectsParams& fx, int vehicle) {
  std::vector<core::GenericTerm> out;
  const core::TermPlace place = core::TirePlace(vehicle);
  for (const core::GenericTerm& t : fx.terms) {
    if (t.place == place) out.push_back(t);
  }
  if (fx.CorneringOn()) {
    out.push_back({place, core::FindTermFeature("alpha*load"), -fx.cornering_coefficient_per_rad});
  }
  return out;
}

}  // namespace

double ExtraForces::AxleMu(const core::Scenario& scenario, int vehicle) {
  return TireTerms(scenario.effects, vehicle).empty() ? scenario.tires.mu : 0.0;
}

ExtraForces::ExtraForces(const core::Scenario& scenario, const ContactPairGeometry& geometry)
    : geometry_(geometry) {
  const core::EffectsParams& fx = scenario.effects;
  any_ = fx.ExtraForcesOn();
  if (!any_) return;
  terms_ = fx.terms;
  for (const core::GenericTerm& t : terms_) {
    if (t.place == core::TermPlace::kContactFriction) {
      friction_terms_ = true;
    } else if (core::IsRollPlace(t.place)) {
      roll_terms_ = true;
    } else if (!core::IsLawPlace(t.place)) {
      (core::PlaceBody(t.place) == "contact" ? contact_terms_ : body_terms_) = true;
    }
  }
  const ImpactSetup setup = PlaceVehicles(scenario);
  start_ = {setup.bullet, setup.target};
  start_position_m_ = ComputeContactKinematics(geometry_, setup.bullet, setup.target).p_x_m;
  brake_limit_N_ = fx.braked_target_mu * scenario.target.mass_kg * core::units::kG_mps2;
  tires_ = {TireLaw::Of(scenario.bullet, scenario.tires.mu, TireTerms(fx, 0)),
            TireLaw::Of(scenario.target, scenario.tires.mu, TireTerms(fx, 1))};
  friction_slope_s_per_m_ = fx.friction_speed_slope_s_per_m;
}

TermInputs ExtraForces::Inputs(const PlanarBodyState& bullet, const PlanarBodyState& target,
                               const ContactKinematics& kin, bool in_contact, double normal_N,
                               double tangent_N, const RollInputs& roll) const {
  TermInputs in;
  in.roll = roll;
  in.body = {bullet, target};
  in.at_start = start_;
  in.in_contact = in_contact;
  in.overlap_m = kin.overlap_m;
  in.overlap_rate_mps = kin.overlap_rate_mps;
  in.normal_N = normal_N;
  in.tangent_N = tangent_N;
  in.travel_m = kin.p_x_m - start_position_m_;
  in.slip_mps = kin.tangential_slip_mps;
  return in;
}

double ExtraForces::NormalExtra_N(const PlanarBodyState& bullet, const PlanarBodyState& target,
                                  const ContactKinematics& kin, double normal_N,
                                  const RollInputs& roll) const {
  if (!contact_terms_) return 0.0;
  const TermInputs in = Inputs(bullet, target, kin, true, normal_N, 0.0, roll);
  double sum = 0.0;
  for (const core::GenericTerm& t : terms_) {
    if (t.place == core::TermPlace::kContactNormal) {
      sum += t.coefficient * FeatureValue(t.feature, in, 1);
    }
  }
  return sum;
}

double ExtraForces::FrictionScale(const PlanarBodyState& bullet, const PlanarBodyState& target,
                                  const ContactKinematics& kin, double normal_N, double tangent_N,
                                  const RollInputs& roll) const {
  if (!friction_terms_) return 1.0;
  const TermInputs in = Inputs(bullet, target, kin, true, normal_N, tangent_N, roll);
  double scale = 1.0;
  for (const core::GenericTerm& t : terms_) {
    if (t.place == core::TermPlace::kContactFriction) {
      scale += t.coefficient * FeatureValue(t.feature, in, 1);
    }
  }
  return std::max(scale, 0.0);
}

double ExtraForces::TangentExtra_N(const PlanarBodyState& bullet, const PlanarBodyState& target,
                                   const ContactKinematics& kin, double normal_N, double tangent_N,
                                   const RollInputs& roll) const {
  if (!any_) return 0.0;
  double sum = tangent_N * friction_slope_s_per_m_ * std::abs(kin.tangential_slip_mps);
  sum += tangent_N * (FrictionScale(bullet, target, kin, normal_N, tangent_N, roll) - 1.0);
  if (!contact_terms_) return sum;
  const TermInputs in = Inputs(bullet, target, kin, true, normal_N, tangent_N, roll);
  for (const core::GenericTerm& t : terms_) {
    if (t.place == core::TermPlace::kContactTangential) {
      sum += t.coefficient * FeatureValue(t.feature, in, 1);
    }
  }
  return sum;
}

double ExtraForces::RollMoment_Nm(int vehicle, const PlanarBodyState& bullet,
                                  const PlanarBodyState& target, const BodyWrench& on_target,
                                  const RollInputs& roll) const {
  if (!roll_terms_) return 0.0;
  const double normal_N = geometry_.sigma * on_target.fy_N;
  const ContactKinematics kin = ComputeContactKinematics(geometry_, bullet, target);
  const TermInputs in = Inputs(bullet, target, kin, normal_N > 0.0, normal_N, on_target.fx_N, roll);
  const core::TermPlace place =
      vehicle == 0 ? core::TermPlace::kBulletRoll : core::TermPlace::kTargetRoll;
  double sum = 0.0;
  for (const core::GenericTerm& t : terms_) {
    if (t.place == place) sum += t.coefficient * FeatureValue(t.feature, in, vehicle);
  }
  return sum;
}

void ExtraForces::AddBodyWrenches(const PlanarBodyState& bullet, const PlanarBodyState& target,
                                  BodyWrench& on_bullet, BodyWrench& on_target,
                                  const RollInputs& roll) const {
  if (!any_) return;
  // The contact forces from the target's wrench (the target frame is the contact frame).
  const double normal_N = geometry_.sigma * on_target.fy_N;
  const double tangent_N = on_target.fx_N;
  BodyWrench* wrench[2] = {&on_bullet, &on_target};
  const PlanarBodyState* body[2] = {&bullet, &target};
  if (brake_limit_N_ > 0.0) {
    const double u = target.u_mps;
    on_target.fx_N -=
        brake_limit_N_ * u / std::sqrt(u * u + kBrakeSmoothing_mps * kBrakeSmoothing_mps);
  }
  for (int v = 0; v < 2; ++v) tires_[static_cast<std::size_t>(v)].AddTo(*body[v], *wrench[v]);
  if (!body_terms_) return;
  const bool in_contact = normal_N > 0.0;
  const ContactKinematics kin = ComputeContactKinematics(geometry_, bullet, target);
  const TermInputs in = Inputs(bullet, target, kin, in_contact, normal_N, tangent_N, roll);
  for (const core::GenericTerm& t : terms_) {
    const int p = static_cast<int>(t.place);
    if (p >= 6) continue;  // contact, law and roll places
    const int v = p / 3;
    const double value = t.coefficient * FeatureValue(t.feature, in, v);
    switch (p % 3) {
      case 0:
        wrench[v]->fx_N += value;
        break;
      case 1:
        wrench[v]->fy_N += value;
        break;
      default:
        wrench[v]->mz_Nm += value;
    }
  }
}

}  // namespace sideswipe::analytic
