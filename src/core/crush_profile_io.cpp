// Crush-profile CSV writer (see crush_profile_io.h).
#include "core/crush_profile_io.h"

#include <cstdio>
#include <numbers>

#include "core/atomic_file.h"

namespace sideswipe::core {

std::string CrushProfileCsvHeader() {
  return "ray_angle_deg,x_m,y_m,position_m,width_m,crush_m,max_crush_m,crush_in";
}

void WriteCrushProfileCsv(const std::filesystem::path& path, const std::vector<CrushPoint>& profile,
                          const std::string& model, const std::string& what) {
  constexpr double kInch_m = 0.0254;
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "# sideswipe crush profile, model " << model << ", " << what
        << "; body frame of that vehicle; crush_m permanent (after restitution), max_crush_m the "
           "deepest during contact\n"
        << CrushProfileCsvHeader() << "\n";
    char line[256];
    for (const CrushPoint& p : profile) {
      std::snprintf(line, sizeof line, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                    p.ray_angle_rad * 180.0 / std::numbers::pi, p.x_m, p.y_m, p.position_m,
                    p.width_m, p.crush_m, p.max_crush_m, p.crush_m / kInch_m);
      out << line;
    }
  });
}

}  // namespace sideswipe::core
