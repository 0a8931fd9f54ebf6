// The compare subcommand (see compare_command.h). Every model name and the scene are checked
// before anything runs or is written; a missing gnuplot only skips the plots (with a note).
#include "cli/compare_command.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>

#include "cli/output_request.h"
#include "core/atomic_file.h"
#include "core/butterworth_filter.h"
#include "core/errors.h"
#include "core/output_folder.h"
#include "core/scenario_loader.h"
#include "core/units.h"
#include "models/model_run.h"

namespace sideswipe::cli {
namespace {

namespace fs = std::filesystem;
using core::units::kG_mps2;
using core::units::kKph_mps;

/// One row of the table: a quantity of a run in display units, and its measured value.
struct Quantity {
  const char* name;
  const char* format;
  std::function<double(const SceneRun&)> value;
  std::function<std::optional<double>(const core::MeasuredValues&)> measured;
  /// Only a contact pulse gives it: "-" for a model without one (the impulse model).
  bool needs_pulse = true;
};

/// The quantity of `run`, none when it needs a pulse the run has not got.
std::optional<double> ValueOf(const Quantity& q, const SceneRun& run) {
  if (q.needs_pulse && !run.trajectory.has_pulse) return std::nullopt;
  return q.value(run);
}

std::vector<Quantity> Quantities() {
  return {
      {"target peak a_x [g]", "%.3f",
       [](const SceneRun& r) { return r.summary.target.peak_ax_mps2 / kG_mps2; },
       [](const core::MeasuredValues& m) { return m.peak_ax_g; }},
      {"target peak a_y [g]", "%.3f",
       [](const SceneRun& r) { return r.summary.target.peak_ay_mps2 / kG_mps2; },
       [](const core::MeasuredValues& m) { return m.peak_ay_g; }},
      {"target delta-V [km/h]", "%.2f",
       [](const SceneRun& r) { return r.summary.target.delta_v_mps / kKph_mps; },
       [](const core::MeasuredValues& m) -> std::optional<double> {
         if (!m.delta_v_mps) return std::nullopt;
         return *m.delta_v_mps / kKph_mps;
       },
       false},
      {"time to common velocity [s]", "%.3f",
       [](const SceneRun& r) { return r.summary.contact.time_to_common_velocity_s; },
       [](const core::MeasuredValues& m) { return m.duration_s; }},
      {"contact duration [s]", "%.3f",
       [](const SceneRun& r) { return r.summary.contact.duration_s; },
       [](const core::MeasuredValues&) { return std::optional<double>(); }},
      {"sliding distance [m]", "%.3f",
       [](const SceneRun& r) { return r.summary.contact.sliding_distance_m; },
       [](const core::MeasuredValues& m) { return m.SlidingDistance_m(); }},
      {"damage length [m]", "%.3f",
       [](const SceneRun& r) { return r.summary.contact.damage_length_m; },
       [](const core::MeasuredValues& m) { return m.damage_length_m; }},
      {"largest crush [mm]", "%.1f",
       [](const SceneRun& r) { return r.summary.contact.max_crush_m * 1000.0; },
       [](const core::MeasuredValues& m) -> std::optional<double> {
         if (!m.crush_depth_m) return std::nullopt;
         return *m.crush_depth_m * 1000.0;
       }},
      {"peak normal force [N]", "%.0f",
       [](const SceneRun& r) { return r.summary.contact.peak_normal_force_N; },
       [](const core::MeasuredValues&) { return std::optional<double>(); }},
  };
}

std::vector<models::ModelKind> ParseModels(const std::vector<std::string>& given) {
  std::string joined;
  for (const std::string& item : given) joined += item + ",";
  return models::ParseModelKinds(joined, "--models");
}

/// Writes the plot data and script into `dir` and runs gnuplot; returns a note for the user.
std::string WritePlots(const fs::path& dir, const fs::path& shown_dir,
                       const std::vector<SceneRun>& runs) {
  const core::Scenario& sc = runs.front().scenario;
  std::string ax_plot, damage_plot;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SceneRun& run = runs[i];
    const std::string name = run.trajectory.model;
    // Target a_x filtered as the test data were.
    std::vector<double> ax;
    for (const core::Sample& s : run.trajectory.samples) ax.push_back(s.target.ax_mps2);
    const std::vector<double> ax_f =
        core::LowPassZeroPhase(ax, sc.solver.filter_hz, run.trajectory.sample_hz);
    std::string data = "# t_s target_ax_g (filtered " + Format("%.0f", sc.solver.filter_hz) +
                       " Hz), model " + name + "\n";
    for (std::size_t k = 0; k < ax_f.size(); ++k) {
      data += Format("%.4f %.6f\n", run.trajectory.samples[k].t_s, ax_f[k] / kG_mps2);
    }
    core::WriteFileAtomically(dir / ("ax_" + name + ".dat"), data);
    ax_plot += Format("%s'ax_%s.dat' using 1:2 with lines lw 2 title '%s'", i == 0 ? "" : ", ",
                      name.c_str(), name.c_str());
    // Damage on the target's side: a crush profile, or the extent the contact slid over.
    std::string damage = "# position_m depth_mm, model " + name + "\n";
    if (!run.trajectory.target_crush.empty()) {
      // The crushed extent and a margin each side (the side's other rays are undamaged).
      constexpr double kMargin_m = 0.3;
      double lo = 1e9, hi = -1e9;
      for (const core::CrushPoint& p : run.trajectory.target_crush) {
        if (p.crush_m > 0.0) {
          lo = std::min(lo, p.position_m);
          hi = std::max(hi, p.position_m);
        }
      }
      for (const core::CrushPoint& p : run.trajectory.target_crush) {
        if (p.position_m < lo - kMargin_m || p.position_m > hi + kMargin_m) continue;
        damage += Format("%.4f %.3f\n", p.position_m, p.crush_m * 1000.0);
      }
      damage_plot += Format(
          "%s'damage_%s.dat' using 1:2 with linespoints lw 2 title '%s: "
          "permanent crush'",
          damage_plot.empty() ? "" : ", ", name.c_str(), name.c_str());
    } else {
      const double half_patch = 0.5 * run.summary.contact.patch_width_m;
      damage += Format("%.4f 0\n%.4f 0\n", run.trajectory.key.min_position_m - half_patch,
                       run.trajectory.key.max_position_m + half_patch);
      damage_plot += Format(
          "%s'damage_%s.dat' using 1:2 with lines lw 6 title '%s: damage "
          "extent (no crush)'",
          damage_plot.empty() ? "" : ", ", name.c_str(), name.c_str());
    }
    core::WriteFileAtomically(dir / ("damage_" + name + ".dat"), damage);
  }
  if (sc.measured.damage_length_m) {
    // The test's damage starts at the initial contact point and runs the way the bullet slid.
    const double x0 = sc.impact.contact_point_x_m;
    const double direction = sc.impact.bullet_corner == core::StrikingEnd::kRear ? -1.0 : 1.0;
    core::WriteFileAtomically(
        dir / "damage_measured.dat",
        Format("# position_m depth_mm, test (position assumed from the initial contact point)\n"
               "%.4f %.3f\n%.4f %.3f\n",
               x0, -1.0, x0 + direction * *sc.measured.damage_length_m, -1.0));
    damage_plot +=
        ", 'damage_measured.dat' using 1:2 with lines lw 6 dt 2 title 'test: damage "
        "length (drawn at -1 mm)'";
  }
  std::string script = "set terminal pngcairo size 1000,600\nset grid\nset key top right\n";
  script += "set output 'compare_ax.png'\nset title '" + sc.id +
            ": target a_x (filtered as the test data)'\nset xlabel 't [s]'\nset ylabel "
            "'a_x [g]'\n";
  if (sc.measured.peak_ax_g) {
    script += Format("set arrow from graph 0, first %.4f to graph 1, first %.4f nohead dt 2\n",
                     *sc.measured.peak_ax_g, *sc.measured.peak_ax_g);
    script += Format("set label 'test peak %.2f g' at graph 0.02, first %.4f offset 0,0.7\n",
                     *sc.measured.peak_ax_g, *sc.measured.peak_ax_g);
  }
  script += "plot " + ax_plot + "\n";
  script += "unset arrow\nunset label\nset output 'compare_damage.png'\nset title '" + sc.id +
            ": damage on the target''s struck side'\nset xlabel 'position along the side, "
            "target x [m]'\nset ylabel 'crush depth [mm]'\nplot " +
            damage_plot + "\n";
  core::WriteFileAtomically(dir / "compare.gp", script);
  const std::string command = "cd '" + dir.string() + "' && gnuplot compare.gp 2>/dev/null";
  if (std::system(command.c_str()) != 0) {
    return "gnuplot failed or is missing: plots not drawn (script: " +
           (shown_dir / "compare.gp").string() + ")\n";
  }
  return "wrote " + (shown_dir / "compare_ax.png").string() + ", " +
         (shown_dir / "compare_damage.png").string() + "\n";
}

/// One overlaid time history: its file stem, title, y label and value of a sample.
struct Overlay {
  const char* stem;
  const char* title;
  const char* ylabel;
  std::function<double(const core::Sample&)> value;
  bool three_d_only = false;  ///< Drawn only when a run carries roll (the 3-D scene).
};

std::vector<Overlay> Overlays() {
  using S = core::Sample;
  return {
      {"ay", "target a_y (unfiltered)", "a_y [g]",
       [](const S& s) { return s.target.ay_mps2 / kG_mps2; }},
      {"yaw_rate", "target yaw rate", "r [deg/s]",
       [](const S& s) { return s.target.r_radps / core::units::kDeg_rad; }},
      {"target_speed", "target CG speed", "speed [km/h]",
       [](const S& s) { return std::hypot(s.target.u_mps, s.target.v_mps) / kKph_mps; }},
      {"bullet_speed", "bullet CG speed", "speed [km/h]",
       [](const S& s) { return std::hypot(s.bullet.u_mps, s.bullet.v_mps) / kKph_mps; }},
      {"normal_force", "contact normal force on the target", "F_n [N]",
       [](const S& s) { return s.contact.normal_force_N; }},
      {"tangent_force", "contact tangential force on the target (+ forward)", "F_t [N]",
       [](const S& s) { return s.contact.tangent_force_N; }},
      {"position", "contact position along the target''s side", "s [m]",
       [](const S& s) { return s.contact.position_m; }},
      {"roll", "target roll (right side down +)", "roll [deg]",
       [](const S& s) { return s.target.roll_rad / core::units::kDeg_rad; }, true},
      {"contact_height", "contact height above the ground", "height [m]",
       [](const S& s) { return s.contact.height_m; }, true},
  };
}

/// Overlay plots of the time histories of Overlays() (gnuplot, pngcairo): one data file per
/// model and quantity, one script; returns a note for the user.
std::string WriteTimeHistoryPlots(const fs::path& dir, const fs::path& shown_dir,
                                  const std::vector<SceneRun>& runs) {
  const core::Scenario& sc = runs.front().scenario;
  bool any_3d = false;
  for (const SceneRun& run : runs) any_3d = any_3d || run.trajectory.model == "scene3d";
  std::string script =
      "set terminal pngcairo size 1000,600\nset grid\nset key top right\n"
      "set xlabel 't [s]'\n";
  std::string written;
  for (const Overlay& overlay : Overlays()) {
    if (overlay.three_d_only && !any_3d) continue;
    std::string plot;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string name = runs[i].trajectory.model;
      if (overlay.three_d_only && name != "scene3d") continue;
      std::string data = std::string("# t_s ") + overlay.ylabel + ", model " + name + "\n";
      for (const core::Sample& s : runs[i].trajectory.samples) {
        data += Format("%.4f %.6g\n", s.t_s, overlay.value(s));
      }
      const std::string file = std::string(overlay.stem) + "_" + name + ".dat";
      core::WriteFileAtomically(dir / file, data);
      plot += Format("%s'%s' using 1:2 with lines lw 2 title '%s'", plot.empty() ? "" : ", ",
                     file.c_str(), name.c_str());
    }
    const std::string png = std::string("compare_") + overlay.stem + ".png";
    script += "set output '" + png + "'\nset title '" + sc.id + ": " + overlay.title +
              "'\nset ylabel '" + overlay.ylabel + "'\nplot " + plot + "\n";
    written += (written.empty() ? "" : ", ") + png;
  }
  core::WriteFileAtomically(dir / "compare_histories.gp", script);
  const std::string command =
      "cd '" + dir.string() + "' && gnuplot compare_histories.gp 2>/dev/null";
  if (std::system(command.c_str()) != 0) {
    return "gnuplot failed or is missing: time-history plots not drawn\n";
  }
  return "wrote " + written + " in " + shown_dir.string() + "\n";
}

}  // namespace

