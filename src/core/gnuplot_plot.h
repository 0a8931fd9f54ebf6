// Plots through gnuplot (docs/toolchain.md: pngcairo works without a display). A plot is a data
// file and a script, both written atomically into the output folder so the user can re-run or edit
// the plot, and a PNG that gnuplot writes to a temporary name in that folder, renamed over the
// destination only when gnuplot succeeded: a reader sees the old PNG or the whole new one.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sideswipe::core {

/// One plot: its files are `<dir>/<name>.png`, `<dir>/<name>.gp` and the data files.
struct GnuplotPlot {
  std::filesystem::path dir;  ///< Output folder (created when missing).
  std::string name;           ///< Base name of the PNG and the script.
  /// Data files (file name relative to `dir`, contents); the script refers to them by name.
  std::vector<std::pair<std::string, std::string>> data_files;
  std::string script;   ///< gnuplot commands after the terminal line (no `set output`).
  int width_px = 900;   ///< PNG width [px].
  int height_px = 600;  ///< PNG height [px].
};

/// Writes the data files and the script, runs gnuplot in `dir` and renames its PNG into place.
/// Returns nullopt on success or a message (gnuplot missing, script error); never throws for a
/// plotting failure, since the tables and data files are still worth having. Throws InputError
/// when the folder cannot be written.
std::optional<std::string> RenderGnuplot(const GnuplotPlot& plot);

/// `text` as a gnuplot single-quoted string literal.
std::string GnuplotQuote(const std::string& text);

}  // namespace sideswipe::core
