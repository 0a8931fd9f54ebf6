// The speed-for-angle family (studies/speed_for_angle.h) as CSV.
#pragma once

#include <string>

#include "studies/speed_for_angle.h"

namespace sideswipe::report {

/// CSV of a family: angle_deg, approach_speed_kph, closing_speed_kph, sliding_distance_m,
/// evaluations, solved, note; for smac also speed_lo_kph, speed_hi_kph (the bracket) at the end.
std::string SpeedAngleCsv(const studies::SpeedAngleFamily& family);

}  // namespace sideswipe::report
