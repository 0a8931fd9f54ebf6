// Forces beyond the library's effects (docs/diagnosis.md): the generic terms of core/
// generic_terms.h (what the diagnosis discovers) and three physical effects the diagnosis library
// does not hold (synth's truths, core::EffectsParams):
//  - braked target: F_x = -mu_b * W * u / sqrt(u^2 + u_eps^2) on the target, u_eps 0.01 m/s;
//  - cornering tires: each axle's lateral force -C*alpha, C = coefficient * axle load, slip angle
//    alpha = atan(v_axle / max(|u|, 1 m/s)), capped at the Coulomb limit mu * axle load; the
//    axle's grip constraint is then off (the Table 1 solve sees tires without force);
//  - speed-dependent inter-vehicle friction: the sliding force times (1 + slope * |v_s|).
// Law terms (core::IsLawPlace): the friction terms scale the sliding force (mu times 1 + terms)
// and the stick limit; the tire-law terms replace a vehicle's grip constraint by a slip law
// (analytic/tire_slip_law.h; the cornering-tire truth is the term -C*alpha*load on both vehicles).
// The planar dynamics add them in two places: the contact's normal and tangential forces
// (NormalExtra_N, TangentExtra_N) and each body's wrench (AddBodyWrenches). Body features that
// depend on the contact read the contact forces off the target's wrench (normal = sigma * F_y,
// tangential = F_x: the target frame is the contact frame), so one evaluation serves the spring,
// the crush contact and the stick solve (the extra wrench stays affine in the tangential force).
#pragma once

#include <array>
#include <vector>

#include "analytic/contact_geometry.h"
#include "analytic/term_inputs.h"
#include "analytic/tire_axle.h"
#include "analytic/tire_slip_law.h"
#include "core/scenario.h"

namespace sideswipe::analytic {

/// The extra forces of one run.
class ExtraForces {
 public:
  ExtraForces() = default;
  ExtraForces(const core::Scenario& scenario, const ContactPairGeometry& geometry);

  bool any() const { return any_; }
  /// The tire friction the Table 1 solve should use for vehicle 0 (bullet) or 1 (target): 0 when
  /// a tire law replaces its grip (tire-law terms, or the cornering-tire truth).
  static double AxleMu(const core::Scenario& scenario, int vehicle);
  // `roll`: the bodies' roll and the contact height's change (a model with body roll), which the
  // roll features read; zero without it.

  /// The factor on the sliding friction coefficient, 1 + the friction terms [-].
  double FrictionScale(const PlanarBodyState& bullet, const PlanarBodyState& target,
                       const ContactKinematics& kin, double normal_N, double tangent_N,
                       const RollInputs& roll = {}) const;

  /// Extra normal force on the target for the contact in `kin` with the law's normal force (the
  /// terms see no tangential force yet) [N].
  double NormalExtra_N(const PlanarBodyState& bullet, const PlanarBodyState& target,
                       const ContactKinematics& kin, double normal_N,
                       const RollInputs& roll = {}) const;
  /// Extra tangential force on the target while sliding (stuck: the stick solve sets it) [N].
  double TangentExtra_N(const PlanarBodyState& bullet, const PlanarBodyState& target,
                        const ContactKinematics& kin, double normal_N, double tangent_N,
                        const RollInputs& roll = {}) const;
  /// The roll-moment terms of vehicle 0 (bullet) or 1 (target) (core::IsRollPlace; they act in
  /// the roll equation of a model with body roll), with the contact forces read off `on_target`
  /// as AddBodyWrenches does [N m].
  double RollMoment_Nm(int vehicle, const PlanarBodyState& bullet, const PlanarBodyState& target,
                       const BodyWrench& on_target, const RollInputs& roll) const;
  /// True when some term acts at a roll place.
  bool roll_terms() const { return roll_terms_; }
  /// Adds the extra wrench of each vehicle (its body frame) to the contact wrenches.
  void AddBodyWrenches(const PlanarBodyState& bullet, const PlanarBodyState& target,
                       BodyWrench& on_bullet, BodyWrench& on_target,
                       const RollInputs& roll = {}) const;

 private:
  TermInputs Inputs(const PlanarBodyState& bullet, const PlanarBodyState& target,
                    const ContactKinematics& kin, bool in_contact, double normal_N,
                    double tangent_N, const RollInputs& roll) const;

  bool any_ = false;
  ContactPairGeometry geometry_;
  std::vector<core::GenericTerm> terms_;
  bool body_terms_ = false, contact_terms_ = false, friction_terms_ = false, roll_terms_ = false;
  std::array<TireLaw, 2> tires_{};  ///< Tire laws of bullet and target (off: no terms).
  std::array<PlanarBodyState, 2> start_{};
  double start_position_m_ = 0.0;
  double brake_limit_N_ = 0.0;
  double friction_slope_s_per_m_ = 0.0;
};

}  // namespace sideswipe::analytic
