// `sideswipe diagnose SCENE [--measured FILE.csv] [--set path=value ...] [--out DIR]
// [--max-rounds N] [--serial]`: the discrepancy workflow (diagnose/diagnosis.h) on a measured case.
// With a CSV it compares the channels; without, the scene's measured scalars. Writes
// DIR/diagnosis.json and DIR/REPORT.md with overlay plots, and prints the named effect and the
// gap before and after.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct DiagnoseCommandOptions {
  std::string scene;                  ///< Scene TOML file.
  std::string measured;               ///< Measured CSV ("" : scalars of the scene only).
  std::vector<std::string> sets;      ///< --set overrides.
  std::string out_dir = "diagnosis";  ///< Output folder.
  int max_rounds = 3;                 ///< Effects added at most.
  bool serial = false;                ///< Fit the candidates one after another.
};

/// Runs the subcommand; returns 0. Throws InputError / ModelError.
int RunDiagnose(const DiagnoseCommandOptions& options);

}  // namespace sideswipe::cli
