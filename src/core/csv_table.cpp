// Cell formatters of the CSV writer (see csv_table.h).
#include "core/csv_table.h"

#include "core/text_format.h"

namespace sideswipe::core {

std::string CsvNumber(double value, const char* format) { return Format(format, value); }

std::string CsvNumber(const std::optional<double>& value, const char* format) {
  return value ? Format(format, *value) : std::string();
}

std::string CsvBool(bool value) { return value ? "true" : "false"; }

std::string CsvQuoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace sideswipe::core
