// Projected Gauss-Seidel solve of the lateral tire impulses: see lateral_tire_solver.h.
#include "scenes/lateral_tire_solver.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/units.h"

namespace sideswipe::scenes {
namespace {

constexpr int kMaxWheels = 8;
/// Gauss-Seidel sweeps over the wheels per step (converged far earlier in practice).
constexpr int kMaxSweeps = 30;
/// A sweep whose largest impulse change is below this ends the solve [N s].
constexpr double kImpulseTolerance_N_s = 1e-9;

}  // namespace

void CoulombGripVehicle::updateVehicle(btScalar time_step_s) {
  btRigidBody& chassis = *getRigidBody();
  const int n = getNumWheels();
  for (int i = 0; i < n; ++i) rayCast(getWheelInfo(i));
  updateSuspension(time_step_s);
  for (int i = 0; i < n; ++i) {
    const btWheelInfo& wheel = getWheelInfo(i);
    // The spring-damper force, capped for its impulse only (the friction limit reads it uncapped).
    const double force_N = std::min(wheel.m_wheelsSuspensionForce, wheel.m_maxSuspensionForce);
    const btVector3 impulse_N_s = wheel.m_raycastInfo.m_contactNormalWS * force_N * time_step_s;
    chassis.applyImpulse(impulse_N_s,
                         wheel.m_raycastInfo.m_contactPointWS - chassis.getCenterOfMassPosition());
  }
  updateFriction(time_step_s);
}

void CoulombGripVehicle::updateFriction(btScalar time_step_s) {
  btRigidBody& chassis = *getRigidBody();
  const int n = std::min(getNumWheels(), kMaxWheels);
  const double t_s = time_s_;
  time_s_ += time_step_s;
  const bool driven = driver_.Any() && driver_.Active(t_s);
  const bool rolling = rolling_c_rr_ > 0.0 || driven;
  // Per-wheel brake and drive impulses this step (docs/driver-inputs.md): half an axle's share.
  std::array<double, kMaxWheels> brake_N_s{}, drive_N_s{};
  std::array<bool, kMaxWheels> locked{};
  if (driven) {
    const double z_mps2 = driver_.brakes_locked ? 0.0 : driver_.BrakeDemand_mps2(t_s);
    const double wheelbase_m = vehicle_.wheelbase_m;
    const double share_f = driver_.brake_front_share >= 0.0
                               ? driver_.brake_front_share
                               : std::clamp((vehicle_.CgToRearAxle_m() +
                                             vehicle_.cg_height_m * z_mps2 / core::units::kG_mps2) /
                                                wheelbase_m,
                                            0.0, 1.0);
    const double drive_N = driver_.DriveDemand_N(t_s);
    for (int i = 0; i < n; ++i) {
      const bool front = i < 2;
      const double share = front ? share_f : 1.0 - share_f;
      brake_N_s[i] = 0.5 * vehicle_.mass_kg * z_mps2 * share * time_step_s;
      const bool at_driven = front == (driver_.driven_axle == core::DriverInputs::Axle::kFront);
      drive_N_s[i] = at_driven ? 0.5 * drive_N * time_step_s : 0.0;
      locked[i] = driver_.brakes_locked;
    }
  }
  std::array<btVector3, kMaxWheels> axle, forward, rel_pos, ground_pos;
  std::array<double, kMaxWheels> mass_kg{}, limit_N_s{}, accumulated_N_s{};
  std::array<double, kMaxWheels> forward_mass_kg{}, forward_limit_N_s{}, forward_N_s{};
  std::array<bool, kMaxWheels> on_ground{};
  std::array<double, kMaxWheels> circle_N_s{};  // mu times the wheel's load, times the step
  for (int i = 0; i < n; ++i) {
    btWheelInfo& wheel = getWheelInfo(i);
    wheel.m_skidInfo = 1.0;
    on_ground[i] = wheel.m_raycastInfo.m_isInContact;
    if (!on_ground[i]) continue;
    const btVector3& normal = wheel.m_raycastInfo.m_contactNormalWS;
    btVector3 a = wheel.m_raycastInfo.m_wheelAxleWS;
    a -= normal * a.dot(normal);
    axle[i] = a.normalized();
    const btVector3& ground = wheel.m_raycastInfo.m_contactPointWS;
    const btVector3 contact = ground + normal * roll_centre_m_[wheel.m_bIsFrontWheel ? 0 : 1];
    rel_pos[i] = contact - chassis.getCenterOfMassPosition();
    ground_pos[i] = ground - chassis.getCenterOfMassPosition();
    mass_kg[i] = 1.0 / chassis.computeImpulseDenominator(contact, axle[i]);
    const double load_N_s =
        std::max(0.0, static_cast<double>(wheel.m_wheelsSuspensionForce)) * time_step_s;
    limit_N_s[i] = load_N_s * wheel.m_frictionSlip;
    circle_N_s[i] = limit_N_s[i];
    if (rolling) {
      forward[i] = normal.cross(axle[i]).normalized();
      forward_mass_kg[i] = 1.0 / chassis.computeImpulseDenominator(ground, forward[i]);
      forward_limit_N_s[i] = load_N_s * rolling_c_rr_;
    }
    if (driven) {
      // A brake force beyond the circle locks the wheel; a drive force is capped by it.
      locked[i] = locked[i] || brake_N_s[i] > circle_N_s[i];
      forward_limit_N_s[i] = locked[i] ? circle_N_s[i] : brake_N_s[i];
      drive_N_s[i] = std::min(drive_N_s[i], circle_N_s[i]);
      if (drive_N_s[i] > 0.0) chassis.applyImpulse(forward[i] * drive_N_s[i], ground_pos[i]);
    }
  }
  // One wheel direction's Coulomb step: the impulse that would stop the contact point's velocity
  // along `dir`, accumulated and clamped to the limit; returns the change applied [N s].
  auto solve = [&](const btVector3& dir, const btVector3& at, double mass, double limit,
                   double& accumulated) {
    const double velocity_mps = chassis.getVelocityInLocalPoint(at).dot(dir);
    const double clamped = std::clamp(accumulated - velocity_mps * mass, -limit, limit);
    const double change = clamped - accumulated;
    if (change != 0.0) chassis.applyImpulse(dir * change, at);
    accumulated = clamped;
    return std::abs(change);
  };
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double largest_change = 0.0;
    for (int i = 0; i < n; ++i) {
      if (!on_ground[i]) continue;
      if (driven && !locked[i]) {
        // The friction circle: the lateral limit is what the longitudinal impulse leaves.
        const double used_N_s = forward_N_s[i] + drive_N_s[i];
        limit_N_s[i] =
            std::sqrt(std::max(circle_N_s[i] * circle_N_s[i] - used_N_s * used_N_s, 0.0));
      }
      largest_change = std::max(
          largest_change, solve(axle[i], rel_pos[i], mass_kg[i], limit_N_s[i], accumulated_N_s[i]));
      if (rolling) {
        largest_change =
            std::max(largest_change, solve(forward[i], ground_pos[i], forward_mass_kg[i],
                                           forward_limit_N_s[i], forward_N_s[i]));
      }
      if (locked[i]) {
        // A locked wheel: both impulses together inside the circle, against the sliding velocity.
        const double total_N_s = std::hypot(accumulated_N_s[i], forward_N_s[i]);
        if (total_N_s > circle_N_s[i]) {
          const double scale = circle_N_s[i] / total_N_s;
          const double lateral_change = accumulated_N_s[i] * (scale - 1.0);
          const double forward_change = forward_N_s[i] * (scale - 1.0);
          chassis.applyImpulse(axle[i] * lateral_change, rel_pos[i]);
          chassis.applyImpulse(forward[i] * forward_change, ground_pos[i]);
          accumulated_N_s[i] += lateral_change;
          forward_N_s[i] += forward_change;
          largest_change =
              std::max({largest_change, std::abs(lateral_change), std::abs(forward_change)});
        }
      }
    }
    if (largest_change < kImpulseTolerance_N_s) break;
  }
  for (int i = 0; i < n; ++i) {
    if (!on_ground[i]) continue;
    const double lateral_mps = chassis.getVelocityInLocalPoint(rel_pos[i]).dot(axle[i]);
    // At its limit and still sliding: the wheel slips.
    if (std::abs(accumulated_N_s[i]) >= limit_N_s[i] * (1.0 - 1e-9) &&
        std::abs(lateral_mps) > 1e-6) {
      getWheelInfo(i).m_skidInfo = 0.0;
    }
  }
}

}  // namespace sideswipe::scenes
