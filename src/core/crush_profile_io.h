// Writer of the crush profiles a crush model leaves in a Trajectory (target_crush, bullet_crush):
// one CSV per profile, one row per ray, columns `<quantity>_<unit>`, written atomically. The files
// sit beside timeseries.csv: target_crush.csv (depth against position along the target's struck
// side) and bullet_crush.csv (the bullet's striking corner).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/trajectory.h"

namespace sideswipe::core {

/// Header of a crush-profile CSV, comma-separated, without newline.
std::string CrushProfileCsvHeader();

/// Writes `profile` to `path`; `what` names it in the comment line ("target's left side", ...).
void WriteCrushProfileCsv(const std::filesystem::path& path, const std::vector<CrushPoint>& profile,
                          const std::string& model, const std::string& what);

}  // namespace sideswipe::core
