// Study runs and scenario edits (see study_run.h).
#include "studies/study_run.h"

#include <cmath>
#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "core/errors.h"
#include "models/model_run.h"

namespace sideswipe::studies {

double SimulateSlidingDistance_m(const core::Scenario& scenario, core::Trajectory& scratch) {
  models::Run(
      scenario, models::ModelKind::kSpring, scratch,
      models::RunOptions{.record_forces = false, .recording = core::Recording::kKeyInstants});
  return scratch.key.max_position_m - scratch.key.min_position_m;
}

core::Summary SimulateSummary(const core::Scenario& scenario, core::Trajectory& scratch) {
  models::Run(scenario, models::ModelKind::kSpring, scratch,
              models::RunOptions{.record_forces = false, .recording = core::Recording::kSummary});
  return core::Summarize(scratch, scenario);
}

core::Summary SimulateSummary(const core::Scenario& scenario, models::ModelKind model,
                              core::Trajectory& scratch) {
  models::Run(scenario, model, scratch,
              models::RunOptions{.record_forces = false, .recording = core::Recording::kSummary});
  return core::Summarize(scratch, scenario);
}

bool CanVary(models::ModelKind model, const std::string& path) {
  if (model != models::ModelKind::kSmac) return true;
  return path != "contact.stiffness" && path != "contact.mu_slide" &&
         path != "measured.patch_width";
}

void RequireCanVary(models::ModelKind model, const std::string& path, const std::string& command) {
  if (CanVary(model, path)) return;
  throw core::InputError(
      "--model " + models::ModelName(model), path,
      "an input that model has: `" + command + "` cannot vary " + path + " with the " +
          models::ModelName(model) +
          " model (the crush model has no spring stiffness, uses smac.mu as its friction and "
          "matches the damage length itself); use --model spring or scene3d, or drop it");
}

void RequireTunableLaw(const core::Scenario& scenario, const std::string& command) {
  using Kind = core::ForceLawSpec::Kind;
  const Kind kind = scenario.contact.law.kind;
  if (kind != Kind::kLinear && kind != Kind::kSpringDashpot) {
    throw core::InputError(scenario.source_file + ": contact.law", "a non-linear law",
                           "law = \"linear\" or \"spring_dashpot\" (`" + command +
                               "` varies the stiffness k of eq. 1)");
  }
}

double MeasuredSlidingDistance_m(const core::Scenario& scenario) {
  const core::MeasuredValues& m = scenario.measured;
  if (!m.damage_length_m) {
    throw core::InputError(scenario.source_file + ": measured.damage_length", "nothing",
                           "the measured damage length on the target (e.g. damage_length_cm = "
                           "69), which the sliding distance is matched to");
  }
  if (!m.patch_width_m) {
    throw core::InputError(scenario.source_file + ": measured.patch_width", "nothing",
                           "the contact-patch width on the bullet bumper (e.g. patch_width_m = "
                           "0.15; the paper's tests had 0.10-0.20 m)");
  }
  const double sliding_m = *m.damage_length_m - *m.patch_width_m;
  if (!(sliding_m > 0.0)) {
    throw core::InputError(scenario.source_file + ": measured.damage_length - patch_width",
                           std::to_string(sliding_m) + " m",
                           "a positive sliding distance (damage longer than the patch)");
  }
  return sliding_m;
}

double ClosingSpeed_mps(const core::Scenario& scenario) {
  return scenario.impact.ClosingSpeed_mps();
}

double ClosingSpeedAlongTargetX_mps(const core::Scenario& scenario) {
  return scenario.impact.approach_speed_mps * std::cos(scenario.impact.approach_angle_rad) -
         scenario.impact.target_speed_mps;
}

void KeepFreedHeapMemory() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] { mallopt(M_TRIM_THRESHOLD, 64 << 20); });
#endif
}

core::Scenario WithStiffness(core::Scenario scenario, double k_N_per_m) {
  scenario.contact.law.stiffness_N_per_m = k_N_per_m;
  return scenario;
}

}  // namespace sideswipe::studies
