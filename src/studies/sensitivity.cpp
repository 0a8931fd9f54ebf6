// One-at-a-time sensitivity study (see sensitivity.h).
#include "studies/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "core/csv_table.h"
#include "core/errors.h"
#include "core/trajectory.h"
#include "core/units.h"
#include "studies/stiffness_tuning.h"
#include "studies/study_run.h"

namespace sideswipe::studies {
namespace {

using core::units::kG_mps2;
using core::units::kKph_mps;
using core::units::kLbfPerIn_N_per_m;

/// The paper's stiffness range of its sensitivity remark [lbf/in].
constexpr double kPaperKLow_lbf_per_in = 100.0;
constexpr double kPaperKHigh_lbf_per_in = 150.0;
/// Issue 3's ranges of the uncertain inputs.
constexpr double kMuHalfRange = 0.1;              ///< mu_slide and mu_tire +/- [-].
constexpr double kMassFraction = 0.05;            ///< Masses +/- [-].
constexpr double kYawInertiaFraction = 0.15;      ///< Yaw inertias +/- [-].
constexpr double kContactPointHalfRange_m = 0.1;  ///< Initial contact point +/- [m].
constexpr double kPatchLow_m = 0.10;              ///< Patch width range of the tests [m].
constexpr double kPatchHigh_m = 0.20;

std::string Text(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

SensitivityOutputs OutputsOf(const core::Summary& s) {
  return {s.target.peak_ax_mps2, s.target.delta_v_mps, s.contact.sliding_distance_m,
          s.contact.time_to_common_velocity_s};
}

/// One input: how to set it and whether each column applies.
struct InputSpec {
  std::string name;
  std::string range_text;
  std::string low_text, high_text;
  std::function<void(core::Scenario&)> set_low, set_high;
  bool direct = true;
  bool retune = true;
};

std::vector<InputSpec> Inputs(const core::Scenario& s) {
  std::vector<InputSpec> inputs;
  auto k = [](double lbf) {
    return [lbf](core::Scenario& x) { x.contact.law.stiffness_N_per_m = lbf * kLbfPerIn_N_per_m; };
  };
  inputs.push_back({"stiffness k [lbf/in]", "100 -> 150 (paper)", "100", "150",
                    k(kPaperKLow_lbf_per_in), k(kPaperKHigh_lbf_per_in), true, false});
  auto mu_slide = [](double v) { return [v](core::Scenario& x) { x.contact.mu_slide = v; }; };
  const double ms = s.contact.mu_slide;
  inputs.push_back({"mu_slide", Text("%.2f +/- 0.1", ms), Text("%.2f", ms - kMuHalfRange),
                    Text("%.2f", ms + kMuHalfRange), mu_slide(std::max(0.0, ms - kMuHalfRange)),
                    mu_slide(ms + kMuHalfRange)});
  auto mu_tire = [](double v) { return [v](core::Scenario& x) { x.tires.mu = v; }; };
  const double mt = s.tires.mu;
  inputs.push_back({"mu_tire", Text("%.2f +/- 0.1", mt), Text("%.2f", mt - kMuHalfRange),
                    Text("%.2f", mt + kMuHalfRange), mu_tire(std::max(0.0, mt - kMuHalfRange)),
                    mu_tire(mt + kMuHalfRange)});
  auto scaled = [](double core::VehicleParams::*field, bool bullet, double factor) {
    return [field, bullet, factor](core::Scenario& x) {
      core::VehicleParams& v = bullet ? x.bullet : x.target;
      v.*field *= factor;
    };
  };
  for (const bool bullet : {true, false}) {
    const core::VehicleParams& v = bullet ? s.bullet : s.target;
    const std::string who = bullet ? "bullet" : "target";
    inputs.push_back({who + " mass [kg]", Text("%.0f +/- 5 %%", v.mass_kg),
                      Text("%.0f", v.mass_kg * (1 - kMassFraction)),
                      Text("%.0f", v.mass_kg * (1 + kMassFraction)),
                      scaled(&core::VehicleParams::mass_kg, bullet, 1 - kMassFraction),
                      scaled(&core::VehicleParams::mass_kg, bullet, 1 + kMassFraction)});
  }
  for (const bool bullet : {true, false}) {
    const core::VehicleParams& v = bullet ? s.bullet : s.target;
    const std::string who = bullet ? "bullet" : "target";
    inputs.push_back(
        {who + " yaw inertia [kg m^2]", Text("%.0f +/- 15 %%", v.yaw_inertia_kgm2),
         Text("%.0f", v.yaw_inertia_kgm2 * (1 - kYawInertiaFraction)),
         Text("%.0f", v.yaw_inertia_kgm2 * (1 + kYawInertiaFraction)),
         scaled(&core::VehicleParams::yaw_inertia_kgm2, bullet, 1 - kYawInertiaFraction),
         scaled(&core::VehicleParams::yaw_inertia_kgm2, bullet, 1 + kYawInertiaFraction)});
  }
  auto contact = [](double x_m) {
    return [x_m](core::Scenario& x) { x.impact.contact_point_x_m = x_m; };
  };
  const double cx = s.impact.contact_point_x_m;
  inputs.push_back(
      {"initial contact point x [m]", Text("%+.2f +/- 0.1", cx),
       Text("%+.2f", cx - kContactPointHalfRange_m), Text("%+.2f", cx + kContactPointHalfRange_m),
       contact(cx - kContactPointHalfRange_m), contact(cx + kContactPointHalfRange_m)});
  auto patch = [](double w_m) {
    return [w_m](core::Scenario& x) { x.measured.patch_width_m = w_m; };
  };
  inputs.push_back({"patch width [m]", "0.10 - 0.20 (tests)", "0.10", "0.20", patch(kPatchLow_m),
                    patch(kPatchHigh_m), false, true});
  return inputs;
}

}  // namespace

double OutputValue(const SensitivityOutputs& o, int index) {
  switch (index) {
    case 0:
      return o.peak_target_ax_mps2;
    case 1:
      return o.target_delta_v_mps;
    case 2:
      return o.sliding_distance_m;
    default:
      return o.time_to_common_velocity_s;
  }
}

SensitivityStudy RunSensitivity(const core::Scenario& scenario) {
  core::Trajectory scratch;
  SensitivityStudy study;
  study.scene_id = scenario.id;
  const TuneResult tuned = TuneStiffness(scenario, TuneOptions{}, scratch);
  study.evaluations += tuned.iterations;
  study.tuned_k_N_per_m = tuned.k_N_per_m;
  const core::Scenario base = WithStiffness(scenario, tuned.k_N_per_m);
  study.baseline = OutputsOf(SimulateSummary(base, scratch));
  ++study.evaluations;

  for (const InputSpec& spec : Inputs(scenario)) {
    SensitivityInput input{spec.name, spec.range_text, {}, {}};
    for (const bool high : {false, true}) {
      SensitivityCase& c = high ? input.high : input.low;
      c.value_text = high ? spec.high_text : spec.low_text;
      core::Scenario moved = base;
      (high ? spec.set_high : spec.set_low)(moved);
      c.direct_k_N_per_m = moved.contact.law.stiffness_N_per_m;
      if (spec.direct) {
        c.direct = OutputsOf(SimulateSummary(moved, scratch));
        ++study.evaluations;
      }
      if (spec.retune) {
        try {
          const TuneResult retuned = TuneStiffness(moved, TuneOptions{}, scratch);
          study.evaluations += retuned.iterations + 1;
          c.retuned_k_N_per_m = retuned.k_N_per_m;
          c.retuned = OutputsOf(SimulateSummary(WithStiffness(moved, retuned.k_N_per_m), scratch));
        } catch (const core::ModelError& e) {
          c.note = e.what();
        }
      }
    }
    study.inputs.push_back(std::move(input));
  }
  return study;
}

std::optional<double> RelativeChange(const SensitivityStudy& study,
                                     const std::optional<SensitivityOutputs>& outputs, int index) {
  if (!outputs) return std::nullopt;
  const double base = OutputValue(study.baseline, index);
  if (std::abs(base) < 1e-12) return std::nullopt;
  return (OutputValue(*outputs, index) - base) / std::abs(base);
}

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
  return Text("%.3f", Display(OutputValue(*o, index), index)) +
         (change ? Text(" (%+.1f %%)", 100.0 * *change) : std::string());
}

}  // namespace

std::string SensitivityMarkdown(const SensitivityStudy& study) {
  std::string md =
      "Baseline " + study.scene_id +
      Text(" at its tuned k = %.1f lbf/in: ", study.tuned_k_N_per_m / kLbfPerIn_N_per_m);
  for (int i = 0; i < 4; ++i) {
    md += std::string(i ? ", " : "") + kSensitivityOutputNames[i] + " " +
          Text("%.3f ", Display(OutputValue(study.baseline, i), i)) + kDisplayUnits[i];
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
              (o ? Text("%.1f", k_N_per_m / kLbfPerIn_N_per_m) : std::string("-")) + " |";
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

}  // namespace sideswipe::studies
