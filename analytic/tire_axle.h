// Lateral dynamics of one vehicle on Coulomb-limited axle forces: the four tire slip states of the
// paper's Table 1, with docs/model.md's correction of eq. 5b (front grip / rear slip turns about the
// front axle: dv/dt = -a*dr/dt).
//
// Body frame, x forward, y right; a = CG to front axle, b = CG to rear axle, L = a + b.
//   m*(dv/dt + u*r) = Fy + F_f + F_r,   Iz*dr/dt = Mz + a*F_f - b*F_r
//   limits (eq. 4): F_f_max = mu*W*b/L,  F_r_max = mu*W*a/L
//   gripping front: dv/dt + a*dr/dt = 0;  gripping rear: dv/dt - b*dr/dt = 0
//   slipping axle:  F = s*F_max with s = -sign(axle lateral velocity)
// All wheels straight and free rolling: no longitudinal tire force, so m*(du/dt - v*r) = Fx.
#pragma once

#include "core/vehicle.h"

namespace sideswipe::analytic {

/// State of one axle: gripping, or slipping with its force at +F_max or -F_max.
enum class AxleMode { kGrip = 0, kSlipPositive = 1, kSlipNegative = -1 };

/// Force sign of a slipping axle (+1, -1), 0 for grip.
inline int SlipSign(AxleMode mode) { return static_cast<int>(mode); }

/// The constant parameters of one vehicle that the lateral solve needs.
struct AxleModel {
  double mass_kg = 0.0;
  double yaw_inertia_kgm2 = 0.0;
  double a_m = 0.0;            ///< CG to front axle [m].
  double b_m = 0.0;            ///< CG to rear axle [m].
  double front_limit_N = 0.0;  ///< mu*W*b/L [N].
  double rear_limit_N = 0.0;   ///< mu*W*a/L [N].

  static AxleModel FromVehicle(const core::VehicleParams& vehicle, double mu_tire);
  /// True when the tires give no lateral force at all (mu = 0): no grip constraint.
  bool TiresOff() const { return front_limit_N <= 0.0 && rear_limit_N <= 0.0; }
};

/// Body-frame wrench on one vehicle from the contact [N, N, N m].
struct BodyWrench {
  double fx_N = 0.0;
  double fy_N = 0.0;
  double mz_Nm = 0.0;
};

/// What one vehicle does under a wrench in a given pair of axle modes.
struct AxleResponse {
  double ax_mps2 = 0.0;        ///< Accelerometer a_x = du/dt - v*r [m/s^2].
  double ay_mps2 = 0.0;        ///< Accelerometer a_y = dv/dt + u*r [m/s^2].
  double v_dot_mps2 = 0.0;     ///< dv/dt [m/s^2].
  double r_dot_radps2 = 0.0;   ///< dr/dt [rad/s^2].
  double front_force_N = 0.0;  ///< Front axle lateral force [N] (what grip needs, when gripping).
  double rear_force_N = 0.0;   ///< Rear axle lateral force [N].
};

/// Solves Table 1 for the given modes; u, r are the body speed [m/s] and yaw rate [rad/s].
/// Affine in the wrench for fixed modes (the stick solve relies on that).
AxleResponse SolveAxleForces(const AxleModel& model, AxleMode front, AxleMode rear,
                             const BodyWrench& wrench, double u_mps, double r_radps);

}  // namespace sideswipe::analytic
