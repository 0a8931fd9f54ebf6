// Reader of measured time series: see measured_series.h.
#include "core/measured_series.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "core/units.h"

namespace sideswipe::core {
namespace {

struct ChannelInfo {
  const char* column;
  double to_si;
};

constexpr std::array<ChannelInfo, kMeasuredChannelCount> kChannels = {{
    {"target_ax_g", units::kG_mps2},
    {"target_ay_g", units::kG_mps2},
    {"bullet_ax_g", units::kG_mps2},
    {"bullet_ay_g", units::kG_mps2},
    {"target_yaw_rate_dps", units::kDeg_rad},
    {"bullet_yaw_rate_dps", units::kDeg_rad},
    {"target_vx_kph", units::kKph_mps},
    {"bullet_vx_kph", units::kKph_mps},
    {"contact_fn_N", 1.0},
    {"contact_ft_N", 1.0},
    {"contact_s_m", 1.0},
}};

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// Where an error is: "file:line: column".
std::string At(const std::string& source, int line, const std::string& column) {
  return source + ":" + std::to_string(line) + ": " + column;
}

double ParseNumber(const std::string& field, const std::string& where) {
  double value = 0.0;
  const char* begin = field.data();
  const char* end = begin + field.size();
  if (!field.empty() && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end) {
    throw InputError(where, "'" + field + "'", "a number");
  }
  if (!std::isfinite(value)) throw InputError(where, field, "a finite number");
  return value;
}

}  // namespace

const char* ChannelColumn(MeasuredChannel channel) {
  return kChannels[static_cast<int>(channel)].column;
}

double ChannelToSi(MeasuredChannel channel) { return kChannels[static_cast<int>(channel)].to_si; }

MeasuredSeries ParseMeasuredCsv(const std::string& text, const std::string& source) {
  MeasuredSeries out;
  out.source = source;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  std::vector<int> column_channel;  // per column: channel index, -1 ignored, -2 time
  std::vector<std::string> header;
  bool have_header = false;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  while (std::getline(in, line)) {
    ++line_number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const std::vector<std::string> fields = SplitFields(trimmed);
    if (!have_header) {
      header = fields;
      have_header = true;
      bool have_time = false;
      for (std::size_t c = 0; c < fields.size(); ++c) {
        const std::string& name = fields[c];
        for (std::size_t p = 0; p < c; ++p) {
          if (header[p] == name) {
            throw InputError(At(source, line_number, "column " + std::to_string(c + 1)),
                             "'" + name + "' a second time", "each column once");
          }
        }
        if (name == "t_s") {
          column_channel.push_back(-2);
          have_time = true;
          continue;
        }
        int found = -1;
        for (int k = 0; k < kMeasuredChannelCount; ++k) {
          if (name == kChannels[k].column) found = k;
        }
        if (found < 0) {
          out.warnings.push_back(At(source, line_number, "column '" + name + "'") +
                                 " is not a recognised channel; ignored");
        }
        column_channel.push_back(found);
      }
      if (!have_time) {
        throw InputError(At(source, line_number, "header"), "'" + trimmed + "'",
                         "a header with a t_s column (seconds from first contact)");
      }
      continue;
    }
    if (out.t_s.size() >= kMaxMeasuredRows) {
      throw InputError(At(source, line_number, "row"),
                       "more than " + std::to_string(kMaxMeasuredRows) + " rows",
                       "at most " + std::to_string(kMaxMeasuredRows) +
                           " samples (100 s at 10 kHz; resample longer records first)");
    }
    if (fields.size() != header.size()) {
      throw InputError(At(source, line_number, "row"), std::to_string(fields.size()) + " fields",
                       std::to_string(header.size()) + " fields, one per header column");
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const int ch = column_channel[c];
      if (ch == -1) continue;
      const std::string where = At(source, line_number, header[c]);
      if (ch == -2) {
        if (fields[c].empty()) throw InputError(where, "an empty time", "a time in seconds");
        const double t = ParseNumber(fields[c], where);
        if (!out.t_s.empty() && !(t > out.t_s.back())) {
          std::ostringstream prev;
          prev << "a time after the previous sample (" << out.t_s.back() << " s)";
          throw InputError(where, fields[c], prev.str());
        }
        out.t_s.push_back(t);
      } else {
        const double v = fields[c].empty() ? kNaN : ParseNumber(fields[c], where);
        out.values[ch].push_back(v * kChannels[ch].to_si);
      }
    }
  }
  if (!have_header) throw InputError(source, "no header line", "a CSV header with t_s");
  if (out.t_s.size() < 2) {
    throw InputError(source, std::to_string(out.t_s.size()) + " samples", "at least two samples");
  }
  // A column that is present but holds no sample at all counts as absent.
  for (auto& v : out.values) {
    bool any = false;
    for (double x : v) any = any || !std::isnan(x);
    if (!any) v.clear();
  }
  return out;
}

MeasuredSeries ReadMeasuredCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "a file that cannot be opened", "a readable CSV file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseMeasuredCsv(text.str(), path);
}

}  // namespace sideswipe::core
