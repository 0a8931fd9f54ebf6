// Geometry and kinematics of the corner-on-side contact (docs/model.md "Contact between the
// vehicles").
//
// Target frame: p = R(psi_t)^T (C - X_t) is the striking corner C seen from the target; the struck
// side is the line y = -sigma*w_t/2 with inward normal (0, sigma), sigma = +1 for the left side,
// -1 for the right. Overlap d = sigma*p_y + w_t/2; contact point P = (p_x, -sigma*w_t/2) (the
// corner's projection); s = p_x. With J(x, y) = (-y, x):
//   dp/dt = R_t^T (V_C - V_t) - r_t J p,   V_C = V_b + r_b J R_b c_b
//   relative tangential velocity against the target's material point at P:
//   v_t = dp_x/dt - sigma*r_t*d   (so a stuck contact drifts along the side at ds/dt = sigma*r_t*d)
//   its rate: dv_t/dt = [R(theta)(a_b + dr_b/dt J c_b - r_b^2 c_b)]_x - a_xt + r_t*dp_y/dt
//                       + r_t^2 p_x + (dr_t/dt) P_y
// where a_b, a_t are the accelerometer accelerations (body frame) and theta = psi_b - psi_t.
#pragma once

#include <cmath>

namespace sideswipe::analytic {

/// Planar pose and body velocities of one vehicle.
struct PlanarBodyState {
  double x_m = 0.0, y_m = 0.0, psi_rad = 0.0;      ///< Inertial CG position and heading.
  double u_mps = 0.0, v_mps = 0.0, r_radps = 0.0;  ///< Body velocities and yaw rate.
};

/// The corner and the side of one contact pair, fixed for a run.
struct ContactPairGeometry {
  double corner_x_m = 0.0;    ///< Bullet body-frame x of the striking corner (with any offset) [m].
  double corner_y_m = 0.0;    ///< Bullet body-frame y of the striking corner [m].
  double sigma = 1.0;         ///< +1: target's left side struck; -1: right side.
  double half_width_m = 0.0;  ///< Target half width [m].
  double side_front_x_m = 0.0;  ///< Target-frame x of the front end of the side [m].
  double side_rear_x_m = 0.0;   ///< Target-frame x of the rear end of the side [m].
  bool operator==(const ContactPairGeometry&) const = default;
};

/// Contact kinematics at one instant.
struct ContactKinematics {
  double p_x_m = 0.0, p_y_m = 0.0;              ///< Corner in the target frame [m].
  double p_dot_x_mps = 0.0, p_dot_y_mps = 0.0;  ///< Its rate in the target frame [m/s].
  double overlap_m = 0.0;                       ///< d [m].
  double overlap_rate_mps = 0.0;                ///< dd/dt [m/s].
  double tangential_slip_mps = 0.0;             ///< v_t [m/s].
  double theta_rad = 0.0;                       ///< psi_b - psi_t [rad].
  double cos_theta = 1.0, sin_theta = 0.0;
  double contact_point_y_m = 0.0;  ///< P_y in the target frame [m].
};

/// Cosine and sine of both headings, computed once per evaluation.
struct HeadingTrig {
  double cos_bullet = 1.0, sin_bullet = 0.0, cos_target = 1.0, sin_target = 0.0;
  static HeadingTrig Of(double psi_bullet_rad, double psi_target_rad) {
    return {std::cos(psi_bullet_rad), std::sin(psi_bullet_rad), std::cos(psi_target_rad),
            std::sin(psi_target_rad)};
  }
};

/// Computes the contact kinematics of `bullet` and `target`.
ContactKinematics ComputeContactKinematics(const ContactPairGeometry& geometry,
                                           const PlanarBodyState& bullet,
                                           const PlanarBodyState& target, const HeadingTrig& trig);
inline ContactKinematics ComputeContactKinematics(const ContactPairGeometry& geometry,
                                                  const PlanarBodyState& bullet,
                                                  const PlanarBodyState& target) {
  return ComputeContactKinematics(geometry, bullet, target,
                                  HeadingTrig::Of(bullet.psi_rad, target.psi_rad));
}

/// Newton's third law in the bullet frame (paper eq. 3, read as docs/model.md fixes it): the force
/// on the bullet is -R(theta)^T times the force (fx, fy) on the target, target frame [N].
inline void TargetToBulletForce(double cos_theta, double sin_theta, double fx_target_N,
                                double fy_target_N, double& fx_bullet_N, double& fy_bullet_N) {
  fx_bullet_N = -(cos_theta * fx_target_N + sin_theta * fy_target_N);
  fy_bullet_N = -(-sin_theta * fx_target_N + cos_theta * fy_target_N);
}

/// Accelerations of one body needed by the stick condition [m/s^2, m/s^2, rad/s^2].
struct BodyAcceleration {
  double ax_mps2 = 0.0, ay_mps2 = 0.0, r_dot_radps2 = 0.0;
};

/// dv_t/dt for the given accelerations (formula in the header comment).
double TangentialSlipRate(const ContactPairGeometry& geometry, const ContactKinematics& kin,
                          const PlanarBodyState& bullet, const PlanarBodyState& target,
                          const BodyAcceleration& bullet_acc, const BodyAcceleration& target_acc);

}  // namespace sideswipe::analytic
