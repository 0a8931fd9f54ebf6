// The measured scalars of a scene as a case for the workflow (docs/measured-data.md "The gap":
// when only scalars are given each counts as z = |model - measured| / uncertainty, with the
// uncertainties of the scene; for the paper's Table 3: 0.02 g on peak accelerations, 0.3 km/h on
// delta-V, 50 ms on durations, 2 cm on damage lengths). Table 4's peak bumper forces (M2, M4) have
// no stated uncertainty: kForceRelativeUncertainty of the measured value is assumed (an estimate).
// Model values: target peak a_x and a_y (filtered, docs/model.md), target delta-V and the time to first
// common velocity (Table 3 dt), damage length, peak frame forces (studies/paper_reproduction).
#pragma once

#include <string>
#include <vector>

#include "core/scenario.h"
#include "core/trajectory.h"
#include "models/model_kind.h"

namespace sideswipe::diagnose {

inline constexpr double kForceRelativeUncertainty = 0.10;  ///< Table 4 forces, assumed [-].

struct ScalarQuantity {
  std::string name;          ///< e.g. "peak_ay".
  std::string unit;          ///< Display unit, e.g. "g".
  double to_unit = 1.0;      ///< Display value = SI * to_unit.
  double measured = 0.0;     ///< [SI]
  double uncertainty = 0.0;  ///< [SI]
};

/// The measured scalars the scene holds.
std::vector<ScalarQuantity> MeasuredScalars(const core::Scenario& scenario);

/// The model's value of each quantity [SI], one run of `kind` into `scratch`.
std::vector<double> ModelScalars(const core::Scenario& scenario,
                                 const std::vector<ScalarQuantity>& quantities,
                                 core::Trajectory& scratch,
                                 models::ModelKind kind = models::ModelKind::kSpring);

}  // namespace sideswipe::diagnose
