// The paper's untested claim, tested (paper, Discussion: were EDSMAC run iteratively to find the
// speed that reproduces the observed damage length, it would substantially overestimate the
// speed). For each test of a list (O2, O3, O4, O6: the original-bumper series, whose damage the
// paper compared with EDSMAC's), at one approach angle (15 deg, every test's), the approach speed
// at which the smac crush model at the scene's generic crush stiffnesses reproduces the measured
// damage length with its own crushed extent (a bracket of speeds where that extent steps, see
// staircase_root.h), against the test's speed and the speed at which the spring model, at the
// scene's generic stiffness, reproduces the measured sliding distance; and the target's peak a_x
// that the smac speed gives, against the measured one. Computed here, formatted by the report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/units.h"
#include "studies/speed_for_angle.h"

namespace sideswipe::studies {

struct EdsmacSpeedOptions {
  std::vector<std::string> tests = {"O2", "O3", "O4", "O6"};  ///< Test ids, in table order.
  double angle_rad = 15.0 * core::units::kDeg_rad;            ///< Approach angle of every solve.
  SpeedSolveOptions solve;  ///< Speed range and budget (the model is set per row).
};

/// One test's row.
struct EdsmacSpeedRow {
  std::string id;
  double test_speed_mps = 0.0;               ///< The test's approach speed [m/s].
  double measured_damage_m = 0.0;            ///< Measured damage length [m].
  std::optional<double> measured_peak_ax_g;  ///< Table 3 target peak a_x [g].
  SpeedSolution smac;                        ///< smac speed (bracket where the extent steps).
  double smac_peak_ax_mps2 = 0.0;      ///< Target filtered peak a_x at the smac speed [m/s^2].
  double smac_half_ray_width_m = 0.0;  ///< Half a ray's width at the crushed ends [m].
  SpeedSolution spring;                ///< spring speed for the sliding distance, scene k.
  double spring_k_N_per_m = 0.0;       ///< The scene's stiffness used [N/m].
  std::string error;                   ///< Why the row could not be computed ("" when it was).
};

struct EdsmacSpeedStudy {
  double angle_rad = 0.0;  ///< [rad].
  std::vector<EdsmacSpeedRow> rows;
  /// Mean of smac speed / test speed over the rows solved [-] (> 1: the speed is overestimated).
  double mean_smac_over_test = 0.0;
  int solved = 0;  ///< Rows with a smac speed.
};

/// Runs the study on those of `scenarios` named in options.tests (missing ids give a row with an
/// error). Never throws for one test's failure.
EdsmacSpeedStudy RunEdsmacSpeedStudy(const std::vector<core::Scenario>& scenarios,
                                     const EdsmacSpeedOptions& options = {});

}  // namespace sideswipe::studies
