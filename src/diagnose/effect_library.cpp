// The effect library: see effect_library.h.
#include "diagnose/effect_library.h"

#include "core/errors.h"

namespace sideswipe::diagnose {

const std::vector<EffectSpec>& EffectLibrary() {
  static const std::vector<EffectSpec> kLibrary = {
      {"rolling_resistance", {{"c_rr", 0.001, 0.06, false}}},
      {"contact_damping", {{"c_N_s_per_m", 50.0, 15000.0, true}}},
      {"progressive_stiffness", {{"k2_N_per_m2", 1e3, 1e6, true}}},
      {"contact_hysteresis", {{"ku_over_k", 1.1, 20.0, true}}},
      {"sprung_mass_compliance", {{"fs_hz", 0.6, 8.0, true}, {"zeta_s", 0.05, 1.0, false}}},
      // Ride frequency and damping of both vehicles' [suspension] (docs/body-roll.md); below
      // about 0.6 Hz the roll stiffness no longer holds the paper's cars against gravity.
      {"body_roll", {{"fr_hz", 0.8, 4.0, true}, {"zeta_r", 0.05, 1.0, false}}},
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
