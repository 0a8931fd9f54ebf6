// The one CSV writer: a table is a list of columns, each its header name declared together with
// the function that formats its cell from a row, so a header can never drift from its columns.
//
//   const core::CsvTable<Run> table({{"id", [](const Run& r) { return r.id; }},
//                                    {"speed_kph", [](const Run& r) { return CsvNumber(r.v); }}});
//   std::string csv = table.Text(runs);  // header line, then one line per row
//
// Cells are written as the formatter returns them; CsvQuoted() quotes free text. No trailing
// separator, "\n" line ends.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sideswipe::core {

/// One column: its header name and the formatter of its cell.
template <typename Row>
struct CsvColumn {
  std::string name;
  std::function<std::string(const Row&)> cell;
};

template <typename Row>
class CsvTable {
 public:
  explicit CsvTable(std::vector<CsvColumn<Row>> columns) : columns_(std::move(columns)) {}

  /// The header line, "\n"-terminated.
  std::string HeaderLine() const {
    std::string line;
    for (std::size_t i = 0; i < columns_.size(); ++i) line += (i ? "," : "") + columns_[i].name;
    return line + "\n";
  }

  /// One row's line, "\n"-terminated.
  std::string Line(const Row& row) const {
    std::string line;
    line.reserve(16 * columns_.size());
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      if (i) line += ',';
      line += columns_[i].cell(row);
    }
    return line + "\n";
  }

  /// The header line and one line per row of `rows` (any range of Row or of const Row*).
  template <typename Rows>
  std::string Text(const Rows& rows) const {
    std::string text = HeaderLine();
    for (const auto& row : rows) text += Line(Deref(row));
    return text;
  }

  const std::vector<CsvColumn<Row>>& columns() const { return columns_; }

 private:
  static const Row& Deref(const Row& row) { return row; }
  static const Row& Deref(const Row* row) { return *row; }

  std::vector<CsvColumn<Row>> columns_;
};

/// `value` in printf `format` (default "%.6g", the tables' six significant digits).
std::string CsvNumber(double value, const char* format = "%.6g");
/// Appends `value` as "%.<precision>g" prints it (precision 1 to 17) to `out`, without a
/// temporary string: the cell writer of large tables (the time history's 250,000 cells).
void AppendCsvNumber(std::string& out, double value, int precision);
/// Most characters WriteCsvNumber writes.
inline constexpr int kCsvNumberMaxChars = 32;
/// The same characters written at `out` (room for kCsvNumberMaxChars); returns their end.
char* WriteCsvNumber(char* out, double value, int precision);
/// As above, or an empty cell when `value` is missing.
std::string CsvNumber(const std::optional<double>& value, const char* format = "%.6g");
/// "true" or "false".
std::string CsvBool(bool value);
/// `text` in double quotes, inner double quotes doubled (RFC 4180).
std::string CsvQuoted(const std::string& text);

}  // namespace sideswipe::core
