// The Bullet 3-D scene's section of the report (issue 5): the rigid-mode cross-validation against
// the planar model on every staged test and the roll study in suspension mode, formatted from
// studies/scene3d_cross_validation.h.
#pragma once

#include <string>

#include "report/report.h"

namespace sideswipe::report {

/// Appends the cross-validation table and the roll study.
void AppendScene3dSection(const ReportInput& input, std::string& markdown);

}  // namespace sideswipe::report
