// `sideswipe simulate SCENE [--model spring] [--set path=value ...] [--out DIR]`: one scene through
// one model; writes DIR/timeseries.csv and DIR/summary.json (default DIR: out/<id>) and prints a
// short summary.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct SimulateOptions {
  std::string scene;              ///< Scene TOML file.
  std::vector<std::string> sets;  ///< "section.key=value" overrides.
  std::string out_dir;            ///< Output folder; empty: out/<scene id>.
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
  std::string model = "spring";  ///< Model to run.
};

/// Runs the subcommand; returns the exit code. Throws InputError / ModelError.
int RunSimulate(const SimulateOptions& options);

}  // namespace sideswipe::cli
