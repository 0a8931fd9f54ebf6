// Writers of recorded results: the time history as CSV (columns `<quantity>_<unit>`, the names of
// docs/measured-data.md where it has one, so a timeseries file is also a valid measured-data file),
// the summary as JSON with its provenance (version, the resolved scene with every default filled
// in). All writes are atomic (atomic_file.h). The only core file that includes nlohmann-json.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "core/trajectory_summary.h"

namespace sideswipe::core {

/// One column of the time history: its CSV name and its value at a sample in that unit (the
/// CSV's cells are these values to ten significant digits; the Python module's arrays hold them
/// whole, docs/python.md).
struct TimeseriesColumn {
  using Value = std::function<double(const Sample&)>;
  std::string name;
  Value value;
};

/// The time-history columns in CSV order.
const std::vector<TimeseriesColumn>& TimeseriesColumns();

/// Header of the timeseries CSV, comma-separated, without newline.
std::string TimeseriesCsvHeader();

/// Writes every sample of `trajectory` to `path` as CSV: `#` comment lines (model, rate), the
/// header, one row per sample. Accelerations are unfiltered.
void WriteTimeseriesCsv(const std::filesystem::path& path, const Trajectory& trajectory);

/// The resolved scenario as pretty-printed JSON: SI values, units in the key names.
std::string ResolvedScenarioJson(const Scenario& scenario);

/// The summary document: `target`, `bullet` and `contact` objects (peaks in g, delta-V in km/h,
/// forces in N, lengths in m, times in s), `end_reason`, `events`, `measured`, and `provenance`
/// {version, model, scene (resolved)}.
std::string SummaryJson(const Summary& summary, const Scenario& scenario,
                        const Trajectory& trajectory, const std::string& version);

/// Writes SummaryJson(...) to `path`.
void WriteSummaryJson(const std::filesystem::path& path, const Summary& summary,
                      const Scenario& scenario, const Trajectory& trajectory,
                      const std::string& version);

}  // namespace sideswipe::core