std::string CompareDifferenceTable(const std::vector<SceneRun>& runs) {
  if (runs.size() < 2) return "";
  const SceneRun& base = runs.front();
  std::string out = Format("%-30s", ("difference from " + base.trajectory.model).c_str());
  for (std::size_t i = 1; i < runs.size(); ++i) {
    out += Format(" %14s", runs[i].trajectory.model.c_str());
  }
  out += "\n";
  for (const Quantity& q : Quantities()) {
    const std::optional<double> base_value = ValueOf(q, base);
    out += Format("%-30s", q.name);
    for (std::size_t i = 1; i < runs.size(); ++i) {
      const std::optional<double> value = ValueOf(q, runs[i]);
      std::string cell = "-";
      if (base_value && value) {
        const double b = *base_value, v = *value;
        cell = std::abs(b) > 1e-12 ? Format("%+.1f %%", 100.0 * (v - b) / std::abs(b))
                                   : Format(q.format, v - b);
      }
      out += Format(" %14s", cell.c_str());
    }
    out += "\n";
  }
  return out;
}

std::string CompareTable(const std::vector<SceneRun>& runs) {
  std::string out = Format("%-30s", "quantity");
  for (const SceneRun& run : runs) out += Format(" %12s", run.trajectory.model.c_str());
  out += Format(" %12s\n", "measured");
  const core::MeasuredValues& m = runs.front().scenario.measured;
  for (const Quantity& q : Quantities()) {
    out += Format("%-30s", q.name);
    for (const SceneRun& run : runs) {
      const std::optional<double> value = ValueOf(q, run);
      out += " " + Format("%12s", value ? Format(q.format, *value).c_str() : "-");
    }
    const std::optional<double> measured = q.measured(m);
    out += " " + Format("%12s", measured ? Format(q.format, *measured).c_str() : "-") + "\n";
  }
  return out;
}

