// What the features of the generic terms (core/generic_terms.h) are computed from, and their
// values (analytic/generic_force_terms.cpp; docs/diagnosis.md "The term library").
#pragma once

#include <array>

#include "analytic/contact_geometry.h"

namespace sideswipe::analytic {

inline constexpr double kSignSpeedScale_mps = 0.05;    ///< tanh scale of the sgn_* features.
inline constexpr double kSignRateScale_radps = 0.05;   ///< tanh scale of sgn_r.
inline constexpr double kBrakeSmoothing_mps = 0.01;    ///< u_eps of the braked target.
inline constexpr double kCorneringMinSpeed_mps = 1.0;  ///< Speed floor of the slip angle.

/// The roll state the roll features read (a model with body roll; zero otherwise).
struct RollInputs {
  std::array<double, 2> roll_rad{0.0, 0.0};         ///< bullet, target: right side down + [rad]
  std::array<double, 2> roll_rate_radps{0.0, 0.0};  ///< bullet, target [rad/s]
  double height_change_m = 0.0;  ///< Contact height less its value on unrolled bodies [m].
};

/// What the features of core::TermFeatures() are computed from.
struct TermInputs {
  std::array<PlanarBodyState, 2> body;      ///< bullet, target
  std::array<PlanarBodyState, 2> at_start;  ///< at first contact
  bool in_contact = false;
  double overlap_m = 0.0, overlap_rate_mps = 0.0;
  double normal_N = 0.0, tangent_N = 0.0;
  double travel_m = 0.0;  ///< Contact position less its value at first contact [m].
  double slip_mps = 0.0;  ///< Tangential sliding speed [m/s].
  // One axle (the tire-law features, core::TermDomain::kAxle).
  double axle_vy_mps = 0.0;     ///< Axle lateral velocity [m/s].
  double axle_speed_mps = 1.0;  ///< max(|u|, kCorneringMinSpeed_mps) [m/s].
  double axle_load_N = 0.0;     ///< Static axle load [N].
  RollInputs roll;              ///< The roll features' inputs.
};

/// Feature `feature` of core::TermFeatures() for a term on `vehicle` (0 bullet, 1 target; its own
/// states for the vehicle features). Contact features are zero out of contact.
double FeatureValue(int feature, const TermInputs& in, int vehicle);

}  // namespace sideswipe::analytic
