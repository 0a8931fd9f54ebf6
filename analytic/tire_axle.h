// Lateral dynamics of one vehicle on Coulomb-limited axle forces: the four tire slip states of the
// paper's Table 1, with docs/model.md's correction of eq. 5b (front grip / rear slip turns about
// the front axle: dv/dt = -a*dr/dt).
//
// Body frame, x forward, y right; a = CG to front axle, b = CG to rear axle, L = a + b.
//   m*(dv/dt + u*r) = Fy + F_f + F_r,   Iz*dr/dt = Mz + a*F_f - b*F_r
//   limits (eq. 4): F_f_max = mu*W*b/L,  F_r_max = mu*W*a/L
//   gripping front: dv/dt + a*dr/dt = 0;  gripping rear: dv/dt - b*dr/dt = 0
//   slipping axle:  F = s*F_max with s = -sign(axle lateral velocity)
// All wheels straight: without driver inputs they roll freely, so m*(du/dt - v*r) = Fx. With
// driver inputs (docs/driver-inputs.md) each axle also carries a longitudinal force X at its centre
// (no yaw moment: both wheels of an axle carry the same), and shares its friction mu*N with the
// lateral force in a friction circle, X^2 + F^2 <= (mu*N)^2. The axle loads N come from one place
// per step (AxleLoads, from StaticAxleLoads and the load transfers), and the lateral limits that
// Table 1 uses are what the circle leaves (LateralLimit_N).
#pragma once

#include <array>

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
  double mu_tire = 0.0;        ///< Tire-ground friction of the Coulomb limits [-].
  double weight_N = 0.0;       ///< W = m*g [N].
  double cg_height_m = 0.0;    ///< CG height above the ground [m] (longitudinal load transfer).

  static AxleModel FromVehicle(const core::VehicleParams& vehicle, double mu_tire);
  /// This model with other lateral limits (what the friction circles leave) [N].
  AxleModel WithLimits(double front_N, double rear_N) const {
    AxleModel m = *this;
    m.front_limit_N = front_N;
    m.rear_limit_N = rear_N;
    return m;
  }
  /// True when the tires give no lateral force at all (mu = 0): no grip constraint.
  bool TiresOff() const { return front_limit_N <= 0.0 && rear_limit_N <= 0.0; }
};

/// Vertical load on each axle [N]. Every load transfer (longitudinal here; lateral or roll ones
/// later) moves these two numbers, once per evaluation, before the axle solve.
struct AxleLoads {
  double front_N = 0.0;
  double rear_N = 0.0;
  double operator[](int axle) const { return axle == 0 ? front_N : rear_N; }
};

/// The static loads W*b/L and W*a/L [N].
AxleLoads StaticAxleLoads(const AxleModel& model);

/// `loads` moved by the longitudinal load transfer of the tire forces: a total ground-level
/// force X along body x (positive forward) acting h below the CG takes X*h/L off the front axle
/// and puts it on the rear. Neither load goes below zero (a wheel lifts off).
AxleLoads WithLongitudinalTransfer(const AxleLoads& loads, const AxleModel& model,
                                   double tire_fx_N);

/// The friction circle: the lateral force an axle of load `load_N` can still carry beside a
/// longitudinal force `fx_N`, sqrt((mu*N)^2 - X^2), 0 when X uses it all [N].
double LateralLimit_N(double mu, double load_N, double fx_N);

/// How the Table 1 solve treats one axle's lateral force.
struct AxleLateral {
  bool grip = false;     ///< A grip constraint (its force is what grip needs).
  double force_N = 0.0;  ///< Otherwise the given force (a slipping or sliding axle) [N].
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

/// The same solve with each axle's lateral law given directly: a grip constraint or a known force
/// (a locked axle's share of its sliding force). SolveAxleForces(model, front, rear, ...) is this
/// with a slipping axle's force at SlipSign * limit.
AxleResponse SolveAxleForces(const AxleModel& model, const std::array<AxleLateral, 2>& lateral,
                             const BodyWrench& wrench, double u_mps, double r_radps);

}  // namespace sideswipe::analytic
