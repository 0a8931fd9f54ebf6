// The studies of the paper reproduction (issue 3, paper "Results: Model validation"): every staged
// test tuned to its damage, run at the tuned k with forces recorded, compared with Table 3 (peak
// target a_x, a_y, delta-V at first common velocity, time to common velocity against the pulse
// duration dt) and Table 4 (peak bumper forces of M2 and M4 in each vehicle's frame); the momentum
// bound on the target's delta-V; the speed-angle family of every test (Fig. 13); the sensitivity
// study of one test and of every test whose peak a_x misses; a reconstruction example; the speed
// that the smac crush model needs to reproduce the damage of the O series (edsmac_speed.h). The
// `reproduce` subcommand turns it into report sections, tables and plots.
//
// Momentum bound: the tires exert no longitudinal force (docs/model.md "Tires"), so along the target's
// x the pair conserves momentum while the yaw angles stay small. If the two cars reached a common
// velocity along x, the target's change of x velocity would be m_b / (m_b + m_t) * V_closing_x;
// the model's stick ends the pulse before full common velocity (the corner sticks while the cars
// still turn), so its delta-V is below that bound, and a measured delta-V above the bound is more
// than a common-velocity pulse can give.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "core/trajectory_summary.h"
#include "studies/edsmac_speed.h"
#include "studies/reconstruction.h"
#include "studies/sensitivity.h"
#include "studies/speed_for_angle.h"
#include "studies/stiffness_tuning.h"

namespace sideswipe::studies {

/// Peak magnitudes of the inter-vehicle force components in each vehicle's body frame [N]
/// (Table 4: x along the vehicle, y across it).
struct PeakFrameForces {
  double target_fx_N = 0.0;  ///< Largest |force on the target along its x| [N].
  double target_fy_N = 0.0;  ///< Largest |force on the target along its y| [N].
  double bullet_fx_N = 0.0;  ///< Largest |force on the bullet along its x| [N].
  double bullet_fy_N = 0.0;  ///< Largest |force on the bullet along its y| [N].
};

/// Peak frame forces of a trajectory recorded with forces: the force on the target, (F_t, +/-F_n)
/// in its frame, and the opposite force rotated into the bullet's frame by psi_t - psi_b.
PeakFrameForces PeakBumperForces(const core::Trajectory& trajectory,
                                 const core::Scenario& scenario);

/// Largest target delta-V a common velocity along the target's x can give [m/s]:
/// m_b / (m_b + m_t) * (closing speed along the target's x).
double MomentumBoundDeltaV_mps(const core::Scenario& scenario);

/// One staged test at its tuned stiffness.
struct TunedTest {
  std::string id;
  bool tuned = false;
  std::string error;  ///< Why tuning or the run failed.
  TuneResult tune;
  core::Scenario scenario;      ///< At the tuned k.
  core::Trajectory trajectory;  ///< Full run, forces recorded.
  core::Summary summary;
  PeakFrameForces forces;
  double momentum_bound_dv_mps = 0.0;  ///< MomentumBoundDeltaV_mps [m/s].
};

/// Settings of RunPaperReproduction.
struct PaperReproductionOptions {
  AngleRange angles;                        ///< Speed-angle family range (5:30:1 deg).
  std::string sensitivity_test = "O3";      ///< Test of the sensitivity table.
  double miss_threshold = 0.10;             ///< |peak a_x error| above which a test "misses" [-].
  std::string reconstruction_test = "O4";   ///< Test of the reconstruction example.
  ReconstructOptions reconstruction;        ///< 2000 samples, the scene's ranges, 2 threads.
  bool edsmac_speed = true;                 ///< Run the EDSMAC-speed study (edsmac_speed.h).
  EdsmacSpeedOptions edsmac_speed_options;  ///< O2, O3, O4, O6 at 15 deg.
  /// Progress: (stage, done, total) on the calling thread.
  std::function<void(const std::string&, int, int)> progress;
  PaperReproductionOptions() { reconstruction.samples = 2000; }
};

struct PaperReproduction {
  std::vector<TunedTest> tests;                 ///< In the order given.
  std::vector<SpeedAngleFamily> families;       ///< Speed-angle family of each tuned test.
  std::vector<std::string> family_errors;       ///< Tests whose sweep failed, with the message.
  std::optional<SensitivityStudy> sensitivity;  ///< Of options.sensitivity_test.
  /// Sensitivity of each test whose peak a_x misses by more than the threshold.
  std::vector<SensitivityStudy> miss_sensitivities;
  std::vector<std::string> sensitivity_errors;  ///< Studies that failed, with the message.
  std::optional<ReconstructResult> reconstruction;
  std::string reconstruction_error;  ///< Why the example failed, if it did.
  /// The smac speed for the measured damage against the test's and the spring model's.
  std::optional<EdsmacSpeedStudy> edsmac_speed;
  PaperReproductionOptions options;
};

/// Runs every study on `scenarios` (the tests at their scene values). Never throws for a test
/// that cannot be tuned: that test carries its error and is left out of the later studies.
PaperReproduction RunPaperReproduction(const std::vector<core::Scenario>& scenarios,
                                       const PaperReproductionOptions& options);

/// Relative error (model - measured) / |measured|, nullopt when measured is missing or 0 [-].
std::optional<double> RelativeError(double model, const std::optional<double>& measured);

}  // namespace sideswipe::studies
