// The CSV writer: every header name sits with its column, cells in column order, free text quoted
// with inner quotes doubled, missing numbers empty.
#include "core/csv_table.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "core/text_format.h"

namespace sideswipe::core {
namespace {

struct Row {
  std::string id;
  double speed_kph;
  std::optional<double> measured;
  std::string note;
};

TEST(CsvTable, HeaderAndCellsComeFromTheSameColumns) {
  const CsvTable<Row> table({
      {"id", [](const Row& r) { return r.id; }},
      {"speed_kph", [](const Row& r) { return CsvNumber(r.speed_kph); }},
      {"measured", [](const Row& r) { return CsvNumber(r.measured, "%.2f"); }},
      {"note", [](const Row& r) { return CsvQuoted(r.note); }},
  });
  const std::vector<Row> rows = {{"O3", 12.345678, 0.5, "ok"},
                                 {"M2", 8.0, std::nullopt, "said \"stop\""}};
  EXPECT_EQ(table.Text(rows),
            "id,speed_kph,measured,note\n"
            "O3,12.3457,0.50,\"ok\"\n"
            "M2,8,,\"said \"\"stop\"\"\"\n");
  // Rows given by pointer format the same.
  const std::vector<const Row*> pointers = {&rows[1]};
  EXPECT_EQ(table.Text(pointers), "id,speed_kph,measured,note\nM2,8,,\"said \"\"stop\"\"\"\n");
  EXPECT_EQ(CsvBool(true), "true");
}

// The time history's cell writer gives core::Format's characters (printf's, but no negative zero)
// for "%.10g" and "%.6g", its shortcuts for whole numbers included (a CSV diff against the old
// writer would show any difference but -0).
TEST(CsvTable, AppendedNumbersAreFormatCharacters) {
  const std::vector<double> values = {
      0.0,         -0.0,   1.0,    2.0,   -1.0,      3.0,         0.5,  1e-300,       1e300,
      123456789.0, 1.0e10, 2.5e-5, -9.81, 1.0 / 3.0, 299792458.0, 1e-7, 12345678901.0};
  for (const int precision : {6, 10}) {
    for (const double v : values) {
      std::string cell = "x,";
      AppendCsvNumber(cell, v, precision);
      EXPECT_EQ(cell, "x," + Format("%.*g", precision, v)) << v << " at precision " << precision;
    }
  }
}

}  // namespace
}  // namespace sideswipe::core
