// Planar impact of two rigid vehicles through one impulse at a common impulse centre, after Brach's
// planar impact mechanics (R. M. Brach, "Mechanical Impact Dynamics", Wiley 1991, ch. 3; R. M.
// Brach and R. M. Brach, "Vehicle Accident Analysis and Reconstruction Methods", SAE 2005, ch. 4):
// a normal restitution e and an impulse ratio mu = P_t/P_n close the six momentum equations.
// Equations and assumptions in docs/impulse-model.md. Inertial frame, x forward y right, yaw
// clockwise positive (docs/model.md "Frames and signs"); with J(x, y) = (-y, x):
//   target (2):  m2 dV2 = P,   I2 dw2 = (J r2).P      bullet (1): m1 dV1 = -P,  I1 dw1 = -(J r1).P
//   relative velocity at the centre, target minus bullet: dv = K P,
//   K = (1/m1 + 1/m2) 1 + (J r1)(J r1)^T / I1 + (J r2)(J r2)^T / I2
// with P = P_n n + P_t t (n the crush-plane normal into the target, t along the plane):
//   normal:   v_n' = -e v_n                        (v_n < 0 while the vehicles close)
//   sticking: v_t' = 0, the needed ratio mu0 = P_t / P_n
//   sliding:  P_t = sign(mu0) mu P_n when |mu0| > mu, else the sticking solution (no reversal).
#pragma once

#include "core/body_velocity.h"

namespace sideswipe::analytic {

/// One vehicle at the instant of the impulse: mass, yaw inertia, CG and its velocity (inertial).
struct ImpulseBody {
  double mass_kg = 0.0;
  double yaw_inertia_kgm2 = 0.0;
  core::PlanarVector cg_m;          ///< CG position [m].
  core::PlanarVector velocity_mps;  ///< CG velocity [m/s].
  double yaw_rate_radps = 0.0;      ///< [rad/s].
};

/// How the impulse ratio is chosen.
enum class ImpulseRatioMode {
  kSliding,   ///< |P_t/P_n| = mu, unless a smaller ratio already brings v_t to zero.
  kSticking,  ///< The ratio that brings v_t to zero, whatever its size.
};

struct ImpulseProblem {
  ImpulseBody bullet;
  ImpulseBody target;
  core::PlanarVector centre_m;  ///< Impulse centre [m].
  core::PlanarVector normal;    ///< Unit crush-plane normal, into the target.
  double restitution = 0.0;     ///< e [-].
  ImpulseRatioMode mode = ImpulseRatioMode::kSliding;
  double mu = 0.5;  ///< Bound of the sliding ratio [-].
};

/// Velocities of one vehicle just after the impulse.
struct ImpulseVelocity {
  core::PlanarVector velocity_mps;
  double yaw_rate_radps = 0.0;
};

struct ImpulseSolution {
  double normal_impulse_Ns = 0.0;   ///< P_n on the target, along the normal [N s], > 0.
  double tangent_impulse_Ns = 0.0;  ///< P_t on the target, along `tangent` [N s].
  core::PlanarVector tangent;       ///< Unit tangent t of the crush plane.
  double ratio = 0.0;               ///< P_t / P_n applied [-].
  double sticking_ratio = 0.0;      ///< mu0, the ratio that stops the tangential slip [-].
  bool sticks = false;              ///< v_t' = 0 (the ratio applied is mu0).
  double normal_velocity_before_mps = 0.0, tangent_velocity_before_mps = 0.0;  ///< v_n, v_t.
  double normal_velocity_after_mps = 0.0, tangent_velocity_after_mps = 0.0;    ///< v_n', v_t'.
  ImpulseVelocity bullet;                                                      ///< After.
  ImpulseVelocity target;                                                      ///< After.
  double energy_loss_J = 0.0;  ///< Kinetic energy before minus after [J].
};

/// Solves the impact. Throws core::ModelError when the vehicles do not close at the centre
/// (v_n >= 0) or the sliding ratio would give a non-positive normal impulse.
ImpulseSolution SolveImpulse(const ImpulseProblem& problem);

/// Relative velocity (target minus bullet) of the material points at `centre_m` [m/s].
core::PlanarVector RelativeVelocityAt(const ImpulseBody& bullet, const ImpulseBody& target,
                                      const core::PlanarVector& centre_m);

/// Kinetic energy of one vehicle in the plane [J].
double PlanarKineticEnergy_J(const ImpulseBody& body);

}  // namespace sideswipe::analytic
