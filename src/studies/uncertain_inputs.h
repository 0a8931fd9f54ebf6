// The uncertain inputs a study varies (sensitivity, reconstruct): the scene's [uncertainty]
// section (core/uncertainty_section.h: the defaults file it names, then its own keys), replaced
// in turn by the study's flags, kept for the inputs the model has (study_run.h CanVary). A range
// that came from the defaults file and that the model has no use for is left out; one that the
// scene or a flag asks for is refused with the model and the input named.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "models/model_kind.h"

namespace sideswipe::studies {

/// One input a study varies and its range.
struct StudyInput {
  std::string path;  ///< "section.base", e.g. "bullet.mass".
  core::UncertainRange range;
};

/// Ranges given by a study's flags, by input path; they replace the scene's.
using RangeOverrides = std::map<std::string, core::UncertainRange, std::less<>>;

/// The inputs `command` varies on `scenario` with `model`, in core::UncertainInputPaths order.
/// Throws InputError naming the scene file when it declares none, or naming the model and the
/// input when the scene or a flag asks for one the model does not have.
std::vector<StudyInput> StudyInputs(const core::Scenario& scenario, const RangeOverrides& overrides,
                                    models::ModelKind model, const std::string& command);

/// The scene's value of input `path` [SI].
double InputValue(const core::Scenario& scenario, const std::string& path);

/// Sets input `path` of `scenario` to `value` [SI].
void SetInput(core::Scenario& scenario, const std::string& path, double value);

/// How an input is shown: its name in tables, the display unit's size in SI and a printf format.
struct InputDisplay {
  const char* name;    ///< e.g. "stiffness k [lbf/in]".
  double unit_si;      ///< One display unit in SI, e.g. 175.1268 N/m per lbf/in.
  const char* format;  ///< e.g. "%.0f".
  /// `si` in the display unit, formatted.
  std::string Text(double si) const;
};
InputDisplay DisplayOf(const std::string& path);

/// The range as the reports show it around the scene's `value`: "100 - 150", "0.50 +/- 0.1",
/// "1587 +/- 5 %".
std::string RangeText(const StudyInput& input, double value);

}  // namespace sideswipe::studies
