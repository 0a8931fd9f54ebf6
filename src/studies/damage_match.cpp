// The measure a study matches (see damage_match.h).
#include "studies/damage_match.h"

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/trajectory_summary.h"
#include "models/model_run.h"
#include "studies/study_run.h"

namespace sideswipe::studies {

DamageMeasure MeasureOf(models::ModelKind model) {
  return model == models::ModelKind::kSmac ? DamageMeasure::kCrushedExtent
                                           : DamageMeasure::kSlidingDistance;
}

void RequireDamageMeasure(models::ModelKind model, const std::string& command) {
  if (model != models::ModelKind::kImpulse) return;
  throw core::InputError("--model", models::ModelName(model),
                         "a model with a damage to match (spring, smac or scene3d): `" + command +
                             "` matches the damage length, and the impulse model has neither a "
                             "sliding distance nor a crushed extent");
}

std::string MeasureName(DamageMeasure measure) {
  return measure == DamageMeasure::kCrushedExtent ? "damage length (crushed extent)"
                                                  : "sliding distance";
}

double MeasuredDamage_m(const core::Scenario& scenario, models::ModelKind model) {
  if (MeasureOf(model) == DamageMeasure::kSlidingDistance) {
    return MeasuredSlidingDistance_m(scenario);
  }
  if (!scenario.measured.damage_length_m) {
    throw core::InputError(scenario.source_file + ": measured.damage_length", "nothing",
                           "the measured damage length on the target (e.g. damage_length_cm = "
                           "69), which the smac model's crushed extent is matched to");
  }
  return *scenario.measured.damage_length_m;
}

double SimulateDamage_m(const core::Scenario& scenario, models::ModelKind model,
                        core::Trajectory& scratch, core::Recording recording) {
  const bool extent = MeasureOf(model) == DamageMeasure::kCrushedExtent;
  if (extent && recording == core::Recording::kKeyInstants) recording = core::Recording::kSummary;
  models::Run(scenario, model, scratch,
              models::RunOptions{.record_forces = false, .recording = recording});
  if (!extent) {
    return scratch.key.max_position_m - scratch.key.min_position_m;
  }
  // The summary's damage length is the crushed extent for the crush model
  // (core/trajectory_summary).
  return core::Summarize(scratch, scenario).contact.damage_length_m;
}

double HalfRayWidth_m(const core::Trajectory& scratch, const core::Scenario& scenario) {
  const core::CrushPoint* lo = nullptr;
  const core::CrushPoint* hi = nullptr;
  const core::CrushPoint* nearest = nullptr;
  for (const core::CrushPoint& p : scratch.target_crush) {
    if (nearest == nullptr ||
        std::abs(p.position_m - scenario.impact.contact_point_x_m) <
            std::abs(nearest->position_m - scenario.impact.contact_point_x_m)) {
      nearest = &p;
    }
    if (!(p.crush_m > 0.0)) continue;
    if (lo == nullptr || p.position_m < lo->position_m) lo = &p;
    if (hi == nullptr || p.position_m > hi->position_m) hi = &p;
  }
  if (lo != nullptr) return 0.25 * (lo->width_m + hi->width_m);
  if (nearest != nullptr) return 0.5 * nearest->width_m;
  throw core::ModelError(scenario.id + ": the " + scratch.model +
                         " run has no crush profile to measure a ray's width on");
}

}  // namespace sideswipe::studies
