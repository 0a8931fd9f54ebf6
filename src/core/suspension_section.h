// The [suspension] section of a scene (docs/body-roll.md): the suspension data the 3-D scene's
// suspension mode and the planar body-roll effect ([effects] body_roll) share. Per vehicle a ride
// (heave) natural frequency and damping ratio (the keys without a prefix set both vehicles; the
// bullet_ / target_ keys replace them for one), the roll-centre heights at the front and rear axle,
// and the share of the roll stiffness the anti-roll bars add on top of the springs' (0: none).
// The 3-D scene's rigid mode keeps its own stiff tuning ([scene3d] rigid_*).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace sideswipe::core {

/// One vehicle's ride: each corner spring carries its static load at this natural frequency.
struct RideTuning {
  double frequency_hz = 1.5;   ///< Heave natural frequency [Hz], > 0.
  double damping_ratio = 0.3;  ///< Damping ratio of each corner [-].
};

struct SuspensionParams {
  std::array<RideTuning, 2> ride{};  ///< bullet, target.
  double roll_centre_front_m = 0.0;  ///< Roll-centre height above ground, front axle [m].
  double roll_centre_rear_m = 0.0;   ///< Roll-centre height above ground, rear axle [m].
  /// Share of the total roll stiffness the anti-roll bars carry [-], in [0, 1): the total is the
  /// springs' / (1 - share), split between the axles as the springs' is.
  double anti_roll_share = 0.0;
};

/// Builds the section from `number(base)`, the SI value of key `base` of [suspension] when the
/// scene (or a --set) gives it.
SuspensionParams SuspensionFrom(
    const std::function<std::optional<double>(std::string_view base)>& number);

/// Throws InputError at `where` (e.g. "scene.toml: scene3d.suspension_frequency_hz") when `key`
/// of [scene3d] is one that moved to [suspension], naming its new key.
void RejectMovedScene3dKey(std::string_view key, const std::string& where);

}  // namespace sideswipe::core
