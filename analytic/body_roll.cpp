// Body roll on the suspension: see body_roll.h.
#include "analytic/body_roll.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/errors.h"
#include "core/units.h"

namespace sideswipe::analytic {

BodyRollModel BodyRollModel::Of(const core::VehicleParams& v, const core::RideTuning& ride,
                                const core::SuspensionParams& suspension,
                                const std::string& where) {
  BodyRollModel m;
  m.mass_kg = v.mass_kg;
  m.roll_inertia_kgm2 = v.roll_inertia_kgm2;
  m.cg_height_m = v.cg_height_m;
  m.roll_centre_front_m = suspension.roll_centre_front_m;
  m.roll_centre_rear_m = suspension.roll_centre_rear_m;
  m.a_m = v.cg_to_front_axle_m;
  m.b_m = v.CgToRearAxle_m();
  m.track_front_m = v.track_front_m;
  m.track_rear_m = v.track_rear_m;
  m.clearance_m = v.ground_clearance_m;
  m.body_height_m = v.body_height_m;
  m.half_width_m = 0.5 * v.width_m;
  const double wheelbase_m = m.a_m + m.b_m;
  const double omega = 2.0 * std::numbers::pi * ride.frequency_hz;
  // Corner springs k_i = m_i omega^2 at +/- t/2: sum k_i (t/2)^2 per axle.
  const double front_m2 = m.b_m * m.track_front_m * m.track_front_m / (4.0 * wheelbase_m);
  const double rear_m2 = m.a_m * m.track_rear_m * m.track_rear_m / (4.0 * wheelbase_m);
  const double springs = omega * omega * m.mass_kg * (front_m2 + rear_m2);
  m.stiffness_Nm_per_rad = springs / (1.0 - suspension.anti_roll_share);
  m.damping_Nm_s_per_rad = 2.0 * ride.damping_ratio * omega * m.mass_kg * (front_m2 + rear_m2);
  m.front_stiffness_share = front_m2 / (front_m2 + rear_m2);
  const double overturning = m.mass_kg * core::units::kG_mps2 * m.Arm_m();
  if (!(m.stiffness_Nm_per_rad > overturning)) {
    std::ostringstream value, expected;
    value << ride.frequency_hz << " Hz (roll stiffness " << m.stiffness_Nm_per_rad << " N m/rad)";
    expected << "a ride frequency whose roll stiffness exceeds gravity's overturning m*g*h = "
             << overturning << " N m/rad (body_roll needs a static roll angle)";
    throw core::InputError(where, value.str(), expected.str());
  }
  return m;
}

double BodyRollModel::StaticRoll_rad(double force_N, double height_m) const {
  const double net = stiffness_Nm_per_rad - mass_kg * core::units::kG_mps2 * Arm_m();
  return force_N * (height_m - RollCentreAt_m(0.0)) / net;
}

RollCoupling CoupleRoll(const BodyRollModel& m, double phi, double phi_rate, double fy_N,
                        double contact_roll_Nm) {
  RollCoupling c;
  const double h = m.Arm_m();
  const double j = m.AxisInertia_kgm2();
  const double s = std::sin(phi);
  c.coupling_kgm = m.mass_kg * h * std::cos(phi);
  c.roll_moment_Nm = contact_roll_Nm + m.mass_kg * core::units::kG_mps2 * h * s -
                     m.stiffness_Nm_per_rad * phi - m.damping_Nm_s_per_rad * phi_rate;
  c.effective_mass_kg = m.mass_kg - c.coupling_kgm * c.coupling_kgm / j;
  c.lateral_force_N =
      fy_N - c.coupling_kgm * c.roll_moment_Nm / j + m.mass_kg * h * s * phi_rate * phi_rate;
  return c;
}

ContactHeight ContactHeightOf(const BodyRollModel& bullet, const BodyRollModel& target,
                              double corner_y_m, double side_y_m, double bullet_phi,
                              double target_phi) {
  ContactHeight h;
  // A point at body y rises by -y sin(phi) (right side down positive).
  h.corner_rise_m = -corner_y_m * std::sin(bullet_phi);
  h.door_rise_m = -side_y_m * std::sin(target_phi);
  const double low =
      std::max(bullet.clearance_m + h.corner_rise_m, target.clearance_m + h.door_rise_m);
  const double high = std::min(bullet.clearance_m + bullet.body_height_m + h.corner_rise_m,
                               target.clearance_m + target.body_height_m + h.door_rise_m);
  h.height_m = 0.5 * (low + high);
  return h;
}

AxleWheelLoads WheelLoads(const BodyRollModel& m, bool front, double phi, double phi_rate,
                          double axle_force_N) {
  const double wheelbase_m = m.a_m + m.b_m;
  const double axle_N = m.mass_kg * core::units::kG_mps2 * (front ? m.b_m : m.a_m) / wheelbase_m;
  const double share = front ? m.front_stiffness_share : 1.0 - m.front_stiffness_share;
  const double track_m = front ? m.track_front_m : m.track_rear_m;
  const double rc_m = front ? m.roll_centre_front_m : m.roll_centre_rear_m;
  // Right side down (phi > 0) loads the right wheels; a force toward +y at the roll centre
  // (on the body, from the ground) tips the body toward -y about the ground and loads the left.
  const double moment_Nm =
      share * (m.stiffness_Nm_per_rad * phi + m.damping_Nm_s_per_rad * phi_rate) -
      axle_force_N * rc_m;
  const double transfer_N = moment_Nm / track_m;
  return {0.5 * axle_N - transfer_N, 0.5 * axle_N + transfer_N};
}

}  // namespace sideswipe::analytic