int RunCompare(const CompareOptions& options) {
  const core::Scenario scenario = core::LoadScenario(options.scene, options.sets);
  const std::vector<models::ModelKind> kinds = ParseModels(options.models);
  const fs::path dir = options.out_dir.empty() ? fs::path("out") / scenario.id / "compare"
                                               : fs::path(options.out_dir);
  core::OutputFolder folder(dir,
                            OutputRequestFor("compare", options.force, ScenarioInputs(scenario)));
  const fs::path& stage = folder.staging();
  std::vector<SceneRun> runs;
  for (models::ModelKind kind : kinds) runs.push_back(RunScene(scenario, kind));
  for (const SceneRun& run : runs) WriteRunOutputs(stage / run.trajectory.model, run);
  const std::string table = CompareTable(runs) + "\n" + CompareDifferenceTable(runs);
  core::WriteFileAtomically(stage / "compare.txt", scenario.id + " (" + Version() + ")\n" + table);
  const std::string plots = WritePlots(stage, dir, runs) + WriteTimeHistoryPlots(stage, dir, runs);
  folder.Commit();
  std::cout << scenario.id << ": " << scenario.title << "\n" << table;
  std::cout << "wrote " << (dir / "compare.txt").string() << " and each model's outputs in "
            << dir.string() << "/<model>/\n";
  std::cout << plots;
  return 0;
}

}  // namespace sideswipe::cli
