// The digitize subcommand (see digitize_command.h). Frames are read and searched on all cores; the
// kinematics and the comparison come from render/digitize_kinematics.
#include "cli/digitize_command.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "cli/output_request.h"
#include "cli/scene_run.h"
#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "core/units.h"
#include "render/digitize_kinematics.h"
#include "render/marker_finder.h"
#include "render/png_io.h"

namespace sideswipe::cli {
namespace {

namespace fs = std::filesystem;
using core::units::kDeg_rad;
using core::units::kKph_mps;

std::vector<fs::path> FrameFiles(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw core::InputError("FRAMES_DIR", "\"" + dir + "\"", "a folder of frame_*.png files");
  }
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("frame_", 0) == 0 && e.path().extension() == ".png") {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw core::InputError(dir + ": no frame_*.png files");
  return files;
}

/// The kinematic columns of a sideswipe timeseries.csv as a trajectory.
core::Trajectory ReadTimeseries(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path + ": cannot open the time history");
  std::string line;
  std::map<std::string, int> column;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream header(line);
    std::string name;
    for (int i = 0; std::getline(header, name, ','); ++i) column[name] = i;
    break;
  }
  const char* needed[] = {"t_s",           "bullet_x_m", "bullet_y_m", "bullet_psi_deg",
                          "bullet_vx_kph", "target_x_m", "target_y_m", "target_psi_deg",
                          "target_vx_kph"};
  std::vector<int> index;
  for (const char* n : needed) {
    const auto it = column.find(n);
    if (it == column.end())
      throw core::InputError(path + ": header", "no column " + std::string(n),
                             "a sideswipe timeseries.csv");
    index.push_back(it->second);
  }
  core::Trajectory trajectory;
  trajectory.has_forces = false;
  std::vector<double> values;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    values.clear();
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      values.push_back(std::strtod(p, &end));
      if (end == p) break;
      p = end;
      if (*p == ',') ++p;
    }
    for (int i : index) {
      if (i >= static_cast<int>(values.size())) {
        throw core::InputError(path + ":" + std::to_string(line_no), "a short row",
                               std::to_string(column.size()) + " numbers");
      }
    }
    core::Sample s;
    s.t_s = values[index[0]];
    s.bullet.x_m = values[index[1]];
    s.bullet.y_m = values[index[2]];
    s.bullet.psi_rad = values[index[3]] * kDeg_rad;
    s.bullet.u_mps = values[index[4]] * kKph_mps;
    s.target.x_m = values[index[5]];
    s.target.y_m = values[index[6]];
    s.target.psi_rad = values[index[7]] * kDeg_rad;
    s.target.u_mps = values[index[8]] * kKph_mps;
    trajectory.samples.push_back(s);
  }
  if (trajectory.samples.empty()) throw core::InputError(path + ": no samples");
  return trajectory;
}

std::string DigitizedCsv(const render::DigitizedRun& run) {
  std::vector<core::CsvColumn<std::size_t>> columns = {
      {"t_s", [&run](std::size_t k) { return core::CsvNumber(run.t_s[k], "%.6f"); }}};
  for (const render::DigitizedTrack* t : {&run.bullet, &run.target}) {
    const std::string p = t == &run.bullet ? "bullet_" : "target_";
    columns.insert(
        columns.end(),
        {{p + "found_bool", [t](std::size_t k) { return t->found[k] ? "1" : "0"; }},
         {p + "x_m", [t](std::size_t k) { return core::CsvNumber(t->x_m[k], "%.6f"); }},
         {p + "y_m", [t](std::size_t k) { return core::CsvNumber(t->y_m[k], "%.6f"); }},
         {p + "psi_deg",
          [t](std::size_t k) { return core::CsvNumber(t->psi_rad[k] / kDeg_rad, "%.5f"); }},
         {p + "vx_kph",
          [t](std::size_t k) { return core::CsvNumber(t->u_mps[k] / kKph_mps, "%.5f"); }},
         {p + "vy_kph",
          [t](std::size_t k) { return core::CsvNumber(t->v_mps[k] / kKph_mps, "%.5f"); }}});
  }
  std::vector<std::size_t> rows(run.t_s.size());
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = k;
  return "# sideswipe digitize: CG and heading from the roof markers (image frame: x along "
         "columns, "
         "y along rows, origin at the top-left corner), velocities by local quadratic fit\n" +
         core::CsvTable<std::size_t>(std::move(columns)).Text(rows);
}

}  // namespace

