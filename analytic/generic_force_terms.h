// Forces beyond the library's effects (docs/diagnosis.md): the generic terms of core/
// generic_terms.h (what the diagnosis discovers) and three physical effects the diagnosis library
// does not hold (synth's truths, core::EffectsParams):
//  - braked target: F_x = -mu_b * W * u / sqrt(u^2 + u_eps^2) on the target, u_eps 0.01 m/s;
//  - cornering tires: each axle's lateral force -C*alpha, C = coefficient * axle load, slip angle
//    alpha = atan(v_axle / max(|u|, 1 m/s)), capped at the Coulomb limit mu * axle load; the
//    axle's grip constraint is then off (the Table 1 solve sees tires without force);
//  - speed-dependent inter-vehicle friction: the sliding force times (1 + slope * |v_s|).
// The planar dynamics add them in two places: the contact's normal and tangential forces
// (NormalExtra_N, TangentExtra_N) and each body's wrench (AddBodyWrenches). Body features that
// depend on the contact read the contact forces off the target's wrench (normal = sigma * F_y,
// tangential = F_x: the target frame is the contact frame), so one evaluation serves the spring,
// the crush contact and the stick solve (the extra wrench stays affine in the tangential force).
#pragma once

#include <array>
#include <vector>

#include "analytic/contact_geometry.h"
#include "analytic/tire_axle.h"
#include "core/scenario.h"

namespace sideswipe::analytic {

inline constexpr double kSignSpeedScale_mps = 0.05;    ///< tanh scale of the sgn_* features.
inline constexpr double kSignRateScale_radps = 0.05;   ///< tanh scale of sgn_r.
inline constexpr double kBrakeSmoothing_mps = 0.01;    ///< u_eps of the braked target.
inline constexpr double kCorneringMinSpeed_mps = 1.0;  ///< Speed floor of the slip angle.

/// What the features of core::TermFeatures() are computed from.
struct TermInputs {
  std::array<PlanarBodyState, 2> body;      ///< bullet, target
  std::array<PlanarBodyState, 2> at_start;  ///< at first contact
  bool in_contact = false;
  double overlap_m = 0.0, overlap_rate_mps = 0.0;
  double normal_N = 0.0, tangent_N = 0.0;
  double travel_m = 0.0;  ///< Contact position less its value at first contact [m].
  double slip_mps = 0.0;  ///< Tangential sliding speed [m/s].
};

/// Feature `feature` of core::TermFeatures() for a term on `vehicle` (0 bullet, 1 target; its own
/// states for the vehicle features). Contact features are zero out of contact.
double FeatureValue(int feature, const TermInputs& in, int vehicle);

/// The extra forces of one run.
class ExtraForces {
 public:
  ExtraForces() = default;
  ExtraForces(const core::Scenario& scenario, const ContactPairGeometry& geometry);

  bool any() const { return any_; }
  /// The tire friction the Table 1 solve should use (0 with cornering tires).
  static double AxleMu(const core::Scenario& scenario);

  /// Extra normal force on the target for the contact in `kin` with the law's normal force (the
  /// terms see no tangential force yet) [N].
  double NormalExtra_N(const PlanarBodyState& bullet, const PlanarBodyState& target,
                       const ContactKinematics& kin, double normal_N) const;
  /// Extra tangential force on the target while sliding (stuck: the stick solve sets it) [N].
  double TangentExtra_N(const PlanarBodyState& bullet, const PlanarBodyState& target,
                        const ContactKinematics& kin, double normal_N, double tangent_N) const;
  /// Adds the extra wrench of each vehicle (its body frame) to the contact wrenches.
  void AddBodyWrenches(const PlanarBodyState& bullet, const PlanarBodyState& target,
                       BodyWrench& on_bullet, BodyWrench& on_target) const;

 private:
  TermInputs Inputs(const PlanarBodyState& bullet, const PlanarBodyState& target,
                    const ContactKinematics& kin, bool in_contact, double normal_N,
                    double tangent_N) const;

  bool any_ = false;
  ContactPairGeometry geometry_;
  std::vector<core::GenericTerm> terms_;
  bool body_terms_ = false, contact_terms_ = false;
  std::array<PlanarBodyState, 2> start_{};
  double start_position_m_ = 0.0;
  double brake_limit_N_ = 0.0;
  double cornering_ = 0.0, tire_mu_ = 0.0;
  double friction_slope_s_per_m_ = 0.0;
  std::array<AxleModel, 2> axles_{};  ///< With the Coulomb limits (cornering tires).
};

}  // namespace sideswipe::analytic
