// The scene3d model, the 3-D sideswipe on the Bullet engine: the scene of scene_builder.h stepped
// at the [scene3d] fixed step from first contact to the planar model's end condition (docs/model.md
// "Start, end, integration": separated and apart for the hold time, both at rest, or the end time),
// recorded at the output rate by scene_recorder.h. Same inputs and outputs as
// analytic/planar_model.h, so the two compare sample for sample.
#pragma once

#include "core/scenario.h"
#include "core/trajectory.h"

namespace sideswipe::scenes {

/// Runs the 3-D scene of `scenario` (its [scene3d] mode) into `out` (model "scene3d"), whose
/// sample storage is reused. Throws core::InputError on an unusable configuration,
/// core::ModelError when the state becomes non-finite.
void SimulateScene3dInto(const core::Scenario& scenario, core::Trajectory& out);

/// The same into a fresh trajectory.
core::Trajectory SimulateScene3d(const core::Scenario& scenario);

}  // namespace sideswipe::scenes
