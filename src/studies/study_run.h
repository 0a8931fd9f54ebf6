// One simulation as the studies use it: the planar model (analytic/planar_model.h) run with
// record_forces off into a caller-owned Trajectory whose storage is reused (about 250 us a run),
// and the few quantities the inverse problems read from it. Also the scenario edits the studies
// make (stiffness, speed, angle) and the closing speed of an impact configuration.
#pragma once

#include <string>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "core/trajectory_summary.h"
#include "models/model_kind.h"

namespace sideswipe::studies {

/// Runs `scenario` into `scratch` (kinematics only) and returns its sliding distance, max s - min
/// s over the contact [m] (docs/model.md "Contact between the vehicles").
double SimulateSlidingDistance_m(const core::Scenario& scenario, core::Trajectory& scratch);

/// Runs `scenario` into `scratch` (kinematics only) and returns the full summary.
core::Summary SimulateSummary(const core::Scenario& scenario, core::Trajectory& scratch);

/// Runs `scenario` with `model` into `scratch` (kinematics only) and returns the full summary.
core::Summary SimulateSummary(const core::Scenario& scenario, models::ModelKind model,
                              core::Trajectory& scratch);

/// Whether `model` has the input `path` ("contact.stiffness", "measured.patch_width", ... as in
/// core::UncertainInputPaths) that a study varies: the crush model has no spring stiffness, its own
/// friction (smac.mu) instead of contact.mu_slide, and matches the damage length itself, so the
/// patch width plays no part in it.
bool CanVary(models::ModelKind model, const std::string& path);

/// Throws InputError naming the model and the parameter when !CanVary(model, path); `command`
/// names the study.
void RequireCanVary(models::ModelKind model, const std::string& path, const std::string& command);

/// Throws InputError unless the contact law has a stiffness that tuning can vary (linear or
/// spring-dashpot); `command` names the subcommand in the message.
void RequireTunableLaw(const core::Scenario& scenario, const std::string& command);

/// The measured sliding distance (damage length - patch width) [m]; throws InputError naming the
/// scene file and the missing [measured] key, or a non-positive difference.
double MeasuredSlidingDistance_m(const core::Scenario& scenario);

/// Magnitude of the bullet's velocity relative to the target at first contact [m/s].
double ClosingSpeed_mps(const core::Scenario& scenario);

/// Component of that relative velocity along the target's x axis [m/s].
double ClosingSpeedAlongTargetX_mps(const core::Scenario& scenario);

/// Asks the C library to keep freed heap memory (glibc: M_TRIM_THRESHOLD 64 MB) instead of
/// returning every freed heap top above 128 kB to the system: the summary's filter buffers
/// (about 0.4 MB a run) would otherwise be faulted in afresh on every Monte Carlo sample, which
/// measured as much system time as simulation time. Process-wide, idempotent, no-op elsewhere.
void KeepFreedHeapMemory();

/// `scenario` with stiffness `k_N_per_m` (linear or spring-dashpot law).
core::Scenario WithStiffness(core::Scenario scenario, double k_N_per_m);

}  // namespace sideswipe::studies
