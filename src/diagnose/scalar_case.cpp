// Measured scalars and their model values: see scalar_case.h.
#include "diagnose/scalar_case.h"

#include <cmath>

#include "core/trajectory_summary.h"
#include "core/units.h"
#include "models/model_run.h"
#include "studies/paper_reproduction.h"

namespace sideswipe::diagnose {
namespace {
constexpr double kG = core::units::kG_mps2;
constexpr double kKph_mps = core::units::kKph_mps;
}  // namespace

std::vector<ScalarQuantity> MeasuredScalars(const core::Scenario& s) {
  const core::MeasuredValues& m = s.measured;
  std::vector<ScalarQuantity> q;
  if (m.peak_ax_g) q.push_back({"peak_ax", "g", 1.0 / kG, *m.peak_ax_g * kG, 0.02 * kG});
  if (m.peak_ay_g) q.push_back({"peak_ay", "g", 1.0 / kG, *m.peak_ay_g * kG, 0.02 * kG});
  if (m.delta_v_mps) q.push_back({"delta_v", "km/h", 3.6, *m.delta_v_mps, 0.3 * kKph_mps});
  if (m.duration_s) q.push_back({"duration", "ms", 1000.0, *m.duration_s, 0.050});
  if (m.damage_length_m) q.push_back({"damage_length", "m", 1.0, *m.damage_length_m, 0.02});
  const double lbf = 1.0 / core::units::kPoundForce_N;
  auto force = [&](const char* name, const std::optional<double>& v) {
    if (v) q.push_back({name, "lbf", lbf, *v, kForceRelativeUncertainty * std::abs(*v)});
  };
  force("bullet_fx", m.bullet_fx_N);
  force("bullet_fy", m.bullet_fy_N);
  force("target_fx", m.target_fx_N);
  force("target_fy", m.target_fy_N);
  return q;
}

std::vector<double> ModelScalars(const core::Scenario& scenario,
                                 const std::vector<ScalarQuantity>& quantities,
                                 core::Trajectory& scratch, models::ModelKind kind) {
  core::Scenario s = scenario;
  s.solver.end_time_s = std::min(s.solver.end_time_s, 3.0);
  bool forces = false;
  for (const ScalarQuantity& q : quantities) forces = forces || q.unit == "lbf";
  // The sliding distance needs the contact position: forces recorded. Only the peak bumper
  // forces read the samples; the other quantities come from the summary, which a run that keeps
  // only the samples' reduction gives bit for bit (core::Recording::kSummary).
  models::RunOptions options;
  options.recording = forces ? core::Recording::kSamples : core::Recording::kSummary;
  models::Run(s, kind, scratch, options);
  const core::Summary sum = core::Summarize(scratch, s);
  studies::PeakFrameForces f;
  if (forces) f = studies::PeakBumperForces(scratch, s);
  std::vector<double> out;
  for (const ScalarQuantity& q : quantities) {
    double v = 0.0;
    if (q.name == "peak_ax") v = sum.target.peak_ax_mps2;
    if (q.name == "peak_ay") v = sum.target.peak_ay_mps2;
    if (q.name == "delta_v") v = sum.target.delta_v_mps;
    if (q.name == "duration") v = sum.contact.time_to_common_velocity_s;
    if (q.name == "damage_length") v = sum.contact.damage_length_m;
    if (q.name == "bullet_fx") v = f.bullet_fx_N;
    if (q.name == "bullet_fy") v = f.bullet_fy_N;
    if (q.name == "target_fx") v = f.target_fx_N;
    if (q.name == "target_fy") v = f.target_fy_N;
    out.push_back(v);
  }
  return out;
}

}  // namespace sideswipe::diagnose
