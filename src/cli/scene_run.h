// One run of one scene: model selection, simulation, summary and the files every run writes
// (timeseries.csv, summary.json), shared by the simulate and reproduce subcommands.
#pragma once

#include <filesystem>
#include <string>

#include "core/text_format.h"
#include "studies/scene_run.h"

namespace sideswipe::cli {

/// The rig's version string, recorded in every output's provenance.
std::string Version();

/// One run and its summary (studies/scene_run.h).
using studies::RunScene;
using studies::SceneRun;

/// Writes `dir`/summary.json and, with `with_timeseries`, `dir`/timeseries.csv (creating `dir`);
/// for the crush model also `dir`/target_crush.csv and `dir`/bullet_crush.csv (the crush profiles).
void WriteRunOutputs(const std::filesystem::path& dir, const SceneRun& run,
                     bool with_timeseries = true);

/// A few lines for a human: peaks in g, delta-V in km/h, times, lengths, measured beside them.
std::string HumanSummary(const SceneRun& run);

/// printf-style formatting into a std::string (core/text_format.h).
using core::Format;

}  // namespace sideswipe::cli
