// One run of one scene through the one entry point (models/model_run.h) with its summary: what
// the subcommands, the reproduce studies and the report pass around.
#pragma once

#include "core/scenario.h"
#include "core/trajectory.h"
#include "core/trajectory_summary.h"
#include "models/model_kind.h"

namespace sideswipe::studies {

/// Everything one run produced.
struct SceneRun {
  core::Scenario scenario;
  core::Trajectory trajectory;
  core::Summary summary;
};

/// Simulates `scenario` with `model` and summarizes the result.
SceneRun RunScene(const core::Scenario& scenario, models::ModelKind model);

}  // namespace sideswipe::studies
