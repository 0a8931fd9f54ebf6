// The sensitivity study's Markdown table and CSV: see sensitivity_tables.h.
#include "report/sensitivity_tables.h"

#include <cmath>
#include <optional>
#include <vector>

#include "core/csv_table.h"
#include "core/text_format.h"
#include "core/units.h"

namespace sideswipe::report {

using core::Format;
using core::units::kG_mps2;
using core::units::kKph_mps;
using core::units::kLbfPerIn_N_per_m;
using studies::kSensitivityOutputNames;
using studies::OutputValue;
using studies::RelativeChange;
using studies::SensitivityCase;
using studies::SensitivityInput;
using studies::SensitivityOutputs;
using studies::SensitivityStudy;

namespace {

/// Display of output `index` (in g, km/h, m, s).
double Display(double si, int index) {
  switch (index) {
    case 0:
      return si / kG_mps2;
    case 1:
      return si / kKph_mps;
    default:
      return si;
  }
}

constexpr const char* kDisplayUnits[4] = {"g", "km/h", "m", "s"};

std::string Cell(const SensitivityStudy& study, const std::optional<SensitivityOutputs>& o,
                 int index) {
  if (!o) return "-";
  const std::optional<double> change = RelativeChange(study, o, index);
  return Format("%.3f", Display(OutputValue(*o, index), index)) +
         (change ? Format(" (%+.1f %%)", 100.0 * *change) : std::string());
}

}  // namespace

std::string SensitivityMarkdown(const SensitivityStudy& study) {
  std::string md =
      "Baseline " + study.scene_id +
      Format(" at its tuned k = %.1f lbf/in: ", study.tuned_k_N_per_m / kLbfPerIn_N_per_m);
  for (int i = 0; i < 4; ++i) {
    md += std::string(i ? ", " : "") + kSensitivityOutputNames[i] + " " +
          Format("%.3f ", Display(OutputValue(study.baseline, i), i)) + kDisplayUnits[i];
  }
  md += ".\n\n| input | range | end | value | column | k lbf/in |";
  for (int i = 0; i < 4; ++i) {
    md += std::string(" ") + kSensitivityOutputNames[i] + " " + kDisplayUnits[i] + " |";
  }
  md += "\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SensitivityInput& input : study.inputs) {
    for (const bool high : {false, true}) {
      const SensitivityCase& c = high ? input.high : input.low;
      for (const bool retuned : {false, true}) {
        const std::optional<SensitivityOutputs>& o = retuned ? c.retuned : c.direct;
        if (!o && !(retuned && !c.note.empty())) continue;
        const double k_N_per_m = retuned ? c.retuned_k_N_per_m.value_or(0.0) : c.direct_k_N_per_m;
        md += "| " + input.name + " | " + input.range_text + " | " + (high ? "high" : "low") +
              " | " + c.value_text + " | " + (retuned ? "re-tuned" : "direct") + " | " +
              (o ? Format("%.1f", k_N_per_m / kLbfPerIn_N_per_m) : std::string("-")) + " |";
        for (int i = 0; i < 4; ++i) md += " " + Cell(study, o, i) + " |";
        if (!o) md += " (" + c.note + ")";
        md += "\n";
      }
    }
  }
  md += "\n";
  return md;
}

namespace {

/// One line of the sensitivity table: the baseline, or one column (direct or re-tuned) of one end
/// of one input.
struct SensitivityRow {
  std::string input;   ///< "baseline" or the quoted input name.
  std::string end;     ///< "", "low" or "high".
  std::string value;   ///< The input's value there ("" for the baseline).
  std::string column;  ///< "tuned", "direct" or "retuned".
  double k_N_per_m = 0.0;
  SensitivityOutputs outputs;
  double changes[4] = {0.0, 0.0, 0.0, 0.0};  ///< Relative change of each output [-].
};

}  // namespace

std::string SensitivityCsv(const SensitivityStudy& study) {
  std::vector<SensitivityRow> rows;
  rows.push_back({"baseline", "", "", "tuned", study.tuned_k_N_per_m, study.baseline, {}});
  for (const SensitivityInput& input : study.inputs) {
    for (const bool high : {false, true}) {
      const SensitivityCase& c = high ? input.high : input.low;
      for (const bool retuned : {false, true}) {
        const std::optional<SensitivityOutputs>& o = retuned ? c.retuned : c.direct;
        if (!o) continue;
        SensitivityRow row{core::CsvQuoted(input.name),
                           high ? "high" : "low",
                           c.value_text,
                           retuned ? "retuned" : "direct",
                           retuned ? c.retuned_k_N_per_m.value_or(0.0) : c.direct_k_N_per_m,
                           *o,
                           {}};
        for (int i = 0; i < 4; ++i) row.changes[i] = RelativeChange(study, o, i).value_or(0);
        rows.push_back(std::move(row));
      }
    }
  }
  using Row = SensitivityRow;
  std::vector<core::CsvColumn<Row>> columns = {
      {"input", [](const Row& r) { return r.input; }},
      {"end", [](const Row& r) { return r.end; }},
      {"value", [](const Row& r) { return r.value; }},
      {"column", [](const Row& r) { return r.column; }},
      {"k_lbf_per_in",
       [](const Row& r) { return core::CsvNumber(r.k_N_per_m / kLbfPerIn_N_per_m); }},
  };
  constexpr const char* kOutputColumns[4] = {"target_peak_ax_mps2", "target_delta_v_mps",
                                             "sliding_distance_m", "time_to_common_velocity_s"};
  constexpr const char* kChangeColumns[4] = {"change_peak_ax", "change_delta_v",
                                             "change_sliding_distance",
                                             "change_time_to_common_velocity"};
  for (int i = 0; i < 4; ++i) {
    columns.push_back({kOutputColumns[i],
                       [i](const Row& r) { return core::CsvNumber(OutputValue(r.outputs, i)); }});
  }
  for (int i = 0; i < 4; ++i) {
    columns.push_back(
        {kChangeColumns[i], [i](const Row& r) { return core::CsvNumber(r.changes[i]); }});
  }
  return core::CsvTable<Row>(std::move(columns)).Text(rows);
}

}  // namespace sideswipe::report
