// Table 1 of the paper, solved in closed form for each pair of axle modes: see tire_axle.h.
#include "analytic/tire_axle.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace sideswipe::analytic {

AxleModel AxleModel::FromVehicle(const core::VehicleParams& vehicle, double mu_tire) {
  AxleModel m;
  m.mass_kg = vehicle.mass_kg;
  m.yaw_inertia_kgm2 = vehicle.yaw_inertia_kgm2;
  m.a_m = vehicle.cg_to_front_axle_m;
  m.b_m = vehicle.CgToRearAxle_m();
  const double weight_N = vehicle.mass_kg * core::units::kG_mps2;
  const double wheelbase_m = m.a_m + m.b_m;
  m.front_limit_N = mu_tire * weight_N * m.b_m / wheelbase_m;  // eq. 4a
  m.rear_limit_N = mu_tire * weight_N * m.a_m / wheelbase_m;   // eq. 4b
  m.mu_tire = mu_tire;
  m.weight_N = weight_N;
  m.cg_height_m = vehicle.cg_height_m;
  return m;
}

AxleLoads StaticAxleLoads(const AxleModel& model) {
  const double wheelbase_m = model.a_m + model.b_m;
  return {model.weight_N * model.b_m / wheelbase_m, model.weight_N * model.a_m / wheelbase_m};
}

AxleLoads WithLongitudinalTransfer(const AxleLoads& loads, const AxleModel& model,
                                   double tire_fx_N) {
  const double shift_N = tire_fx_N * model.cg_height_m / (model.a_m + model.b_m);
  const double total_N = loads.front_N + loads.rear_N;
  const double front_N = std::clamp(loads.front_N - shift_N, 0.0, total_N);
  return {front_N, total_N - front_N};
}

double LateralLimit_N(double mu, double load_N, double fx_N) {
  const double circle_N = mu * std::max(load_N, 0.0);
  return std::sqrt(std::max(circle_N * circle_N - fx_N * fx_N, 0.0));
}

AxleResponse SolveAxleForces(const AxleModel& model, AxleMode front, AxleMode rear,
                             const BodyWrench& w, double u_mps, double r_radps) {
  const bool off = model.TiresOff();
  std::array<AxleLateral, 2> lateral;
  lateral[0].grip = front == AxleMode::kGrip && !off;
  lateral[1].grip = rear == AxleMode::kGrip && !off;
  lateral[0].force_N = lateral[0].grip || off ? 0.0 : SlipSign(front) * model.front_limit_N;
  lateral[1].force_N = lateral[1].grip || off ? 0.0 : SlipSign(rear) * model.rear_limit_N;
  return SolveAxleForces(model, lateral, w, u_mps, r_radps);
}

AxleResponse SolveAxleForces(const AxleModel& model, const std::array<AxleLateral, 2>& lateral,
                             const BodyWrench& w, double u_mps, double r_radps) {
  const double m = model.mass_kg;
  const double iz = model.yaw_inertia_kgm2;
  const double a = model.a_m;
  const double b = model.b_m;
  const double centripetal_N = m * u_mps * r_radps;  // m*u*r
  AxleResponse out;
  out.ax_mps2 = w.fx_N / m;
  const bool front_grip = lateral[0].grip;
  const bool rear_grip = lateral[1].grip;
  double ff = front_grip ? 0.0 : lateral[0].force_N;
  double fr = rear_grip ? 0.0 : lateral[1].force_N;
  double v_dot = 0.0;
  double r_dot = 0.0;
  if (front_grip && rear_grip) {
    // dv/dt = dr/dt = 0: axle forces from the moment balances about each axle.
    const double q = centripetal_N - w.fy_N;  // F_f + F_r
    ff = (b * q - w.mz_Nm) / (a + b);
    fr = (a * q + w.mz_Nm) / (a + b);
  } else if (!front_grip && rear_grip) {
    // Turns about the rear axle: dv/dt = b*dr/dt (eq. 5a).
    r_dot = (w.mz_Nm + (a + b) * ff + b * w.fy_N - b * centripetal_N) / (iz + m * b * b);
    v_dot = b * r_dot;
    fr = m * (v_dot + u_mps * r_radps) - w.fy_N - ff;
  } else if (front_grip && !rear_grip) {
    // Turns about the front axle: dv/dt = -a*dr/dt (docs/model.md's reading of eq. 5b).
    r_dot = (w.mz_Nm - a * w.fy_N + a * centripetal_N - (a + b) * fr) / (iz + m * a * a);
    v_dot = -a * r_dot;
    ff = m * (v_dot + u_mps * r_radps) - w.fy_N - fr;
  } else {
    // Both slipping: sums of forces and moments about the CG.
    v_dot = (w.fy_N + ff + fr) / m - u_mps * r_radps;
    r_dot = (w.mz_Nm + a * ff - b * fr) / iz;
  }
  out.v_dot_mps2 = v_dot;
  out.r_dot_radps2 = r_dot;
  out.ay_mps2 = v_dot + u_mps * r_radps;
  out.front_force_N = ff;
  out.rear_force_N = fr;
  return out;
}

}  // namespace sideswipe::analytic
