// The effect library: see effect_library.h.
#include "diagnose/effect_library.h"

#include <cmath>

#include "core/errors.h"
#include "core/text_format.h"

namespace sideswipe::diagnose {

const std::vector<EffectSpec>& EffectLibrary() {
  static const std::vector<EffectSpec> kLibrary = {
      // Typical ranges as docs/measured-data.md "The effects" gives them: tires on a dry road
      // 0.005-0.03; a body on its wheels sideways 1-3 Hz, damping 0.1-0.5; a car's ride
      // 1.2-1.8 Hz, damping 0.2-0.4. The contact laws have no documented typical range.
      {"rolling_resistance", {{"c_rr", 0.001, 0.06, false, 0.005, 0.03}}},
      {"contact_damping", {{"c_N_s_per_m", 50.0, 15000.0, true, std::nullopt, std::nullopt}}},
      {"progressive_stiffness", {{"k2_N_per_m2", 1e3, 1e6, true, std::nullopt, std::nullopt}}},
      {"contact_hysteresis", {{"ku_over_k", 1.1, 20.0, true, std::nullopt, std::nullopt}}},
      {"sprung_mass_compliance",
       {{"fs_hz", 0.6, 8.0, true, 1.0, 3.0}, {"zeta_s", 0.05, 1.0, false, 0.1, 0.5}}},
      // Ride frequency and damping of both vehicles' [suspension] (docs/body-roll.md); below
      // about 0.6 Hz the roll stiffness no longer holds the paper's cars against gravity.
      {"body_roll", {{"fr_hz", 0.8, 4.0, true, 1.2, 1.8}, {"zeta_r", 0.05, 1.0, false, 0.2, 0.4}}},
  };
  return kLibrary;
}

const EffectSpec& FindEffect(const std::string& name) {
  for (const EffectSpec& e : EffectLibrary()) {
    if (e.name == name) return e;
  }
  throw core::InputError("effect", name,
                         "one of rolling_resistance, contact_damping, progressive_stiffness, "
                         "contact_hysteresis, sprung_mass_compliance, body_roll");
}

std::string StandInReason(const std::string& effect, const std::vector<double>& values) {
  const EffectSpec& spec = FindEffect(effect);
  std::string at_bound, atypical;
  for (std::size_t i = 0; i < spec.params.size() && i < values.size(); ++i) {
    const EffectParam& p = spec.params[i];
    const double v = values[i];
    const double x =
        p.log_scale ? std::log(v / p.lo) / std::log(p.hi / p.lo) : (v - p.lo) / (p.hi - p.lo);
    const std::string value = p.name + " " + core::Format("%.3g", v);
    if (x < kStandInBoundShare || x > 1.0 - kStandInBoundShare) {
      const bool low = x < 0.5;
      at_bound += (at_bound.empty() ? "" : ", ") + value + " at the " + (low ? "lower" : "upper") +
                  " bound " + core::Format("%.3g", low ? p.lo : p.hi);
    } else if ((p.typical_lo && v < *p.typical_lo) || (p.typical_hi && v > *p.typical_hi)) {
      atypical += (atypical.empty() ? "" : ", ") + value + " beyond its typical range " +
                  core::Format("%.3g-%.3g", *p.typical_lo, *p.typical_hi);
    }
  }
  // One label for both: the bound is the fit range's or the documented typical range's.
  std::string reason = at_bound;
  if (!atypical.empty()) reason += (reason.empty() ? "" : "; ") + atypical;
  return reason.empty() ? reason : "stand-in (parameter at bound): " + reason;
}

void SetStiffness(core::Scenario& scenario, double k_N_per_m) {
  scenario.contact.law.stiffness_N_per_m = k_N_per_m;
}

void ApplyEffect(core::Scenario& scenario, const std::string& effect,
                 const std::vector<double>& values) {
  const EffectSpec& spec = FindEffect(effect);
  if (values.size() != spec.params.size()) {
    throw core::InputError("effect " + effect, std::to_string(values.size()) + " values",
                           std::to_string(spec.params.size()) + " parameter values");
  }
  core::EffectsParams& fx = scenario.effects;
  if (effect == "rolling_resistance") {
    fx.rolling_resistance_c_rr = values[0];
  } else if (effect == "contact_damping") {
    fx.contact_damping_N_s_per_m = values[0];
  } else if (effect == "progressive_stiffness") {
    fx.progressive_k2_N_per_m2 = values[0];
  } else if (effect == "contact_hysteresis") {
    fx.hysteresis_ku_over_k = values[0];
  } else if (effect == "sprung_mass_compliance") {
    fx.sprung_frequency_hz = values[0];
    fx.sprung_damping_ratio = values[1];
  } else {
    fx.body_roll = true;
    for (core::RideTuning& ride : scenario.suspension.ride) ride = {values[0], values[1]};
  }
}

void ApplyEffectParams(core::Scenario& scenario, const std::string& effect,
                       const std::vector<std::pair<std::string, double>>& params) {
  const EffectSpec& spec = FindEffect(effect);
  std::vector<double> values;
  for (const EffectParam& p : spec.params) {
    bool found = false;
    for (const auto& [name, value] : params) {
      if (name == p.name) {
        values.push_back(value);
        found = true;
      }
    }
    if (!found) {
      std::string names;
      for (const EffectParam& q : spec.params) names += (names.empty() ? "" : ", ") + q.name;
      throw core::InputError(
          "--param for " + effect, "no " + p.name,
          "values for " + names +
              (effect == "progressive_stiffness" ? " (and optionally k1_N_per_m)" : ""));
    }
  }
  for (const auto& [name, value] : params) {
    bool known = name == "k1_N_per_m";
    for (const EffectParam& p : spec.params) known = known || p.name == name;
    if (!known) {
      throw core::InputError("--param " + name, name, "a parameter of " + effect);
    }
    if (name == "k1_N_per_m") SetStiffness(scenario, value);
  }
  ApplyEffect(scenario, effect, values);
}

}  // namespace sideswipe::diagnose
