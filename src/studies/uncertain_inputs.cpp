// Uncertain inputs of the studies (see uncertain_inputs.h).
#include "studies/uncertain_inputs.h"

#include <stdexcept>

#include "core/errors.h"
#include "core/text_format.h"
#include "core/uncertainty_section.h"
#include "core/units.h"
#include "studies/study_run.h"

namespace sideswipe::studies {
namespace {

/// The field input `path` names.
double* Field(core::Scenario& s, const std::string& path) {
  if (path == "contact.stiffness") return &s.contact.law.stiffness_N_per_m;
  if (path == "impact.approach_angle") return &s.impact.approach_angle_rad;
  if (path == "contact.mu_slide") return &s.contact.mu_slide;
  if (path == "tires.mu") return &s.tires.mu;
  if (path == "bullet.mass") return &s.bullet.mass_kg;
  if (path == "target.mass") return &s.target.mass_kg;
  if (path == "bullet.yaw_inertia") return &s.bullet.yaw_inertia_kgm2;
  if (path == "target.yaw_inertia") return &s.target.yaw_inertia_kgm2;
  if (path == "impact.contact_point_x") return &s.impact.contact_point_x_m;
  if (path == "impact.target_speed") return &s.impact.target_speed_mps;
  if (path == "measured.patch_width") {
    if (!s.measured.patch_width_m) s.measured.patch_width_m = 0.0;
    return &*s.measured.patch_width_m;
  }
  throw std::invalid_argument("studies: no uncertain input " + path);
}

}  // namespace

std::vector<StudyInput> StudyInputs(const core::Scenario& scenario, const RangeOverrides& overrides,
                                    models::ModelKind model, const std::string& command) {
  std::vector<StudyInput> inputs;
  for (std::string_view path_view : core::UncertainInputPaths()) {
    const std::string path(path_view);
    const core::UncertainRange* range = nullptr;
    if (auto it = overrides.find(path); it != overrides.end()) {
      range = &it->second;
    } else if (auto own = scenario.uncertainty.inputs.find(path);
               own != scenario.uncertainty.inputs.end()) {
      range = &own->second;
    }
    if (range == nullptr) continue;
    if (!CanVary(model, path)) {
      if (range->from_defaults) continue;
      try {
        RequireCanVary(model, path, command);
      } catch (const core::InputError&) {
        throw core::InputError(range->origin + ": uncertainty " + range->written,
                               "with --model " + models::ModelName(model),
                               "an input the " + models::ModelName(model) + " model has (`" +
                                   command + "` cannot vary " + path +
                                   " there); drop it or use --model spring or scene3d");
      }
    }
    inputs.push_back({path, *range});
  }
  if (inputs.empty()) {
    throw core::InputError(scenario.source_file + ": [uncertainty]", "no ranges",
                           "the ranges `" + command +
                               "` varies, e.g. defaults = \"../uncertainty/defaults.toml\" "
                               "(data/uncertainty/defaults.toml) or \"impact.approach_angle_deg\" "
                               "= [10.0, 20.0]");
  }
  return inputs;
}

double InputValue(const core::Scenario& scenario, const std::string& path) {
  if (path == "measured.patch_width") return scenario.measured.patch_width_m.value_or(0.0);
  // Field() only hands out the address; nothing is written through it here.
  return *Field(const_cast<core::Scenario&>(scenario), path);
}

void SetInput(core::Scenario& scenario, const std::string& path, double value) {
  *Field(scenario, path) = value;
}

std::string InputDisplay::Text(double si) const { return core::Format(format, si / unit_si); }

InputDisplay DisplayOf(const std::string& path) {
  using core::units::kDeg_rad;
  using core::units::kLbfPerIn_N_per_m;
  if (path == "contact.stiffness") return {"stiffness k [lbf/in]", kLbfPerIn_N_per_m, "%.0f"};
  if (path == "impact.approach_angle") return {"approach angle [deg]", kDeg_rad, "%.1f"};
  if (path == "contact.mu_slide") return {"mu_slide", 1.0, "%.2f"};
  if (path == "tires.mu") return {"mu_tire", 1.0, "%.2f"};
  if (path == "bullet.mass") return {"bullet mass [kg]", 1.0, "%.0f"};
  if (path == "target.mass") return {"target mass [kg]", 1.0, "%.0f"};
  if (path == "bullet.yaw_inertia") return {"bullet yaw inertia [kg m^2]", 1.0, "%.0f"};
  if (path == "target.yaw_inertia") return {"target yaw inertia [kg m^2]", 1.0, "%.0f"};
  if (path == "impact.contact_point_x") return {"initial contact point x [m]", 1.0, "%+.2f"};
  if (path == "impact.target_speed") {
    return {"struck car speed [km/h]", core::units::kKph_mps, "%.1f"};
  }
  if (path == "measured.patch_width") return {"patch width [m]", 1.0, "%.2f"};
  throw std::invalid_argument("studies: no uncertain input " + path);
}

std::string RangeText(const StudyInput& input, double value) {
  const InputDisplay d = DisplayOf(input.path);
  const core::UncertainRange& r = input.range;
  switch (r.form) {
    case core::UncertainRange::Form::kInterval:
      return d.Text(r.lo) + " - " + d.Text(r.hi);
    case core::UncertainRange::Form::kPlusMinus:
      return d.Text(value) + core::Format(" +/- %g", r.hi / d.unit_si);
    case core::UncertainRange::Form::kFraction:
      return d.Text(value) + core::Format(" +/- %g %%", 100.0 * (r.hi - 1.0));
  }
  return "";
}

}  // namespace sideswipe::studies
