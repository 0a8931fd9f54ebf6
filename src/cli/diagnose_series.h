// `sideswipe diagnose --series SCENE... [--measured FILE ...] [--out DIR]`: the series-wide
// diagnosis (diagnose/series.h, docs/series.md) of several scenes of one vehicle pair. Without
// --series the same command line is the one-case diagnosis (diagnose_command.h) and must name one
// scene. --measured gives one CSV per scene, in the scenes' order ("-" for a scene that has only
// its scalars). Writes DIR/series.json and DIR/REPORT.md and prints the verdict, the terms and the
// mean absolute errors per quantity.
#pragma once

#include <string>
#include <vector>

#include "cli/diagnose_command.h"

namespace sideswipe::cli {

struct DiagnoseSeriesOptions {
  bool enabled = false;               ///< --series given.
  std::vector<std::string> scenes;    ///< Scene TOML files (one without --series).
  std::vector<std::string> measured;  ///< CSV per scene, or none; "-": scalars only.
  double speed_sigma_kph = 0.5;       ///< Nominal closing speed, 1 sigma.
  double patch_sigma_m = 0.03;        ///< Patch width, 1 sigma.
  std::vector<std::string> terms;     ///< Terms the search may add (default: all).
  /// Re-runs of the search on perturbations that check the selection (0 to 5; 0: not checked).
  int stability_runs = 5;
};

/// Runs the series diagnosis with `series`, or (without --series) the one-case diagnosis of
/// `single` with the one scene and CSV of `series`. `single` supplies --set, --out,
/// --max-rounds and --serial to both. Returns 0; throws InputError / ModelError.
int RunDiagnoseOrSeries(const DiagnoseSeriesOptions& series, DiagnoseCommandOptions single);

}  // namespace sideswipe::cli
