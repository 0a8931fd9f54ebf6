// `sideswipe sensitivity SCENE [--out DIR] [--set ...]`: one-at-a-time sensitivity of target peak
// a_x, target delta-V, sliding distance and time to common velocity to the uncertain inputs, with k
// held at its tuned value and with k re-tuned (studies/sensitivity.h). Writes DIR/sensitivity.md,
// DIR/sensitivity.csv, DIR/tornado.png (+ .gp, .dat) and DIR/provenance.json (default DIR:
// out/<scene id>/sensitivity) and prints the table.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct SensitivityCommandOptions {
  std::string scene;              ///< Scene TOML file.
  std::vector<std::string> sets;  ///< --set overrides.
  std::string model = "spring";   ///< --model: spring or scene3d (smac has no k to re-tune).
  std::string out_dir;            ///< Output folder ("" = out/<id>/sensitivity).
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
};

/// Runs the subcommand; returns 0.
int RunSensitivity(const SensitivityCommandOptions& options);

}  // namespace sideswipe::cli
