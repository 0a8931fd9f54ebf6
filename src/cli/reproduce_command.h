// `sideswipe reproduce [--out results] [--data data] [--set path=value ...]`: runs every staged
// test of DATA/tests at its scene stiffness and writes OUT/REPORT.md, OUT/summary_table.csv and,
// per test, OUT/<id>/timeseries.csv and OUT/<id>/summary.json. Progress goes to stderr.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct ReproduceOptions {
  std::string out_dir = "results";  ///< Output folder.
  std::string data_dir = "data";    ///< Data folder holding tests/ and vehicles/.
  std::vector<std::string> sets;    ///< Overrides applied to every test.
  std::string bench_dir;            ///< Build folder whose bench_* programs to run ("": none).
};

/// Runs the subcommand; returns 0, or 3 when a run failed with a ModelError (the report is still
/// written and names it). Throws InputError for bad input, before writing anything.
int RunReproduce(const ReproduceOptions& options);

}  // namespace sideswipe::cli
