// The effects the workflow may name (docs/measured-data.md "The effects"), with the names of their
// parameters as that page gives them, the bounds a fit searches (typical ranges, widened), and how
// each is switched on in a Scenario ([effects] keys, core::EffectsParams). The base parameter
// every fit adjusts with them is the contact stiffness k (k1 of progressive_stiffness).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario.h"

namespace sideswipe::diagnose {

/// One fitted parameter.
struct EffectParam {
  std::string name;        ///< docs/measured-data.md name, e.g. "c_N_s_per_m".
  double lo = 0.0;         ///< Lower bound [unit of the name].
  double hi = 1.0;         ///< Upper bound.
  bool log_scale = false;  ///< Searched in log space.
  /// Typical range documented in docs/measured-data.md [unit of the name]; none: only the bounds.
  std::optional<double> typical_lo, typical_hi;
};

/// Share of a parameter's unit range (linear or log, as it is searched) within which a fitted
/// value counts as at a bound: the local fits start with steps of 6 % of the range and stop on
/// steps of 1e-4, so a value this close was held by the bound, not by the data [-].
inline constexpr double kStandInBoundShare = 0.01;

struct EffectSpec {
  std::string name;                 ///< "rolling_resistance", ...
  std::vector<EffectParam> params;  ///< Its own parameters (not k).
};

/// The six effects, in the order of docs/measured-data.md (body_roll: docs/body-roll.md).
const std::vector<EffectSpec>& EffectLibrary();
/// The spec of `name`; throws InputError naming the known effects.
const EffectSpec& FindEffect(const std::string& name);

/// Switches `effect` on in `scenario` with `values` (one per EffectSpec::params).
void ApplyEffect(core::Scenario& scenario, const std::string& effect,
                 const std::vector<double>& values);
/// The same from name=value pairs (synth's --param k=v); `k1_N_per_m` sets the stiffness. Throws
/// InputError for an unknown or missing parameter.
void ApplyEffectParams(core::Scenario& scenario, const std::string& effect,
                       const std::vector<std::pair<std::string, double>>& params);
/// Why the fitted `values` (one per EffectSpec::params) make `effect` a stand-in for something
/// else rather than the effect itself: a parameter within kStandInBoundShare of a bound of its fit
/// range, or beyond its documented typical range (the label is the same for both), e.g.
/// "stand-in (parameter at bound): ku_over_k 20 at the upper bound 20" or "stand-in (parameter at
/// bound): zeta_r 0.86 beyond its typical range 0.2-0.4". "" when no parameter is.
std::string StandInReason(const std::string& effect, const std::vector<double>& values);

/// Sets the linear contact stiffness k [N/m].
void SetStiffness(core::Scenario& scenario, double k_N_per_m);

}  // namespace sideswipe::diagnose