int RunDigitize(const DigitizeCommandOptions& options) {
  render::DigitizeOptions digitize;
  digitize.scale_m_per_px = options.scale_mm_per_px / 1000.0;
  digitize.fps = options.fps;
  digitize.smoothing_half_window_s = options.window_ms / 1000.0;
  digitize.Validate();
  const std::vector<fs::path> files = FrameFiles(options.frames_dir);
  core::Trajectory truth;
  if (!options.compare.empty()) truth = ReadTimeseries(options.compare);
  // The default folder is inside the frames' folder, never the frames' folder itself (it holds
  // the inputs).
  const fs::path out = options.out_dir.empty() ? fs::path(options.frames_dir) / "digitized"
                                               : fs::path(options.out_dir);
  std::vector<fs::path> inputs = files;
  inputs.push_back(options.compare);
  core::OutputFolder folder(out, OutputRequestFor("digitize", options.force, inputs));

  // Frames are independent: read and search them on every core.
  const render::MarkerFinderOptions finder;
  const std::array<render::Rgb8, 4> colors = render::RendererMarkerColors();
  std::vector<std::array<render::MarkerObservation, 4>> markers(files.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t k = next++; k < files.size(); k = next++) {
      try {
        markers[k] = render::FindMarkers(render::ReadPng(files[k]), colors, finder);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
      ++done;
    }
  };
  const unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < threads; ++i) pool.emplace_back(worker);
  while (done < files.size()) {
    std::fprintf(stderr, "\rdigitizing frame %zu/%zu", done.load(), files.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  for (std::thread& t : pool) t.join();
  std::fprintf(stderr, "\rdigitizing frame %zu/%zu\n", files.size(), files.size());
  if (failure) std::rethrow_exception(failure);

  const render::DigitizedRun run = render::DigitizeMarkers(markers, digitize);
  core::WriteFileAtomically(folder.staging() / "digitized.csv", DigitizedCsv(run));
  auto found = [](const render::DigitizedTrack& t) {
    return static_cast<int>(std::count(t.found.begin(), t.found.end(), true));
  };
  std::string text =
      Format("%zu frames at %g fps, %.4f mm/px: bullet markers in %d, target in %d\n", files.size(),
             options.fps, options.scale_mm_per_px, found(run.bullet), found(run.target));
  if (!options.compare.empty()) {
    const render::DigitizeComparison c = render::CompareWithTrajectory(run, truth, digitize);
    text += Format("compared with %s (camera offset %.4f, %.4f m)\n", options.compare.c_str(),
                   c.offset_x_m, c.offset_y_m);
    text += "vehicle  frames  position RMS px (mm)  max px  heading RMS deg  u RMS km/h\n";
    for (auto [name, e] : {std::pair{"bullet", &c.bullet}, std::pair{"target", &c.target}}) {
      text += Format("%-7s  %6d  %8.3f (%6.2f)      %6.2f  %15.4f  %10.4f\n", name, e->frames,
                     e->position_rms_px, 1000.0 * e->position_rms_m, e->max_position_px,
                     e->heading_rms_deg, e->forward_speed_rms_kph);
    }
    core::WriteFileAtomically(folder.staging() / "digitize_errors.txt", text);
  }
  folder.Commit();
  std::cout << text << "wrote " << (out / "digitized.csv").string() << "\n";
  return 0;
}

}  // namespace sideswipe::cli
