// `sideswipe reproduce [--out results] [--data data] [--benchmarks FILE_OR_DIR] [--set ...]`:
// runs every study of the staged tests of DATA/tests into one results value
// (diagnose/reproduction.h), renders the animation from its runs, and has the report module
// (report/report.h) write OUT/REPORT.md, its CSV tables and plots. Runs no benchmark: the table
// comes from the benchmark programs' own JSON output (scripts/run). Progress goes to stderr.
// `--quick` leaves the slowest studies out, for checks of the command itself.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct ReproduceOptions {
  std::string out_dir = "results";  ///< Output folder.
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
  std::string data_dir = "data";  ///< Data folder holding tests/ and vehicles/.
  std::vector<std::string> sets;  ///< Overrides applied to every test.
  std::string benchmarks;         ///< Google Benchmark JSON file or folder of them ("": none).
  /// For quick checks (CI): the same runs and report without the diagnosis cases, the series
  /// diagnosis, the calibration and the EDSMAC-speed study, and with 200 reconstruction samples
  /// instead of 2000 (seconds of computation instead of minutes). Never for results: the report
  /// says what was left out.
  bool quick = false;
  /// Stability re-runs of the series search (0 to 5; docs/series.md): 0 by default, so the
  /// series costs one search; the selection is then reported "not checked".
  int series_stability_runs = 0;
};

/// Runs the subcommand; returns 0, or 3 when a run failed with a ModelError (the report is still
/// written and names it). Throws InputError for bad input, before writing anything.
int RunReproduce(const ReproduceOptions& options);

}  // namespace sideswipe::cli
