// Corner-on-side contact kinematics: see contact_geometry.h for the formulas.
#include "analytic/contact_geometry.h"

namespace sideswipe::analytic {

ContactKinematics ComputeContactKinematics(const ContactPairGeometry& g,
                                           const PlanarBodyState& bullet,
                                           const PlanarBodyState& target, const HeadingTrig& trig) {
  ContactKinematics k;
  const double cb = trig.cos_bullet, sb = trig.sin_bullet;
  const double ct = trig.cos_target, st = trig.sin_target;
  // Corner offset from the bullet CG, inertial: rho = R_b c_b.
  const double rho_x = cb * g.corner_x_m - sb * g.corner_y_m;
  const double rho_y = sb * g.corner_x_m + cb * g.corner_y_m;
  // Corner velocity, inertial: V_b + r_b J rho.
  const double vbx = cb * bullet.u_mps - sb * bullet.v_mps - bullet.r_radps * rho_y;
  const double vby = sb * bullet.u_mps + cb * bullet.v_mps + bullet.r_radps * rho_x;
  const double vtx = ct * target.u_mps - st * target.v_mps;
  const double vty = st * target.u_mps + ct * target.v_mps;
  const double dx = bullet.x_m + rho_x - target.x_m;
  const double dy = bullet.y_m + rho_y - target.y_m;
  k.p_x_m = ct * dx + st * dy;
  k.p_y_m = -st * dx + ct * dy;
  const double rel_x = ct * (vbx - vtx) + st * (vby - vty);
  const double rel_y = -st * (vbx - vtx) + ct * (vby - vty);
  // dp/dt = R_t^T dV - r_t J p, with J p = (-p_y, p_x).
  k.p_dot_x_mps = rel_x + target.r_radps * k.p_y_m;
  k.p_dot_y_mps = rel_y - target.r_radps * k.p_x_m;
  k.overlap_m = g.sigma * k.p_y_m + g.half_width_m;
  k.overlap_rate_mps = g.sigma * k.p_dot_y_mps;
  k.tangential_slip_mps = k.p_dot_x_mps - g.sigma * target.r_radps * k.overlap_m;
  k.theta_rad = bullet.psi_rad - target.psi_rad;
  k.cos_theta = cb * ct + sb * st;  // cos(psi_b - psi_t)
  k.sin_theta = sb * ct - cb * st;  // sin(psi_b - psi_t)
  k.contact_point_y_m = -g.sigma * g.half_width_m;
  return k;
}

double TangentialSlipRate(const ContactPairGeometry& g, const ContactKinematics& k,
                          const PlanarBodyState& bullet, const PlanarBodyState& target,
                          const BodyAcceleration& ab, const BodyAcceleration& at) {
  const double rb = bullet.r_radps;
  // Corner acceleration in the bullet frame: a_b + dr/dt J c - r^2 c.
  const double acx = ab.ax_mps2 - ab.r_dot_radps2 * g.corner_y_m - rb * rb * g.corner_x_m;
  const double acy = ab.ay_mps2 + ab.r_dot_radps2 * g.corner_x_m - rb * rb * g.corner_y_m;
  // x-component of R(theta) * (acx, acy).
  const double corner_in_target_x = k.cos_theta * acx - k.sin_theta * acy;
  const double rt = target.r_radps;
  return corner_in_target_x - at.ax_mps2 + rt * k.p_dot_y_mps + rt * rt * k.p_x_m +
         at.r_dot_radps2 * k.contact_point_y_m;
}

}  // namespace sideswipe::analytic
