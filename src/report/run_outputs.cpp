// The files of one run (see run_outputs.h).
#include "report/run_outputs.h"

#include "core/crush_profile_io.h"
#include "core/errors.h"
#include "core/trajectory_io.h"

namespace sideswipe::report {

void WriteRunOutputs(const std::filesystem::path& dir, const studies::SceneRun& run,
                     const std::string& version, bool with_timeseries) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir.string() + ": cannot create folder (" + ec.message() + ")");
  if (with_timeseries) core::WriteTimeseriesCsv(dir / "timeseries.csv", run.trajectory);
  core::WriteSummaryJson(dir / "summary.json", run.summary, run.scenario, run.trajectory, version);
  if (!run.trajectory.target_crush.empty()) {
    const std::string side =
        run.scenario.impact.struck_side == core::StruckSide::kLeft ? "left" : "right";
    core::WriteCrushProfileCsv(dir / "target_crush.csv", run.trajectory.target_crush,
                               run.trajectory.model, "target's struck " + side + " side");
  }
  if (!run.trajectory.bullet_crush.empty()) {
    core::WriteCrushProfileCsv(dir / "bullet_crush.csv", run.trajectory.bullet_crush,
                               run.trajectory.model, "bullet's striking corner");
  }
}

}  // namespace sideswipe::report
