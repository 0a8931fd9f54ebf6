// The impulse model beside the paper's spring model (issue 13; docs/impulse-model.md): for each
// staged test, the target delta-V of an instantaneous impulse at a sliding ratio mu and at the
// sticking ratio, against the test and the spring model, and the pulse quantities only the spring
// model has (peak a_x, time to common velocity), for the report's section and the lead's table.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"

namespace sideswipe::studies {

struct ImpulseComparisonRow {
  std::string id;
  std::optional<double> test_delta_v_mps;   ///< Measured target delta-V [m/s].
  std::optional<double> test_peak_ax_mps2;  ///< Measured target peak a_x [m/s^2].
  std::optional<double> test_duration_s;    ///< Measured contact duration [s].
  double spring_delta_v_mps = 0.0;          ///< Spring model target delta-V [m/s].
  double spring_peak_ax_mps2 = 0.0;         ///< Spring model filtered target peak a_x [m/s^2].
  double spring_duration_s = 0.0;           ///< Spring model time to common velocity [s].
  double sliding_delta_v_mps = 0.0;         ///< Impulse, ratio mu: target delta-V [m/s].
  double sticking_delta_v_mps = 0.0;        ///< Impulse, sticking ratio: target delta-V [m/s].
  double sticking_ratio = 0.0;              ///< |P_t/P_n| that sticking needs [-].
};

struct ImpulseComparison {
  double mu = 0.5;           ///< Sliding ratio bound [-].
  double restitution = 0.0;  ///< e of every impulse run [-].
  std::vector<ImpulseComparisonRow> rows;
};

/// Runs each of `tests` with the spring model and with the impulse model (restitution 0) at
/// sliding ratio `mu` and at the sticking ratio, through models::Run. Throws what the runs throw.
ImpulseComparison CompareImpulseModel(const std::vector<core::Scenario>& tests, double mu = 0.5);

}  // namespace sideswipe::studies
