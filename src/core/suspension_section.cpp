// The [suspension] section (see suspension_section.h).
#include "core/suspension_section.h"

#include <utility>

#include "core/errors.h"

namespace sideswipe::core {

SuspensionParams SuspensionFrom(
    const std::function<std::optional<double>(std::string_view base)>& number) {
  SuspensionParams p;
  const char* prefix[2] = {"bullet_", "target_"};
  for (int v = 0; v < 2; ++v) {
    RideTuning& r = p.ride[v];
    r.frequency_hz = number(std::string(prefix[v]) + "ride_frequency")
                         .value_or(number("ride_frequency").value_or(r.frequency_hz));
    r.damping_ratio = number(std::string(prefix[v]) + "damping_ratio")
                          .value_or(number("damping_ratio").value_or(r.damping_ratio));
  }
  p.roll_centre_front_m = number("roll_centre_height_front").value_or(p.roll_centre_front_m);
  p.roll_centre_rear_m = number("roll_centre_height_rear").value_or(p.roll_centre_rear_m);
  p.anti_roll_share = number("anti_roll_share").value_or(p.anti_roll_share);
  return p;
}

void RejectMovedScene3dKey(std::string_view key, const std::string& where) {
  const std::pair<std::string_view, std::string_view> moved[] = {
      {"suspension_frequency", "suspension.ride_frequency_hz"},
      {"suspension_damping_ratio", "suspension.damping_ratio"},
  };
  for (const auto& m : moved) {
    if (key.starts_with(m.first)) {
      throw InputError(where, "a key that moved to [suspension]",
                       std::string(m.second) +
                           " (the suspension data both the 3-D scene and the planar body roll "
                           "read, docs/body-roll.md)");
    }
  }
}

}  // namespace sideswipe::core
