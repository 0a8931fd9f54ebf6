// Body roll on the suspension (docs/body-roll.md; issue 16): each vehicle's body rolls by phi
// (right side down positive, as the 3-D scene's roll channel) about a roll axis along body x at the
// roll-centre height h_rc (front and rear from the scene's [suspension] section, interpolated along
// the wheelbase). The planar state (x, y, psi, u, v, r) is the roll axis' point under the CG; the
// CG stands h = h_cg - h_rc above it and moves by h*sin(phi) along body y. The whole mass rolls
// (the 3-D scene's wheels are massless rays and the vehicle file's roll inertia is the whole
// car's). Roll stiffness and damping come from the corner springs (each carries its static load at
// the ride frequency f, damping ratio zeta, the 3-D scene's tuning, scenes/vehicle_body.h):
//   K_springs = (2 pi f)^2 m (b t_f^2 + a t_r^2) / (4 L),  C = 2 zeta (2 pi f) m (b t_f^2 + a
//   t_r^2)/(4 L)
// and K = K_springs / (1 - anti_roll_share). Equations (body frame, a_y = dv/dt + u r of the axis
// point, J = I_x + m h^2):
//   m a_y + m h (cos(phi) phi'' - sin(phi) phi'^2) = F_y + F_f + F_r
//   J phi'' + m h cos(phi) a_y = M_c + m g h sin(phi) - K phi - C phi'
// with M_c the contact force's roll moment F_y,c (h_c - h_rc(x_c)) at the contact height h_c. The
// roll equation eliminated, the lateral one is Table 1's with the effective mass
//   m_eff = m - (m h cos(phi))^2 / J  and lateral force  F_y - (m h cos(phi)/J) M_phi + m h
//   sin(phi) phi'^2,
// M_phi the right-hand side of the roll equation: tire_axle.h solves it unchanged (affine in the
// wrench, as the stick solve needs). The contact height is the middle of the band where the two
// body boxes (ground clearance to clearance + body height) overlap, each moved by its roll at its
// side (the struck door rises by (w_t/2) sin(phi_t) as the target rolls away: the trace drops);
// the struck side and the striking corner move along body y by (h_c - h_rc) sin(phi) at that
// height. Lateral load transfer per axle (roll moment of the springs and bars, and the axle's
// lateral force at its roll centre, over the track) is reported per wheel; with the rig's Coulomb
// tires an axle's limit mu*(W_left + W_right) does not change with it (docs/body-roll.md).
#pragma once

#include "analytic/tire_axle.h"
#include "core/scenario.h"

namespace sideswipe::analytic {

/// Constants of one vehicle's roll.
struct BodyRollModel {
  double mass_kg = 0.0;                ///< Rolling mass m (the whole vehicle) [kg].
  double roll_inertia_kgm2 = 0.0;      ///< I_x about the CG [kg m^2].
  double cg_height_m = 0.0;            ///< h_cg [m].
  double roll_centre_front_m = 0.0;    ///< h_rc at the front axle [m].
  double roll_centre_rear_m = 0.0;     ///< h_rc at the rear axle [m].
  double a_m = 0.0, b_m = 0.0;         ///< CG to the front and rear axle [m].
  double stiffness_Nm_per_rad = 0.0;   ///< K, springs and bars [N m/rad].
  double damping_Nm_s_per_rad = 0.0;   ///< C [N m s/rad].
  double front_stiffness_share = 0.5;  ///< Front axle's share of K (and of C) [-].
  double track_front_m = 0.0, track_rear_m = 0.0;
  double clearance_m = 0.0;    ///< Bottom of the body box above ground [m].
  double body_height_m = 0.0;  ///< Height of the body box [m].
  double half_width_m = 0.0;   ///< Half the body width [m].

  /// From the vehicle, its ride tuning and the [suspension] section. Throws core::InputError
  /// naming `where` (the ride-frequency key) when the roll stiffness does not exceed gravity's
  /// overturning m*g*h: no static roll angle would exist.
  static BodyRollModel Of(const core::VehicleParams& vehicle, const core::RideTuning& ride,
                          const core::SuspensionParams& suspension, const std::string& where);

  /// Roll-centre height at body x [m] (linear between the axles).
  double RollCentreAt_m(double x_m) const {
    return roll_centre_front_m +
           (roll_centre_rear_m - roll_centre_front_m) * (a_m - x_m) / (a_m + b_m);
  }
  /// CG height above the roll axis h [m].
  double Arm_m() const { return cg_height_m - RollCentreAt_m(0.0); }
  /// J = I_x + m h^2 [kg m^2].
  double AxisInertia_kgm2() const { return roll_inertia_kgm2 + mass_kg * Arm_m() * Arm_m(); }
  /// Static roll angle under a steady lateral force F at height h_c on a gripping vehicle (the
  /// tires hold it at the roll axis): F (h_c - h_rc) / (K - m g h) [rad], small angles.
  double StaticRoll_rad(double force_N, double height_m) const;
};

/// The roll terms of one vehicle at (phi, phi'): what SolveAxleForces needs and what gives phi''.
struct RollCoupling {
  double effective_mass_kg = 0.0;  ///< m_eff [kg].
  double lateral_force_N = 0.0;    ///< Effective lateral force (F_y replaced) [N].
  double roll_moment_Nm = 0.0;     ///< M_phi, the roll equation's right-hand side [N m].
  double coupling_kgm = 0.0;       ///< m h cos(phi) [kg m].

  /// phi'' from the solved lateral acceleration a_y of the axis point [rad/s^2].
  double RollAcceleration(double ay_mps2, double axis_inertia_kgm2) const {
    return (roll_moment_Nm - coupling_kgm * ay_mps2) / axis_inertia_kgm2;
  }
};

/// The coupling under body-y force `fy_N` (all of it, at the CG) and contact roll moment
/// `contact_roll_Nm` (about the roll axis, what the contact's height adds to that).
RollCoupling CoupleRoll(const BodyRollModel& model, double phi_rad, double phi_rate_radps,
                        double fy_N, double contact_roll_Nm);

/// Heights of the contact band of the two body boxes, each rolled: the bullet's corner edge at
/// body y `corner_y_m`, the target's struck side at body y `side_y_m` [m].
struct ContactHeight {
  double height_m = 0.0;       ///< Middle of the band where the boxes overlap, above ground [m].
  double door_rise_m = 0.0;    ///< Rise of the target's struck side by its roll [m].
  double corner_rise_m = 0.0;  ///< Rise of the bullet's corner by its roll [m].
  /// How far the contact sits lower on the door than at zero roll [m]: door rise - corner rise.
  double TraceDrop_m() const { return door_rise_m - corner_rise_m; }
};
ContactHeight ContactHeightOf(const BodyRollModel& bullet, const BodyRollModel& target,
                              double corner_y_m, double side_y_m, double bullet_phi_rad,
                              double target_phi_rad);

/// Left and right wheel loads of one axle under roll [N]: the axle's static load shared half and
/// half, moved by the axle's share of the suspension's roll moment and by the axle's lateral force
/// at its roll centre, over its track (left = -y side).
struct AxleWheelLoads {
  double left_N = 0.0;
  double right_N = 0.0;
};
AxleWheelLoads WheelLoads(const BodyRollModel& model, bool front, double phi_rad,
                          double phi_rate_radps, double axle_force_N);

}  // namespace sideswipe::analytic
