// What `sideswipe reproduce` computes before anything is written: the staged tests at their scene
// stiffness, the paper reproduction (tuning, comparisons, families, sensitivity, reconstruction),
// the crush model on every test (the EDSMAC comparison; its O3 run is also the animation's second
// panel), the 3-D cross-validation and roll study. A plain value: the report (src/report/) only
// formats it. The diagnosis cases sit beside it in diagnose/reproduction.h (diagnose builds on
// studies, so a studies value cannot hold them).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/paper_reference.h"
#include "core/scenario.h"
#include "studies/braking_study.h"
#include "studies/calibration.h"
#include "studies/contact_end_study.h"
#include "studies/impulse_comparison.h"
#include "studies/paper_reproduction.h"
#include "studies/scene3d_cross_validation.h"
#include "studies/scene_run.h"

namespace sideswipe::studies {

/// A run that stopped with a ModelError: the test and the message.
struct FailedRun {
  std::string id;
  std::string message;
};

/// The crush model's run of one test, or why there is none.
struct CrushRun {
  std::string id;
  std::optional<SceneRun> run;
  std::string error;     ///< Why it did not run (empty when it ran).
  bool refused = false;  ///< The model refused the scene (InputError) rather than failing.
};

struct ReproductionResults {
  std::string version;              ///< Rig version.
  std::string data_dir;             ///< Folder the tests were read from.
  std::vector<SceneRun> runs;       ///< Spring model at the scene stiffness: the successful runs.
  std::vector<FailedRun> failures;  ///< Tests whose spring run failed.
  /// The paper's own results (DATA/reference/paper_results.toml), when the file exists.
  std::optional<core::PaperReference> paper;
  std::optional<PaperReproduction> reproduction;  ///< The studies, when they ran.
  std::vector<CrushRun> crush;  ///< The crush model on each successful run, same order.
  /// The impulse model beside the spring model on the successful runs (nullopt: it failed).
  std::optional<ImpulseComparison> impulse;
  std::string impulse_error;  ///< Why `impulse` is missing.
  /// The braking study on O3 and O6 (nullopt: it failed).
  std::optional<BrakingStudy> braking;
  std::string braking_error;       ///< Why `braking` is missing.
  /// The seven tests run to rest under the tire and compliance variants (nullopt: it failed).
  std::optional<ContactEndStudy> contact_end;
  std::string contact_end_error;  ///< Why `contact_end` is missing.
  Scene3dCrossValidation scene3d;  ///< The 3-D scene on each successful run.
  /// Calibration of the posterior reconstruction on the calibration test: the calibrated set,
  /// then the misspecified ones (studies/calibration.h); empty when it failed or was off.
  std::vector<CalibrationResult> calibration;
  std::string calibration_error;  ///< Why `calibration` is empty.

  /// The spring run of test `id`, or nullptr.
  const SceneRun* Run(const std::string& id) const {
    for (const SceneRun& r : runs) {
      if (r.scenario.id == id) return &r;
    }
    return nullptr;
  }
  /// The crush run of test `id`, or nullptr when it was not attempted.
  const CrushRun* Crush(const std::string& id) const {
    for (const CrushRun& r : crush) {
      if (r.id == id) return &r;
    }
    return nullptr;
  }
};

/// Settings of RunReproductionStudies.
struct ReproductionOptions {
  std::string version;               ///< Recorded in the results.
  std::string data_dir;              ///< Where the paper reference is read (DATA/reference/...).
  PaperReproductionOptions studies;  ///< Its `progress` also gets the other stages.
  /// The report-sized calibration (docs/reconstruction.md): its test, cases and samples per case
  /// (cases 0: off). The slow test runs the full 200 cases.
  std::string calibration_test = "O4";
  int calibration_cases = 40;
  int calibration_samples = 40;
  /// Run the diagnosis cases and the series diagnosis of the staged tests (docs/series.md);
  /// `reproduce --quick` leaves them out.
  bool diagnoses = true;
  /// Stability re-runs of the series search (diagnose::SeriesOptions::stability_runs, 0 to 5):
  /// none by default, since each costs a whole search (about as long as the rest of the series
  /// diagnosis); `reproduce --series-stability-runs N` asks for them (docs/series.md).
  int series_stability_runs = 0;
};

/// Runs every study on `scenarios` (the staged tests, loaded and validated). Never throws a
/// ModelError: a failed run carries its message. Throws InputError for a bad paper reference.
ReproductionResults RunReproductionStudies(const std::vector<core::Scenario>& scenarios,
                                           const ReproductionOptions& options);

}  // namespace sideswipe::studies
