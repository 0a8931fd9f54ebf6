// The Bullet 3-D scene's section of the reproduction report (issue 5): the rigid-mode
// cross-validation of the Bullet scene against the planar model on every staged test (same k,
// tolerances 5 % peak target a_x, 3 % delta-V of each vehicle, 5 % sliding distance, 10 % time to
// common velocity) and the roll study in suspension mode (target roll, the drop of the contact
// point along the damage trace, early-contact force and peak accelerations against the planar
// model). Everything is computed when the report is built: 7 rigid runs and 2 suspension runs.
#pragma once

#include <string>

#include "cli/reproduce_report.h"

namespace sideswipe::cli {

/// Appends the cross-validation table and the roll study.
void AppendBulletSceneSection(const ReproduceResults& results, std::string& markdown);

}  // namespace sideswipe::cli
