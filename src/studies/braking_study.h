// What braking does to the reconstruction (issue 13; docs/driver-inputs.md "The braking study"):
// for O3 and O6, the target free, braked at 0.15 g and 0.3 g and with its brakes locked, the
// spring model's target peak a_x, delta-V, contact duration and sliding distance at the test's own
// speed, and the approach speed that reproduces the measured damage with those brakes (the
// speed-for-angle solve at the test's angle, speed_for_angle.h, the one root finder).
#pragma once

#include <string>
#include <vector>

#include "core/scenario.h"
#include "studies/speed_for_angle.h"

namespace sideswipe::studies {

/// One braking case of the study.
struct BrakingCase {
  std::string label;           ///< "free", "0.15 g", "0.3 g", "locked".
  double brake_mps2 = 0.0;     ///< Target braking demand [m/s^2] (0: free or locked).
  bool brakes_locked = false;  ///< Target wheels locked.
};

/// The four cases of the issue.
std::vector<BrakingCase> StudyBrakingCases();

struct BrakingRow {
  std::string id;                   ///< Test.
  BrakingCase braking;              ///< Case.
  double peak_ax_mps2 = 0.0;        ///< Target filtered peak a_x at the test's speed [m/s^2].
  double delta_v_mps = 0.0;         ///< Target delta-V at common velocity [m/s].
  double duration_s = 0.0;          ///< Contact duration [s].
  double sliding_distance_m = 0.0;  ///< Sliding distance [m].
  double test_speed_mps = 0.0;      ///< The test's approach speed [m/s].
  double measured_sliding_m = 0.0;  ///< What the speed solve matches [m].
  SpeedSolution speed;              ///< Approach speed that reproduces the measured damage.
};

struct BrakingStudy {
  std::vector<BrakingRow> rows;  ///< Test by test, each in StudyBrakingCases() order.
  int runs = 0;                  ///< Simulations run in total.
};

/// Runs the study on every test of `tests` whose id is O3 or O6 (others are skipped), through
/// models::Run with the spring model. Throws what the runs throw (InputError for a test without
/// the measured damage).
BrakingStudy RunBrakingStudy(const std::vector<core::Scenario>& tests);

/// The same on `scenario` alone, every case.
std::vector<BrakingRow> BrakingRows(const core::Scenario& scenario, int& runs);

}  // namespace sideswipe::studies
