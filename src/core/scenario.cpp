// Scenario helpers (see scenario.h).
#include "core/scenario.h"

#include <algorithm>
#include <cmath>

namespace sideswipe::core {

double ImpactConfig::ClosingSpeed_mps() const {
  const double vb = approach_speed_mps, vt = target_speed_mps;
  return std::sqrt(std::max(0.0, vb * vb + vt * vt - 2.0 * vb * vt * std::cos(approach_angle_rad)));
}

}  // namespace sideswipe::core
