// What `sideswipe case` computes for one real case (docs/case.md; issue 14): the reconstruction
// of the closing speed from the case's damage under its [uncertainty] (reconstruction.h), the
// median case (the solved sample whose closing speed is nearest the median) run with its time
// histories, the sensitivity tornado around that median case (sensitivity.h), the crush model's and
// the 3-D scene's answers beside the spring model's (the approach speed each needs to reproduce the
// damage at the median case's inputs, through models::Run), and each given evidence item beside
// the interval the model gives for it. Computes only; report/case_report.h formats it.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "models/model_kind.h"
#include "studies/reconstruction.h"
#include "studies/scene_run.h"
#include "studies/sensitivity.h"
#include "studies/speed_for_angle.h"

namespace sideswipe::studies {

/// Settings of a case study.
struct CaseOptions {
  int samples = 400;         ///< Reconstruction samples, > 0.
  std::uint64_t seed = 1;    ///< Seed of the reconstruction.
  int threads = 2;           ///< Worker threads, >= 1.
  bool other_models = true;  ///< Solve the crush model's and the 3-D scene's speeds as well.
  /// Called on the calling thread with a short description of the step that starts.
  std::function<void(const std::string&)> step;
  /// Passed to the reconstruction (samples done, samples in total).
  std::function<void(int, int)> progress;
};

/// One model's answer at the median case's inputs.
struct ModelAnswer {
  models::ModelKind model = models::ModelKind::kSpring;
  bool ran = false;       ///< A speed was solved and run.
  std::string note;       ///< Why not (refused, no speed in range); "" when ran.
  SpeedSolution speed;    ///< The approach speed that reproduces the damage.
  core::Summary summary;  ///< The run at that speed.
};

/// One evidence item and what the reconstruction says of it.
struct EvidenceCheck {
  std::string name;       ///< e.g. "target delta-V".
  std::string unit;       ///< Display unit, e.g. "km/h".
  double measured = 0.0;  ///< In the display unit.
  bool matched = false;   ///< The evidence the speed is solved to (the damage), not a check.
  std::optional<Percentiles> model;  ///< The reconstruction's 5/50/95 % (display unit).
  /// "inside", "below", "above" the model's 5-95 % interval, or "matched".
  std::string verdict;
};

struct CaseStudy {
  core::Scenario scenario;           ///< The case as loaded.
  ReconstructResult reconstruction;  ///< Every sample.
  /// Non-empty when no sample reproduces the damage: the plain answer (no closing speed in the
  /// searched range reproduces the damage with these inputs).
  std::string no_solution;
  int median_sample = -1;                       ///< Index of the median case's sample; -1: none.
  std::optional<SceneRun> median;               ///< The median case, spring model, forces recorded.
  std::optional<SensitivityStudy> sensitivity;  ///< Around the median case.
  std::string sensitivity_note;                 ///< Why it is missing.
  std::vector<ModelAnswer> models;              ///< spring, then smac and scene3d.
  std::vector<EvidenceCheck> evidence;
  /// The braking question (is the target's braking level fixed by the evidence?): not computed
  /// until the case file has driver inputs; the reason is stated here.
  std::string braking_note;
};

/// The scene of `scenario` with sample `s`'s inputs and solved approach speed.
core::Scenario SampleScenario(const core::Scenario& scenario, const ReconstructResult& result,
                              const ReconstructSample& s);

/// Runs every part of the case study on `scenario` (its measured damage length is the evidence).
/// Throws InputError for a case without a damage length or bad options; a part that cannot run
/// (no solution, a model that refuses the case) is a note in the result, not an error.
CaseStudy RunCaseStudy(const core::Scenario& scenario, const CaseOptions& options);

}  // namespace sideswipe::studies
