// A tire lateral law in place of the grip constraint (docs/diagnosis.md "The term library"): a
// vehicle whose tires carry tire-law terms (core::TermPlace kBulletTires, kTargetTires) has no
// Table 1 grip solve (its axles are given mu = 0 there); instead each axle's lateral force is
//   F_axle = clamp(sum_i c_i * feature_i(axle slip), -mu * load, +mu * load)
// with the features of core::TermDomain::kAxle: the axle's lateral velocity v_axle (front
// v + a*r, rear v - b*r), its slip angle atan(v_axle / max(|u|, 1 m/s)), and its static load
// (W*b/L front, W*a/L rear). The forces join the vehicle's body wrench (front at +a, rear at -b).
// A cornering stiffness C per unit load is the one term -C * alpha*load.
#pragma once

#include <vector>

#include "analytic/contact_geometry.h"
#include "analytic/term_inputs.h"
#include "analytic/tire_axle.h"
#include "core/generic_terms.h"

namespace sideswipe::analytic {

/// The tire-law terms of one vehicle and what they need of it.
struct TireLaw {
  std::vector<core::GenericTerm> terms;  ///< All at the vehicle's tire place.
  double a_m = 0.0, b_m = 0.0;           ///< CG to front and rear axle [m].
  double front_load_N = 0.0, rear_load_N = 0.0;
  double mu = 0.0;  ///< Tire friction: the force cap is mu times the load [-].

  static TireLaw Of(const core::VehicleParams& vehicle, double mu_tire,
                    std::vector<core::GenericTerm> terms);
  bool on() const { return !terms.empty(); }
  /// The feature inputs of the front (axle 0) or rear (axle 1) axle in state `body`.
  TermInputs AxleInputs(int axle, const PlanarBodyState& body) const;
  /// Lateral force of the front (axle 0) or rear (axle 1) axle in state `body` [N].
  double AxleForce_N(int axle, const PlanarBodyState& body) const;
  /// Adds both axles' forces to `wrench` (body frame).
  void AddTo(const PlanarBodyState& body, BodyWrench& wrench) const;
};

}  // namespace sideswipe::analytic
