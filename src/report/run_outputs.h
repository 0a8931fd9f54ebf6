// The files of one run: `dir`/summary.json, optionally `dir`/timeseries.csv, and for the crush
// model `dir`/target_crush.csv and `dir`/bullet_crush.csv (its crush profiles).
#pragma once

#include <filesystem>
#include <string>

#include "studies/scene_run.h"

namespace sideswipe::report {

/// Writes the files of `run` into `dir` (created), each atomically; `version` goes into the
/// summary's provenance. Throws InputError when `dir` cannot be written.
void WriteRunOutputs(const std::filesystem::path& dir, const studies::SceneRun& run,
                     const std::string& version, bool with_timeseries);

}  // namespace sideswipe::report
