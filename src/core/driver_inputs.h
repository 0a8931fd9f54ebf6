// What each vehicle's driver does during the run, sections [bullet.driver] and [target.driver] of
// a scene (docs/driver-inputs.md): a braking demand as a deceleration, a drive force at one axle,
// the window in which they act, locked brakes, and table forms for demands that vary in time. None
// is on by default, so a scene without these sections runs as before. SI inside.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace sideswipe::core {

/// One vehicle's driver inputs.
struct DriverInputs {
  enum class Axle { kFront = 0, kRear = 1 };
  /// Constant braking demand as a deceleration [m/s^2] (brake_g); 0 without brakes.
  double brake_mps2 = 0.0;
  /// Braking demand in time, (t [s], deceleration [m/s^2]) rows, linear between them and held at
  /// the end values outside (brake_g_table); replaces brake_mps2 when given.
  std::vector<std::pair<double, double>> brake_table_s_mps2;
  /// Share of the braking force on the front axle [-]; negative: from the axle loads at the
  /// demanded deceleration (b + h*z)/L, which brings both axles to their limits together.
  double brake_front_share = -1.0;
  /// Constant drive force at the driven axle [N] (drive_force_<unit>); 0 without drive.
  double drive_force_N = 0.0;
  /// Drive force in time, (t [s], force [N]) rows (drive_force_<unit>_table).
  std::vector<std::pair<double, double>> drive_table_s_N;
  Axle driven_axle = Axle::kFront;
  double start_s = 0.0;  ///< The inputs act from here [s] (first contact is t = 0).
  double end_s = std::numeric_limits<double>::infinity();  ///< ... to here [s].
  /// Wheels locked for the whole run (a parked car, or a panic stop): every axle slides at
  /// mu times its load along its sliding velocity, or holds while the car is at rest.
  bool brakes_locked = false;
  std::string source;  ///< "file: bullet.driver" for messages ("" when not given).
  /// Front-wheel steering angle [rad], positive to the right (body y) (steer_deg); acts over the
  /// whole run, not only in the window of brakes and drive. Needs the brush tires.
  double steer_rad = 0.0;
  /// Steering in time, (t [s], angle [rad]) rows (steer_deg_table); replaces steer_rad when given.
  std::vector<std::pair<double, double>> steer_table_s_rad;

  bool BrakesOn() const { return brakes_locked || brake_mps2 > 0.0 || !brake_table_s_mps2.empty(); }
  bool DriveOn() const { return drive_force_N > 0.0 || !drive_table_s_N.empty(); }
  /// Brakes or drive (the longitudinal inputs the driven-vehicle solve handles).
  bool Any() const { return BrakesOn() || DriveOn(); }
  bool SteerOn() const { return steer_rad != 0.0 || !steer_table_s_rad.empty(); }
  /// Front-wheel angle at t [rad].
  double Steer_rad(double t_s) const;
  /// The inputs act at time t (inside [start_s, end_s)).
  bool Active(double t_s) const { return t_s >= start_s && t_s < end_s; }
  /// Braking demand at t from the constant or the table, whatever the window [m/s^2].
  double BrakeDemand_mps2(double t_s) const;
  /// Drive force at t from the constant or the table, whatever the window [N].
  double DriveDemand_N(double t_s) const;
  /// Braking demand at t, 0 outside the window [m/s^2] (locked: not a demand; see brakes_locked).
  double Brake_mps2(double t_s) const;
  /// Drive force at t, 0 outside the window [N].
  double DriveForce_N(double t_s) const;
  /// Largest braking demand over the run [m/s^2].
  double PeakBrake_mps2() const;
};

/// Linear interpolation in (x, y) rows with increasing x, held at the end values outside.
double InterpolateRows(const std::vector<std::pair<double, double>>& rows, double x);

}  // namespace sideswipe::core
