// Driver inputs in time (see driver_inputs.h).
#include "core/driver_inputs.h"

#include <algorithm>

namespace sideswipe::core {

double InterpolateRows(const std::vector<std::pair<double, double>>& rows, double x) {
  if (rows.empty()) return 0.0;
  if (x <= rows.front().first) return rows.front().second;
  if (x >= rows.back().first) return rows.back().second;
  const auto next = std::upper_bound(rows.begin(), rows.end(), x,
                                     [](double v, const auto& row) { return v < row.first; });
  const auto prev = next - 1;
  const double w = (x - prev->first) / (next->first - prev->first);
  return prev->second + w * (next->second - prev->second);
}

double DriverInputs::BrakeDemand_mps2(double t_s) const {
  return brake_table_s_mps2.empty() ? brake_mps2 : InterpolateRows(brake_table_s_mps2, t_s);
}

double DriverInputs::DriveDemand_N(double t_s) const {
  return drive_table_s_N.empty() ? drive_force_N : InterpolateRows(drive_table_s_N, t_s);
}

double DriverInputs::Brake_mps2(double t_s) const {
  return Active(t_s) ? BrakeDemand_mps2(t_s) : 0.0;
}

double DriverInputs::DriveForce_N(double t_s) const {
  return Active(t_s) ? DriveDemand_N(t_s) : 0.0;
}

double DriverInputs::Steer_rad(double t_s) const {
  return steer_table_s_rad.empty() ? steer_rad : InterpolateRows(steer_table_s_rad, t_s);
}

double DriverInputs::PeakBrake_mps2() const {
  double peak = brake_mps2;
  for (const auto& row : brake_table_s_mps2) peak = std::max(peak, row.second);
  return peak;
}

}  // namespace sideswipe::core
