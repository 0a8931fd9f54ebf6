// gnuplot plots written atomically (see gnuplot_plot.h).
#include "core/gnuplot_plot.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <system_error>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace sideswipe::core {
namespace {

/// `text` single-quoted for /bin/sh.
std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::optional<std::string> RenderGnuplot(const GnuplotPlot& plot) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(plot.dir, ec);
  if (ec) {
    throw core::InputError(plot.dir.string() + ": cannot create folder (" + ec.message() + ")");
  }
  for (const auto& [file, contents] : plot.data_files) {
    core::WriteFileAtomically(plot.dir / file, contents);
  }
  const std::string script_name = plot.name + ".gp";
  const std::string png_name = plot.name + ".png";
  const std::string script =
      "# " + png_name +
      ", written by sideswipe; re-run in this folder with\n#   gnuplot -e \"set "
      "output '" +
      png_name + "'\" " + script_name + "\n" + "set terminal pngcairo size " +
      std::to_string(plot.width_px) + "," + std::to_string(plot.height_px) +
      " enhanced font 'Sans,10'\n" + plot.script;
  core::WriteFileAtomically(plot.dir / script_name, script);

  const std::string temp_name = "." + png_name + ".tmp";
  const std::string command = "cd " + ShellQuote(plot.dir.string()) + " && gnuplot -e " +
                              ShellQuote("set output " + GnuplotQuote(temp_name)) + " " +
                              ShellQuote(script_name) + " 2>" +
                              ShellQuote("." + plot.name + ".log");
  const int status = std::system(command.c_str());
  const fs::path temp = plot.dir / temp_name;
  const fs::path log = plot.dir / ("." + plot.name + ".log");
  if (status != 0 || !fs::exists(temp, ec) || fs::file_size(temp, ec) == 0) {
    std::string message = "gnuplot failed for " + (plot.dir / png_name).string();
    if (status == -1 || (WIFEXITED(status) && WEXITSTATUS(status) == 127)) {
      message += " (gnuplot not found; install gnuplot-nox)";
    } else {
      message += " (see " + log.string() + ")";
    }
    fs::remove(temp, ec);
    return message;
  }
  fs::remove(log, ec);
  fs::rename(temp, plot.dir / png_name, ec);
  if (ec) {
    fs::remove(temp, ec);
    return "cannot rename the plot into " + (plot.dir / png_name).string();
  }
  return std::nullopt;
}

}  // namespace sideswipe::core
