// One-at-a-time sensitivity study (see sensitivity.h).
#include "studies/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/csv_table.h"
#include "core/errors.h"
#include "core/text_format.h"
#include "core/trajectory.h"
#include "core/units.h"
#include "studies/stiffness_tuning.h"
#include "studies/study_run.h"
#include "studies/uncertain_inputs.h"

namespace sideswipe::studies {
namespace {

using core::Format;

using core::units::kG_mps2;
using core::units::kKph_mps;
using core::units::kLbfPerIn_N_per_m;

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

/// The inputs of the scene's [uncertainty] but the approach angle: the staged tests set it, and
/// the reconstruction draws it. The stiffness has no re-tuned column (it is what tuning sets); the
/// patch width acts only through re-tuning (it changes the sliding distance matched).
std::vector<InputSpec> Inputs(const core::Scenario& s, models::ModelKind model) {
  std::vector<InputSpec> inputs;
  for (const StudyInput& input : StudyInputs(s, {}, model, "sensitivity")) {
    if (input.path == "impact.approach_angle") continue;
    const InputDisplay display = DisplayOf(input.path);
    const double value = InputValue(s, input.path);
    const double low = input.range.form == core::UncertainRange::Form::kFraction
                           ? value * input.range.lo
                           : input.range.Low(value);
    const double high = input.range.form == core::UncertainRange::Form::kFraction
                            ? value * input.range.hi
                            : input.range.High(value);
    auto set = [path = input.path](double v) {
      return [path, v](core::Scenario& x) { SetInput(x, path, v); };
    };
    // Friction cannot go below 0; the text keeps the range's own end.
    const bool clamp = input.path != "impact.contact_point_x";
    InputSpec spec{display.name,
                   RangeText(input, value),
                   display.Text(low),
                   display.Text(high),
                   set(clamp ? std::max(0.0, low) : low),
                   set(clamp ? std::max(0.0, high) : high)};
    spec.direct = input.path != "measured.patch_width";
    spec.retune = input.path != "contact.stiffness";
    inputs.push_back(std::move(spec));
  }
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

SensitivityStudy RunSensitivity(const core::Scenario& scenario, models::ModelKind model) {
  RequireCanVary(model, "contact.stiffness", "sensitivity");  // it re-tunes k
  core::Trajectory scratch;
  SensitivityStudy study;
  study.scene_id = scenario.id;
  study.model = model;
  TuneOptions tune_options;
  tune_options.model = model;
  const std::vector<InputSpec> inputs = Inputs(scenario, model);
  const TuneResult tuned = TuneStiffness(scenario, tune_options, scratch);
  study.evaluations += tuned.iterations;
  study.tuned_k_N_per_m = tuned.k_N_per_m;
  const core::Scenario base = WithStiffness(scenario, tuned.k_N_per_m);
  study.baseline = OutputsOf(SimulateSummary(base, model, scratch));
  ++study.evaluations;

  for (const InputSpec& spec : inputs) {
    SensitivityInput input{spec.name, spec.range_text, {}, {}};
    for (const bool high : {false, true}) {
      SensitivityCase& c = high ? input.high : input.low;
      c.value_text = high ? spec.high_text : spec.low_text;
      core::Scenario moved = base;
      (high ? spec.set_high : spec.set_low)(moved);
      c.direct_k_N_per_m = moved.contact.law.stiffness_N_per_m;
      if (spec.direct) {
        c.direct = OutputsOf(SimulateSummary(moved, model, scratch));
        ++study.evaluations;
      }
      if (spec.retune) {
        try {
          const TuneResult retuned = TuneStiffness(moved, tune_options, scratch);
          study.evaluations += retuned.iterations + 1;
          c.retuned_k_N_per_m = retuned.k_N_per_m;
          c.retuned =
              OutputsOf(SimulateSummary(WithStiffness(moved, retuned.k_N_per_m), model, scratch));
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

}  // namespace sideswipe::studies
