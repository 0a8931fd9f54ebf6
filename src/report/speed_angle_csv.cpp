// The speed-for-angle family as CSV: see speed_angle_csv.h.
#include "report/speed_angle_csv.h"

#include <vector>

#include "core/csv_table.h"
#include "core/units.h"

namespace sideswipe::report {

using core::units::kDeg_rad;
using core::units::kKph_mps;
using studies::SpeedAngleFamily;
using studies::SpeedSolution;

std::string SpeedAngleCsv(const SpeedAngleFamily& family) {
  // Speeds are empty and the note says why where no speed reproduces the sliding distance; the
  // crush model's family adds the bracket of speeds whose crushed extent matches (its staircase).
  auto solved = [](double (*value)(const SpeedSolution&)) {
    return [value](const SpeedSolution& s) {
      return s.solved ? core::CsvNumber(value(s)) : std::string();
    };
  };
  std::vector<core::CsvColumn<SpeedSolution>> columns = {
      {"angle_deg",
       [](const SpeedSolution& s) { return core::CsvNumber(s.approach_angle_rad / kDeg_rad); }},
      {"approach_speed_kph",
       solved([](const SpeedSolution& s) { return s.approach_speed_mps / kKph_mps; })},
      {"closing_speed_kph",
       solved([](const SpeedSolution& s) { return s.closing_speed_mps / kKph_mps; })},
      {"sliding_distance_m",
       [](const SpeedSolution& s) { return core::CsvNumber(s.sliding_distance_m); }},
      {"evaluations", [](const SpeedSolution& s) { return std::to_string(s.evaluations); }},
      {"solved", [](const SpeedSolution& s) { return core::CsvBool(s.solved); }},
      {"note",
       [](const SpeedSolution& s) { return s.solved ? std::string() : core::CsvQuoted(s.note); }},
  };
  if (family.model == models::ModelKind::kSmac) {
    columns.push_back(
        {"speed_lo_kph", solved([](const SpeedSolution& s) { return s.speed_lo_mps / kKph_mps; })});
    columns.push_back(
        {"speed_hi_kph", solved([](const SpeedSolution& s) { return s.speed_hi_mps / kKph_mps; })});
  }
  return core::CsvTable<SpeedSolution>(std::move(columns)).Text(family.points);
}
}  // namespace sideswipe::report
