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

/// The tire constraints' velocities during the sweeps (the Delassus form of the same
/// projected Gauss-Seidel): constraint c is a direction d_c at a point r_c from the CG; an impulse
/// x along it changes the velocity along d_k at r_k by K_kc x, with
///   K_kc = d_k . (dv_c + dw_c x r_k),  dv_c = d_c / m,  dw_c = I^-1 (r_c x d_c)
/// (btRigidBody's linear and angular factors included). The chassis gets the accumulated impulses
/// once, after the sweeps. The same iteration as applying each change to the rigid body and
/// reading its point velocities back, at a tenth of the arithmetic; the numbers agree to
/// rounding.
class ConstraintVelocities {
 public:
  static constexpr int kMax = 2 * kMaxWheels;
  /// Adds constraint `c` (direction `dir`, point `at` from the CG) of `body`.
  void Add(int c, const btRigidBody& body, const btVector3& dir, const btVector3& at) {
    dir_[c] = dir;
    at_[c] = at;
    const btVector3 lf = body.getLinearFactor();
    dv_[c] = dir * lf * body.getInvMass();
    dw_[c] = body.getInvInertiaTensorWorld() * at.cross(dir * lf) * body.getAngularFactor();
    velocity_[c] = body.getVelocityInLocalPoint(at).dot(dir);
    active_[count_++] = c;
  }
  /// Fills K once every constraint is added.
  void Finish() {
    for (int i = 0; i < count_; ++i) {
      const int k = active_[i];
      for (int j = 0; j < count_; ++j) {
        const int c = active_[j];
        k_[k][c] = dir_[k].dot(dv_[c] + dw_[c].cross(at_[k]));
      }
    }
  }
  /// Velocity along constraint `c` [m/s].
  double Velocity(int c) const { return velocity_[c]; }
  /// An impulse change `x` [N s] along constraint `c`.
  void Apply(int c, double x) {
    for (int i = 0; i < count_; ++i) velocity_[active_[i]] += k_[active_[i]][c] * x;
  }

 private:
  // Only the entries of added constraints are ever read (no zeroing: a step solves it twice).
  std::array<btVector3, kMax> dir_, at_, dv_, dw_;
  std::array<double, kMax> velocity_;
  std::array<std::array<double, kMax>, kMax> k_;
  std::array<int, kMax> active_;
  int count_ = 0;
};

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
  // Constraint 2i: wheel i's lateral direction at its roll centre; 2i + 1: its forward direction
  // at the ground.
  ConstraintVelocities constraints;
  for (int i = 0; i < n; ++i) {
    if (!on_ground[i]) continue;
    constraints.Add(2 * i, chassis, axle[i], rel_pos[i]);
    if (rolling) constraints.Add(2 * i + 1, chassis, forward[i], ground_pos[i]);
  }
  constraints.Finish();
  // One wheel direction's Coulomb step: the impulse that would stop the contact point's velocity
  // along constraint `c`, accumulated and clamped to the limit; returns the change applied [N s].
  auto solve = [&](int c, double mass, double limit, double& accumulated) {
    const double clamped = std::clamp(accumulated - constraints.Velocity(c) * mass, -limit, limit);
    const double change = clamped - accumulated;
    if (change != 0.0) constraints.Apply(c, change);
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
      largest_change =
          std::max(largest_change, solve(2 * i, mass_kg[i], limit_N_s[i], accumulated_N_s[i]));
      if (rolling) {
        largest_change = std::max(largest_change, solve(2 * i + 1, forward_mass_kg[i],
                                                        forward_limit_N_s[i], forward_N_s[i]));
      }
      if (locked[i]) {
        // A locked wheel: both impulses together inside the circle, against the sliding velocity.
        const double total_N_s = std::hypot(accumulated_N_s[i], forward_N_s[i]);
        if (total_N_s > circle_N_s[i]) {
          const double scale = circle_N_s[i] / total_N_s;
          const double lateral_change = accumulated_N_s[i] * (scale - 1.0);
          const double forward_change = forward_N_s[i] * (scale - 1.0);
          constraints.Apply(2 * i, lateral_change);
          constraints.Apply(2 * i + 1, forward_change);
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
    chassis.applyImpulse(axle[i] * accumulated_N_s[i], rel_pos[i]);
    if (rolling) chassis.applyImpulse(forward[i] * forward_N_s[i], ground_pos[i]);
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
