// Projected Gauss-Seidel solve of the lateral tire impulses: see lateral_tire_solver.h.
#include "scenes/lateral_tire_solver.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sideswipe::scenes {
namespace {

constexpr int kMaxWheels = 8;
/// Gauss-Seidel sweeps over the wheels per step (converged far earlier in practice).
constexpr int kMaxSweeps = 30;
/// A sweep whose largest impulse change is below this ends the solve [N s].
constexpr double kImpulseTolerance_N_s = 1e-9;

}  // namespace

void CoulombGripVehicle::updateFriction(btScalar time_step_s) {
  btRigidBody& chassis = *getRigidBody();
  const int n = std::min(getNumWheels(), kMaxWheels);
  std::array<btVector3, kMaxWheels> axle, rel_pos;
  std::array<double, kMaxWheels> mass_kg{}, limit_N_s{}, accumulated_N_s{};
  std::array<bool, kMaxWheels> on_ground{};
  for (int i = 0; i < n; ++i) {
    btWheelInfo& wheel = getWheelInfo(i);
    wheel.m_skidInfo = 1.0;
    on_ground[i] = wheel.m_raycastInfo.m_isInContact;
    if (!on_ground[i]) continue;
    const btVector3& normal = wheel.m_raycastInfo.m_contactNormalWS;
    btVector3 a = wheel.m_raycastInfo.m_wheelAxleWS;
    a -= normal * a.dot(normal);
    axle[i] = a.normalized();
    rel_pos[i] = wheel.m_raycastInfo.m_contactPointWS - chassis.getCenterOfMassPosition();
    mass_kg[i] =
        1.0 / chassis.computeImpulseDenominator(wheel.m_raycastInfo.m_contactPointWS, axle[i]);
    limit_N_s[i] = std::max(0.0, static_cast<double>(wheel.m_wheelsSuspensionForce)) * time_step_s *
                   wheel.m_frictionSlip;
  }
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double largest_change = 0.0;
    for (int i = 0; i < n; ++i) {
      if (!on_ground[i]) continue;
      const double lateral_mps = chassis.getVelocityInLocalPoint(rel_pos[i]).dot(axle[i]);
      const double wanted = accumulated_N_s[i] - lateral_mps * mass_kg[i];
      const double clamped = std::clamp(wanted, -limit_N_s[i], limit_N_s[i]);
      const double change = clamped - accumulated_N_s[i];
      if (change != 0.0) chassis.applyImpulse(axle[i] * change, rel_pos[i]);
      accumulated_N_s[i] = clamped;
      largest_change = std::max(largest_change, std::abs(change));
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
