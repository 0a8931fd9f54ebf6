// Shared run of one scene (see scene_run.h).
#include "cli/scene_run.h"

#include "core/units.h"
#include "report/run_outputs.h"

#ifndef SIDESWIPE_VERSION
#define SIDESWIPE_VERSION "unknown"
#endif

namespace sideswipe::cli {

using core::units::kG_mps2;
using core::units::kKph_mps;

std::string Version() { return SIDESWIPE_VERSION; }

void WriteRunOutputs(const std::filesystem::path& dir, const SceneRun& run, bool with_timeseries) {
  report::WriteRunOutputs(dir, run, Version(), with_timeseries);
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
  out += Format("  end               %s at %.3f s\n", sum.end_reason.c_str(), sum.end_time_s);
  return out;
}

}  // namespace sideswipe::cli
