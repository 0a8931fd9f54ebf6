// Cell formatters of the CSV writer (see csv_table.h).
#include "core/csv_table.h"

#include <cmath>
#include <cstdlib>

#include "core/general_number.h"
#include "core/text_format.h"

namespace sideswipe::core {
namespace {

/// The precision of a "%.<N>g" format, or -1 for any other format.
int GeneralPrecision(const char* format) {
  if (format[0] != '%' || format[1] != '.') return -1;
  char* end = nullptr;
  const long precision = std::strtol(format + 2, &end, 10);
  if (end == format + 2 || end[0] != 'g' || end[1] != '\0' || precision > 17) return -1;
  return static_cast<int>(precision);
}

}  // namespace

std::string CsvNumber(double value, const char* format) {
  // "%.<N>g" through AppendGeneralNumber (printf's characters for that precision, at a fraction
  // of vsnprintf's cost: a time history has 300,000 cells).
  const int precision = GeneralPrecision(format);
  if (precision < 0) return Format(format, value);
  if (value == 0.0) return "0";  // -0 too: no negative zero (core/text_format.h)
  std::string text;
  AppendGeneralNumber(text, value, precision);
  return text;
}

char* WriteCsvNumber(char* out, double value, int precision) {
  // Whole numbers of a few digits (zeros, flags, states: most cells of a time history) print
  // as their digits under "%g" at any precision of at least 2; -0 prints as 0, as core::Format
  // prints it.
  if (value == 0.0) {
    *out = '0';
    return out + 1;
  }
  if (precision >= 2 && (value == 1.0 || value == 2.0)) {
    *out = value == 1.0 ? '1' : '2';
    return out + 1;
  }
  return WriteGeneralNumber(out, value, precision);
}

void AppendCsvNumber(std::string& out, double value, int precision) {
  char text[kCsvNumberMaxChars];
  out.append(text, WriteCsvNumber(text, value, precision));
}

std::string CsvNumber(const std::optional<double>& value, const char* format) {
  return value ? CsvNumber(*value, format) : std::string();
}

std::string CsvBool(bool value) { return value ? "true" : "false"; }

std::string CsvQuoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace sideswipe::core
