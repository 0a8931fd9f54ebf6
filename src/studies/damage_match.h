// What a study matches to the measured damage, per model (docs/model.md "Inverse problems"): the
// spring and scene3d models leave no crush, so their sliding distance (max s - min s over the
// contact) is matched to the measured damage length minus the contact-patch width within the
// paper's 1 mm; the smac crush model leaves a crush profile, and its own damage length (the
// crushed extent of the target's struck side, each crushed ray standing for its width of outline,
// as the paper read EDSMAC's) is matched to the measured damage length itself. That length is a
// staircase in any parameter (it moves by one ray's width at a time), so for smac a study reports
// the bracket of values that give the measured length within half a ray's width when no 1 mm root
// exists (staircase_root.h).
#pragma once

#include <string>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "models/model_kind.h"

namespace sideswipe::studies {

/// The quantity of a run that a model's studies match.
enum class DamageMeasure {
  kSlidingDistance,  ///< spring, scene3d: max s - min s over the contact [m].
  kCrushedExtent,    ///< smac: the crushed extent of the target's struck side [m].
};

DamageMeasure MeasureOf(models::ModelKind model);

/// Throws InputError naming --model when `model` has no damage to match: the impulse model has
/// neither a sliding distance nor a crushed extent (docs/impulse-model.md), so `command` (tune,
/// sweep, sensitivity, reconstruct) cannot use it.
void RequireDamageMeasure(models::ModelKind model, const std::string& command);

/// "sliding distance" or "damage length (crushed extent)", for messages and reports.
std::string MeasureName(DamageMeasure measure);

/// The measured value the model's measure is matched to [m]: damage length - patch width for the
/// sliding distance (MeasuredSlidingDistance_m), the damage length for the crushed extent. Throws
/// InputError naming the scene file and the missing [measured] key.
double MeasuredDamage_m(const core::Scenario& scenario, models::ModelKind model);

/// One run of `scenario` with `model` (kinematics only) into `scratch`; returns its measure [m].
/// `recording`: what `scratch` keeps (core::Recording); the key instants are all the sliding
/// distance needs, kSummary lets the caller summarise the run next. The crush model keeps at least
/// the summary's reduction (its measure is the summary's damage length).
double SimulateDamage_m(const core::Scenario& scenario, models::ModelKind model,
                        core::Trajectory& scratch,
                        core::Recording recording = core::Recording::kKeyInstants);

/// Half the outline width that one ray of the crush model stands for at the ends of the crushed
/// extent of the run in `scratch` [m] (a smac run); half the width of the ray nearest the initial
/// contact point when nothing is crushed.
double HalfRayWidth_m(const core::Trajectory& scratch, const core::Scenario& scenario);

}  // namespace sideswipe::studies
