// The brush tire (docs/tires.md): Fiala's lateral law on a tire whose tread deflects sideways, with
// a relaxation length, for one axle (both wheels lumped). Wheel frame: x along the wheel's heading,
// y to its right.
//
// State: the lateral deflection y [m] of the contact patch relative to the rim, one per axle.
//   dy/dt = v_w - lambda*y,  lambda = |u_w|/sigma + |v_w|*y^2/y_sat^3
// (y_sat floored at kSlidingFloorShare of its full-grip value, so that a braked axle's collapsing
// deflection stays a fast transient, not an infinitely stiff one)
// The first term is the relaxation length sigma (in steady rolling y = sigma*tan(alpha), the slip
// angle's tangent); the second keeps |y| at or below the deflection y_sat where the whole patch
// slides (a sliding tire's tread stops deflecting further). Any lambda >= 0 dissipates, so the
// tires never add energy (see the energy below).
// Force on the axle, wheel frame y: F = -F_brush(s) - F_damp with s = y/sigma, and Fiala's law
// (E. Fiala, "Seitenkraefte am rollenden Luftreifen", VDI-Z. 96 (1954); the form of H. B.
// Pacejka, "Tire and Vehicle Dynamics", 3rd ed., 2012, sec. 3.2):
//   F_brush = C s - C^2 |s| s / (3 L) + C^3 s^3 / (27 L^2)   for |s| < s_sl = 3 L / C
//           = L sign(s)                                      beyond,
// C = cornering coefficient * axle load (the cornering stiffness), L the lateral friction limit
// (mu times the load, less what a longitudinal force uses: the friction circle).
// At standstill the tire is a spring k = C/sigma; a damper c = 2 zeta sqrt(k m_axle) on the axle's
// lateral velocity, faded out linearly up to the fade speed, keeps a car at rest from ringing on
// its tire springs. The damper's force is held within what the brush force leaves of L.
// Energy: the stored E(y) = sigma * integral_0^s F_brush ds' (the spring of the tread); the power
// the tires take from the car is F_brush*v_w + F_damp*v_w and the stored energy changes by
// F_brush*(v_w - lambda*y), so the sum loses lambda*F_brush*y + F_damp*v_w >= 0.
#pragma once

namespace sideswipe::analytic {

/// The brush law's constants for one axle.
struct BrushAxle {
  double cornering_N_per_rad = 0.0;  ///< C = C_alpha/N * axle load [N/rad].
  double relaxation_m = 0.0;         ///< sigma [m].
  double damping_N_s_per_m = 0.0;    ///< Standstill damper c [N s/m].
  double fade_speed_mps = 1.0;       ///< Speed where the damper is gone [m/s].
  /// Floor of the sliding deflection y_sat in the relaxation rate [m]: kSlidingFloorShare of the
  /// full-grip y_sat = 3 mu N sigma / C (a braked axle whose circle leaves little lateral grip).
  double min_sliding_deflection_m = 0.0;
};

/// Share of the full-grip sliding deflection below which the relaxation rate stops growing [-].
inline constexpr double kSlidingFloorShare = 0.05;

/// What the brush law gives at one instant.
struct BrushResult {
  double force_N = 0.0;              ///< Lateral force on the axle, wheel frame y [N].
  double deflection_rate_mps = 0.0;  ///< dy/dt [m/s].
};

/// Fiala's force for the slip tangent `s` = y/sigma, cornering stiffness `c` [N/rad] and limit `l`
/// [N]; it has the sign of s (the force on the axle is its negative) [N].
double FialaForce_N(double s, double c, double l);

/// The energy the tread stores at deflection `y_m` [J] (E(y) above).
double BrushEnergy_J(const BrushAxle& axle, double y_m, double limit_N);

/// The force and the deflection rate at deflection `y_m`, wheel-frame velocities `u_w`, `v_w`
/// [m/s] and lateral limit `limit_N` [N].
BrushResult EvaluateBrush(const BrushAxle& axle, double y_m, double u_w_mps, double v_w_mps,
                          double limit_N);

}  // namespace sideswipe::analytic
