// Crush-profile CSV writer (see crush_profile_io.h).
#include "core/crush_profile_io.h"

#include <numbers>

#include "core/atomic_file.h"
#include "core/csv_table.h"

namespace sideswipe::core {

namespace {

/// The columns of a crush profile: each ray's angle, point and crush (also in inches).
const CsvTable<CrushPoint>& CrushProfileTable() {
  constexpr double kInch_m = 0.0254;
  static const CsvTable<CrushPoint> table({
      {"ray_angle_deg",
       [](const CrushPoint& p) { return CsvNumber(p.ray_angle_rad * 180.0 / std::numbers::pi); }},
      {"x_m", [](const CrushPoint& p) { return CsvNumber(p.x_m); }},
      {"y_m", [](const CrushPoint& p) { return CsvNumber(p.y_m); }},
      {"position_m", [](const CrushPoint& p) { return CsvNumber(p.position_m); }},
      {"width_m", [](const CrushPoint& p) { return CsvNumber(p.width_m); }},
      {"crush_m", [](const CrushPoint& p) { return CsvNumber(p.crush_m); }},
      {"max_crush_m", [](const CrushPoint& p) { return CsvNumber(p.max_crush_m); }},
      {"crush_in", [](const CrushPoint& p) { return CsvNumber(p.crush_m / kInch_m); }},
  });
  return table;
}

}  // namespace

std::string CrushProfileCsvHeader() {
  std::string header = CrushProfileTable().HeaderLine();
  header.pop_back();  // the newline
  return header;
}

void WriteCrushProfileCsv(const std::filesystem::path& path, const std::vector<CrushPoint>& profile,
                          const std::string& model, const std::string& what) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "# sideswipe crush profile, model " << model << ", " << what
        << "; body frame of that vehicle; crush_m permanent (after restitution), max_crush_m the "
           "deepest during contact\n"
        << CrushProfileTable().Text(profile);
  });
}

}  // namespace sideswipe::core
