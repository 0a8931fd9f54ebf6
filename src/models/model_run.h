// The one entry point that runs a collision model (docs/architecture.md "The one entry point"):
// every subcommand, study, the diagnosis, the renderer and the report run a Scenario through
// Run() with a ModelKind; nothing else calls the planar integrator or builds a Bullet world. What
// a model cannot do with a scene (an effect it has no law for) is refused here, before it runs,
// with an InputError naming the model and the thing; never silently dropped.
#pragma once

#include "core/scenario.h"
#include "core/trajectory.h"
#include "models/model_kind.h"

namespace sideswipe::models {

/// What a caller wants recorded beyond the kinematics.
struct RunOptions {
  /// Record forces, overlap and contact position at every sample (time-history files, renders,
  /// diagnosis channels). Studies that read only the summary turn it off: the planar models are
  /// then several times faster. The 3-D scene always records them.
  bool record_forces = true;
  /// What the planar models keep of the time history (core::Recording): every sample, only their
  /// reduction for the summary, or only the key instants. The 3-D scene and the impulse model
  /// always keep samples.
  core::Recording recording = core::Recording::kSamples;
};

/// Throws core::InputError when `kind` cannot apply something `scenario` asks for (an effect of
/// [effects], the crush model without a [smac] section). The message names the scene file, the
/// key, the value, the model and what it can do instead.
void RequireCanRun(const core::Scenario& scenario, ModelKind kind);

/// Runs `scenario` with `kind` from first contact to the end condition (docs/model.md "Start, end,
/// integration") into the caller-owned `out`, whose sample storage is reused across runs (the
/// Monte Carlo keeps one per thread). `out.model` is ModelName(kind); the crush model also fills
/// the crush profiles, the 3-D scene the roll, pitch and heave. Throws core::InputError (refusal
/// or unusable configuration) and core::ModelError (the run could not go on).
void Run(const core::Scenario& scenario, ModelKind kind, core::Trajectory& out,
         const RunOptions& options = {});

/// The same run into a fresh trajectory.
core::Trajectory Run(const core::Scenario& scenario, ModelKind kind,
                     const RunOptions& options = {});

}  // namespace sideswipe::models
