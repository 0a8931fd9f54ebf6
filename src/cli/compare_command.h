// `sideswipe compare SCENE --models spring,smac[,bullet] [--set path=value ...] [--out DIR]`: one
// scene through several models side by side. Prints a table (one column per model, the measured
// values beside them), writes each model's run outputs into DIR/<model>/, the table into
// DIR/compare.txt and two overlay plots (gnuplot, pngcairo): DIR/compare_ax.png (the target's
// a_x, filtered as the test data were) and DIR/compare_damage.png (the damage on the target's
// struck side: a crush model's profile, the others' damage extent), overlays of the time histories
// (target a_y and yaw rate, both speeds, contact forces and position along the side; with the
// bullet model also target roll and contact height) as DIR/compare_<quantity>.png, and a table of
// each model's differences from the first. Default DIR: out/<id>/compare.
#pragma once

#include <string>
#include <vector>

#include "cli/scene_run.h"

namespace sideswipe::cli {

struct CompareOptions {
  std::string scene;                                  ///< Scene TOML file.
  std::vector<std::string> models{"spring", "smac"};  ///< Models, in column order.
  std::vector<std::string> sets;                      ///< "section.key=value" overrides.
  std::string out_dir;  ///< Output folder; empty: out/<scene id>/compare.
  bool force = false;   ///< --force: replace what sideswipe did not write (docs/outputs.md).
};

/// The side-by-side table of `runs` (same scene), with the scene's measured values.
std::string CompareTable(const std::vector<SceneRun>& runs);

/// Each later run's quantities as differences from the first run's (per cent, or absolute where
/// the first is zero); empty for a single run.
std::string CompareDifferenceTable(const std::vector<SceneRun>& runs);

/// Runs the subcommand; returns the exit code. Throws InputError / ModelError.
int RunCompare(const CompareOptions& options);

}  // namespace sideswipe::cli
