// One run of one scene (see scene_run.h).
#include "studies/scene_run.h"

#include "models/model_run.h"

namespace sideswipe::studies {

SceneRun RunScene(const core::Scenario& scenario, models::ModelKind model) {
  SceneRun run;
  run.scenario = scenario;
  models::Run(scenario, model, run.trajectory);
  run.summary = core::Summarize(run.trajectory, scenario);
  return run;
}

}  // namespace sideswipe::studies
