// `sideswipe digitize FRAMES_DIR --scale-mm-per-px S [--fps F] [--compare timeseries.csv]
// [--out DIR]`: the paper's video analysis on rendered overhead frames. Reads
// FRAMES_DIR/frame_*.png (pixels only), finds each vehicle's two roof markers, recovers CG position
// and heading per frame and velocities by smoothed differencing, writes OUT/digitized.csv and, with
// --compare, the RMS differences from a simulated time history (sideswipe's timeseries.csv) to the
// terminal and to OUT/digitize_errors.txt. OUT defaults to FRAMES_DIR.
#pragma once

#include <string>

namespace sideswipe::cli {

struct DigitizeCommandOptions {
  std::string frames_dir;        ///< Folder of frame_*.png.
  double scale_mm_per_px = 0.0;  ///< Ground size of a pixel [mm/px], required.
  double fps = 250.0;            ///< Frame rate of the frames [1/s].
  double window_ms = 40.0;       ///< Half width of the differencing fit [ms].
  std::string compare;           ///< timeseries.csv to compare with; empty: none.
  std::string out_dir;           ///< Output folder; empty: frames_dir.
  bool force = false;  ///< --force: replace what sideswipe did not write (docs/outputs.md).
};

/// Runs the subcommand; returns the exit code. Throws InputError.
int RunDigitize(const DigitizeCommandOptions& options);

}  // namespace sideswipe::cli
