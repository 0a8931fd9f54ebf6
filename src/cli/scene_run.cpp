// Shared run of one scene (see scene_run.h).
#include "cli/scene_run.h"

#include <cstdarg>
#include <cstdio>

#include "core/crush_profile_io.h"
#include "core/errors.h"
#include "core/trajectory_io.h"
#include "core/units.h"
#include "models/model_run.h"

#ifndef SIDESWIPE_VERSION
#define SIDESWIPE_VERSION "unknown"
#endif

namespace sideswipe::cli {

using core::units::kG_mps2;
using core::units::kKph_mps;

std::string Version() { return SIDESWIPE_VERSION; }

std::string Format(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  const int size = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::string text(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  std::vsnprintf(text.data(), text.size() + 1, format, args);
  va_end(args);
  return text;
}

SceneRun RunScene(const core::Scenario& scenario, models::ModelKind model) {
  SceneRun run;
  run.scenario = scenario;
  models::Run(scenario, model, run.trajectory);
  run.summary = core::Summarize(run.trajectory, scenario);
  return run;
}

void WriteRunOutputs(const std::filesystem::path& dir, const SceneRun& run, bool with_timeseries) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir.string() + ": cannot create folder (" + ec.message() + ")");
  if (with_timeseries) core::WriteTimeseriesCsv(dir / "timeseries.csv", run.trajectory);
  core::WriteSummaryJson(dir / "summary.json", run.summary, run.scenario, run.trajectory,
                         Version());
  if (!run.trajectory.target_crush.empty()) {
    const std::string side =
        run.scenario.impact.struck_side == core::StruckSide::kLeft ? "left" : "right";
    core::WriteCrushProfileCsv(dir / "target_crush.csv", run.trajectory.target_crush,
                               run.trajectory.model, "target's struck " + side + " side");
  }
  if (!run.trajectory.bullet_crush.empty()) {
    core::WriteCrushProfileCsv(dir / "bullet_crush.csv", run.trajectory.bullet_crush,
                               run.trajectory.model, "bullet's striking corner");
  }
}

namespace {

std::string Measured(const std::optional<double>& value, const char* format, double scale = 1.0) {
  if (!value) return "";
  return "   (measured " + Format(format, *value / scale) + ")";
}

}  // namespace

std::string HumanSummary(const SceneRun& run) {
  const core::Scenario& s = run.scenario;
  const core::Summary& sum = run.summary;
  const core::MeasuredValues& m = s.measured;
  std::string out;
  out += Format("%s: bullet at %.2f km/h, %.1f deg, into the target's %s side; k = %.1f lbf/in\n",
                s.id.c_str(), s.impact.approach_speed_mps / kKph_mps,
                s.impact.approach_angle_rad / core::units::kDeg_rad,
                s.impact.struck_side == core::StruckSide::kLeft ? "left" : "right",
                s.contact.law.stiffness_N_per_m / core::units::kLbfPerIn_N_per_m);
  out += Format("  target peak a_x   %+.3f g", sum.target.peak_ax_mps2 / kG_mps2) +
         Measured(m.peak_ax_g, "%.2f g") + "\n";
  out += Format("  target peak a_y   %+.3f g (opposite %+.3f g)", sum.target.peak_ay_mps2 / kG_mps2,
                sum.target.peak_ay_opposite_mps2 / kG_mps2) +
         Measured(m.peak_ay_g, "%.2f g") + "\n";
  out += Format("  target delta-V    %.2f km/h", sum.target.delta_v_mps / kKph_mps) +
         Measured(m.delta_v_mps, "%.1f km/h", kKph_mps) + "\n";
  out += Format("  bullet peak a_x   %+.3f g, delta-V %.2f km/h\n",
                sum.bullet.peak_ax_mps2 / kG_mps2, sum.bullet.delta_v_mps / kKph_mps);
  out += Format("  common velocity   %s at %.3f s",
                sum.contact.reached_common_velocity ? "reached" : "not reached",
                sum.contact.time_to_common_velocity_s) +
         Measured(m.duration_s, "%.2f s") + "\n";
  out += Format("  contact           %s, duration %.3f s, peak normal force %.0f N\n",
                sum.contact.separated ? "separated" : "not separated within the run",
                sum.contact.duration_s, sum.contact.peak_normal_force_N);
  out += Format("  sliding distance  %.3f m", sum.contact.sliding_distance_m) +
         Measured(m.SlidingDistance_m(), "%.2f m") + "\n";
  out += Format("  damage length     %.3f m (patch %.2f m)", sum.contact.damage_length_m,
                sum.contact.patch_width_m) +
         Measured(m.damage_length_m, "%.2f m") + "\n";
  if (run.trajectory.model == "smac") {
    out += Format("  largest crush     %.1f mm (%.2f in) on the target's side",
                  sum.contact.max_crush_m * 1000.0, sum.contact.max_crush_m / 0.0254) +
           Measured(m.crush_depth_m, "%.1f mm", 0.001) + "\n";
  }
  out += Format("  end               %s at %.3f s%s\n", sum.end_reason.c_str(), sum.end_time_s,
                sum.hit_step_limit ? " (step limit reached)" : "");
  return out;
}

}  // namespace sideswipe::cli
