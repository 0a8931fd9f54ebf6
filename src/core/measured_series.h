// Measured time series of a case (docs/measured-data.md "Time series: CSV"): '#' comment lines, a
// header of `<quantity>_<unit>` columns in any order and any subset, `t_s` required (negative times
// are pre-contact samples), empty fields are missing samples, sampling may be uneven. Values are
// converted to SI on reading. Unknown columns are kept out with a warning; every malformed input
// is an InputError naming the file, line, column, value and what was expected.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sideswipe::core {

/// The channels of docs/measured-data.md.
enum class MeasuredChannel {
  kTargetAx,       ///< target_ax_g: target CG a_x, body frame [m/s^2]
  kTargetAy,       ///< target_ay_g [m/s^2]
  kBulletAx,       ///< bullet_ax_g [m/s^2]
  kBulletAy,       ///< bullet_ay_g [m/s^2]
  kTargetYawRate,  ///< target_yaw_rate_dps, clockwise from above positive [rad/s]
  kBulletYawRate,  ///< bullet_yaw_rate_dps [rad/s]
  kTargetVx,       ///< target_vx_kph: forward velocity, body frame [m/s]
  kBulletVx,       ///< bullet_vx_kph [m/s]
  kContactFn,      ///< contact_fn_N: normal force on the target, into its side [N]
  kContactFt,      ///< contact_ft_N: force on the target along its side [N]
  kContactS,       ///< contact_s_m: contact position along the side, target-frame x [m]
  kChannelCount
};

inline constexpr int kMeasuredChannelCount = static_cast<int>(MeasuredChannel::kChannelCount);

/// Most rows a measured CSV may hold (docs/input-bounds.md): 100 s at 10 kHz, far more than a
/// sideswipe's record; the diagnosis's work grows with it.
inline constexpr std::size_t kMaxMeasuredRows = 1000000;

/// Column name of a channel, e.g. "target_ax_g".
const char* ChannelColumn(MeasuredChannel channel);
/// Factor from the column's unit to SI.
double ChannelToSi(MeasuredChannel channel);

struct MeasuredSeries {
  std::string source;       ///< File it was read from.
  std::vector<double> t_s;  ///< Sample times, strictly increasing [s].
  /// Per channel: values in SI (NaN where the sample is missing); empty when the column is absent.
  std::array<std::vector<double>, kMeasuredChannelCount> values;
  std::vector<std::string> warnings;  ///< e.g. ignored unknown columns.

  bool Has(MeasuredChannel c) const { return !values[static_cast<int>(c)].empty(); }
  const std::vector<double>& Of(MeasuredChannel c) const { return values[static_cast<int>(c)]; }
};

/// Parses CSV text; `source` names it in errors ("file.csv").
MeasuredSeries ParseMeasuredCsv(const std::string& text, const std::string& source);

/// Reads and parses a CSV file.
MeasuredSeries ReadMeasuredCsv(const std::string& path);

}  // namespace sideswipe::core
