// `sideswipe sweep SCENE [--angles 5:30:1] [--tune] [--out DIR] [--set ...]`: for each approach
// angle, the approach speed that reproduces the measured sliding distance (paper Fig. 13;
// studies/speed_for_angle.h), at the scene's k or, with --tune, at k tuned at the scene's own
// angle first (what the paper did). Writes DIR/speed_angle.csv, DIR/speed_angle.png (+ .gp, .dat)
// and DIR/provenance.json (default DIR: out/<scene id>/sweep) and prints the table.
#pragma once

#include <string>
#include <vector>

namespace sideswipe::cli {

struct SweepCommandOptions {
  std::string scene;              ///< Scene TOML file.
  std::vector<std::string> sets;  ///< --set overrides.
  std::string model = "spring";   ///< --model: spring, smac (speed brackets) or scene3d.
  std::string angles = "5:30:1";  ///< first:last:step [deg].
  bool tune = false;              ///< Tune k at the scene's own angle first.
  double speed_min_kph = 0.5;     ///< Slowest speed searched [km/h].
  double speed_max_kph = 60.0;    ///< Fastest speed searched [km/h].
  std::string out_dir;            ///< Output folder ("" = out/<id>/sweep).
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
};

/// Runs the subcommand; returns 0. Angles without a speed in range are no-solution rows.
int RunSweep(const SweepCommandOptions& options);

}  // namespace sideswipe::cli
