// Rolling resistance of a vehicle's tires (docs/measured-data.md `rolling_resistance`): a
// longitudinal force F_x = -c_rr*W*sign(u) while it rolls; at rest it is static friction, whatever
// holds du/dt = 0, as long as |F_x| <= c_rr*W. The run loop switches between the three modes on
// events (u reaching zero; the holding force reaching its limit), so the force never chatters.
#pragma once

#include <cmath>

namespace sideswipe::analytic {

/// Longitudinal tire mode of one vehicle.
enum class RollMode { kFree = 0, kForward = 1, kBackward = -1, kRest = 2 };

/// Rolling force [N] of a rolling vehicle (kForward/kBackward) with limit `limit_N` = c_rr*W.
inline double RollingForce_N(RollMode mode, double limit_N) {
  if (mode == RollMode::kForward) return -limit_N;
  if (mode == RollMode::kBackward) return limit_N;
  return 0.0;
}

/// Direction a vehicle at rest starts to roll when the holding force `required_N` exceeds its
/// limit: against that force.
inline RollMode RollDirection(double required_N) {
  return required_N <= 0.0 ? RollMode::kForward : RollMode::kBackward;
}

}  // namespace sideswipe::analytic
