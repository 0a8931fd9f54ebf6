// `sideswipe diagnose SCENE [--measured FILE.csv] [--model KIND] [--carry-over SCENE:CSV ...]
// [--no-discovery] [--set path=value ...] [--out DIR] [--max-rounds N] [--serial]`: the
// discrepancy workflow (diagnose/diagnosis.h) on a measured case. With a CSV it compares the
// channels; without, the scene's measured scalars. Writes DIR/diagnosis.json, DIR/REPORT.md with
// overlay plots and DIR/final_scene.toml, and prints the named effect, the verdict after the
// library and at the end ("UNEXPLAINED" with its channels and windows), the discovered terms and
// the gap before, after the library and at the end.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct DiagnoseCommandOptions {
  std::string scene;              ///< Scene TOML file.
  std::string measured;           ///< Measured CSV ("" : scalars of the scene only).
  std::vector<std::string> sets;  ///< --set overrides.
  std::string out_dir;  ///< Output folder; empty: out/<scene id>/diagnose (series: out/series).
  bool force = false;   ///< --force: replace what sideswipe did not write (docs/outputs.md).
  int max_rounds = 3;   ///< Effects added at most.
  bool serial = false;  ///< Fit the candidates one after another.
  std::string model = "spring";  ///< Base model: spring, smac or scene3d.
  /// Second cases with the same hidden effect, SCENE:CSV, for the carry-over of discovered terms.
  std::vector<std::string> carry_over;
  bool no_discovery = false;  ///< Library only.
};

/// Runs the subcommand; returns 0. Throws InputError / ModelError.
int RunDiagnose(const DiagnoseCommandOptions& options);

}  // namespace sideswipe::cli
