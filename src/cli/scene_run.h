// One run of one scene: model selection, simulation, summary and the files every run writes
// (timeseries.csv, summary.json), shared by the simulate and reproduce subcommands.
#pragma once

#include <filesystem>
#include <string>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "core/trajectory_summary.h"
#include "models/model_kind.h"

namespace sideswipe::cli {

/// The rig's version string, recorded in every output's provenance.
std::string Version();

/// Everything one run produced.
struct SceneRun {
  core::Scenario scenario;
  core::Trajectory trajectory;
  core::Summary summary;
};

/// Simulates `scenario` with `model` through the one entry point (models/model_run.h) and
/// summarizes the result.
SceneRun RunScene(const core::Scenario& scenario, models::ModelKind model);

/// Writes `dir`/summary.json and, with `with_timeseries`, `dir`/timeseries.csv (creating `dir`);
/// for the crush model also `dir`/target_crush.csv and `dir`/bullet_crush.csv (the crush profiles).
void WriteRunOutputs(const std::filesystem::path& dir, const SceneRun& run,
                     bool with_timeseries = true);

/// A few lines for a human: peaks in g, delta-V in km/h, times, lengths, measured beside them.
std::string HumanSummary(const SceneRun& run);

/// printf-style formatting into a std::string.
std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace sideswipe::cli
