// The one entry point (see model_run.h).
#include "models/model_run.h"

#include <array>
#include <cmath>
#include <string>

#include "analytic/approach.h"
#include "analytic/impulse_model.h"
#include "analytic/planar_model.h"
#include "core/errors.h"
#include "scenes/scene3d_model.h"

namespace sideswipe::models {
namespace {

/// One [effects] key that a scene switched on.
struct RequestedEffect {
  const char* key;   ///< Scene key under [effects], SI unit suffix.
  double value;      ///< Its value (SI).
  const char* what;  ///< What the effect is, for the refusal message.
  bool contact_law;  ///< Changes the normal force law (damping, progressive, hysteresis).
  bool sprung_mass;  ///< The lateral body-on-wheels compliance.
  /// Applied by the planar models only (generic terms and the truth effects of analytic/
  /// generic_force_terms.h; the 3-D scene has no hook for them).
  bool planar_only = false;
};

std::vector<RequestedEffect> RequestedEffects(const core::EffectsParams& e) {
  std::vector<RequestedEffect> on;
  if (e.RollingOn()) {
    on.push_back(
        {"rolling_resistance_c_rr", e.rolling_resistance_c_rr, "rolling resistance", false, false});
  }
  if (e.DampingOn()) {
    on.push_back(
        {"contact_damping_N_s_per_m", e.contact_damping_N_s_per_m, "contact damping", true, false});
  }
  if (e.ProgressiveOn()) {
    on.push_back({"progressive_stiffness_N_per_m2", e.progressive_k2_N_per_m2,
                  "progressive stiffness", true, false});
  }
  if (e.HysteresisOn()) {
    on.push_back({"ku_over_k", e.hysteresis_ku_over_k, "contact hysteresis", true, false});
  }
  if (e.SprungOn()) {
    on.push_back(
        {"sprung_frequency_hz", e.sprung_frequency_hz, "sprung-mass compliance", false, true});
  }
  if (e.BodyRollOn()) {  // 1 = true (analytic/body_roll.h)
    on.push_back({"body_roll", 1.0, "body roll", false, true});
  }
  for (const core::GenericTerm& t : e.terms) {
    const bool contact = core::PlaceBody(t.place) == "contact";
    static const std::array<std::string, core::kTermPlaceCount> kKeys = [] {
      std::array<std::string, core::kTermPlaceCount> keys;
      for (int p = 0; p < core::kTermPlaceCount; ++p) {
        keys[p] = core::PlaceKey(static_cast<core::TermPlace>(p));
      }
      return keys;
    }();
    const char* what = t.place == core::TermPlace::kContactFriction ? "a friction-law term"
                       : core::IsLawPlace(t.place)                  ? "a tire-law term"
                       : contact                                    ? "a generic contact force term"
                                                                    : "a generic body force term";
    on.push_back(
        {kKeys[static_cast<int>(t.place)].c_str(), t.coefficient, what, contact, false, true});
  }
  if (e.BrakedTargetOn()) {
    on.push_back({"braked_target_mu", e.braked_target_mu, "a braked target", false, false, true});
  }
  if (e.CorneringOn()) {
    on.push_back({"cornering_coefficient_per_rad", e.cornering_coefficient_per_rad,
                  "tires with cornering stiffness", false, false, true});
  }
  if (e.FrictionSpeedOn()) {
    on.push_back({"friction_speed_slope_s_per_m", e.friction_speed_slope_s_per_m,
                  "speed-dependent inter-vehicle friction", true, false, true});
  }
  return on;
}

/// Why `kind` cannot apply `effect`, or empty when it can. What each model applies:
///   spring   every effect (the planar dynamics and the spring contact's law);
///   smac     rolling resistance, sprung-mass compliance and body roll (the shared planar
///            dynamics); not the
///            contact-law effects: the crush contact has its own force and restitution law;
///   scene3d  the contact-law effects (the contact callback's law) and rolling resistance (the
///            wheels' force solve); not sprung-mass compliance or body roll, which approximate in
///            the plane what the 3-D bodies' suspensions already are.
/// Generic terms and the synth truths (analytic/generic_force_terms.h): spring all; smac the body
/// terms, the braked target and the cornering tires (they act on the shared planar wrenches), not
/// the contact terms or the speed-dependent friction; scene3d none.
std::string Refusal(ModelKind kind, const RequestedEffect& effect) {
  switch (kind) {
    case ModelKind::kSpring:
      return "";
    case ModelKind::kSmac:
      if (effect.contact_law) {
        return "the smac model's crush contact has its own force and restitution law, so it "
               "cannot apply " +
               std::string(effect.what) + "; run it with --model spring or --model scene3d";
      }
      return "";
    case ModelKind::kImpulse:
      return "the impulse model has no contact force law and its post-impact motion is the "
             "paper's free-rolling tires, so it applies no effect; run --model spring";
    case ModelKind::kScene3d:
      if (effect.planar_only) {
        return "the scene3d model has no hook for " + std::string(effect.what) +
               " (generic terms and the synth truths act in the planar models); run it with "
               "--model spring" +
               (effect.contact_law ? std::string("") : std::string(" or --model smac"));
      }
      if (effect.sprung_mass) {
        return "the scene3d model's bodies already ride on their suspensions, which is what " +
               std::string(effect.what) +
               " approximates in the plane; leave it off there (scene3d.mode = \"suspension\" "
               "rolls the 3-D bodies), or run --model spring or --model smac";
      }
      return "";
  }
  return "";
}

/// Refuses driver inputs (core/driver_inputs.h, docs/driver-inputs.md) where they cannot apply:
/// every model takes them, but not together with the effects that already give the car its own
/// longitudinal tire force or move its body on the wheels (rolling resistance, the braked-target
/// truth, sprung-mass compliance), whose forces the friction circles do not share.
void RequireDriverCanRun(const core::Scenario& scenario, ModelKind kind) {
  const char* kNames[2] = {"bullet", "target"};
  for (int v = 0; v < 2; ++v) {
    const core::DriverInputs& d = scenario.Driver(v);
    if (!d.Any()) continue;
    const core::EffectsParams& e = scenario.effects;
    const char* clash = e.RollingOn()        ? "effects.rolling_resistance_c_rr"
                        : e.SprungOn()       ? "effects.sprung_frequency_hz"
                        : e.BrakedTargetOn() ? "effects.braked_target_mu"
                                             : nullptr;
    if (clash != nullptr) {
      throw core::InputError(scenario.source_file + ": " + kNames[v] + ".driver",
                             std::string("driver inputs with ") + clash + " on",
                             "one of the two with --model " + ModelName(kind) +
                                 ": the axles' friction circles do not share that effect's "
                                 "longitudinal or body force");
    }
  }
}

/// The 3-D scene solves its wheels with its own lateral law and ends on the separation hold: the
/// brush tires, steering and a run to rest are refused there until it has them (docs/tires.md).
void RequireScene3dTires(const core::Scenario& scenario) {
  const char* why =
      " with --model scene3d: the 3-D scene's wheels have their own lateral law "
      "and no brush tires, steering, run to rest or approach yet (docs/tires.md); run --model "
      "spring or --model smac";
  if (scenario.tires.Brush()) {
    throw core::InputError(scenario.source_file + ": tires.model", "\"brush\"",
                           std::string("\"coulomb\"") + why);
  }
  for (int v = 0; v < 2; ++v) {
    if (!scenario.Driver(v).SteerOn()) continue;
    throw core::InputError(scenario.Driver(v).source + ".steer_deg", "steering",
                           std::string("no steering") + why);
  }
  if (scenario.solver.run_to_rest) {
    throw core::InputError(scenario.source_file + ": solver.run_to_rest", "true",
                           std::string("false") + why);
  }
  if (scenario.solver.start_before_contact_s > 0.0) {
    throw core::InputError(scenario.source_file + ": solver.start_before_contact_s",
                           std::to_string(scenario.solver.start_before_contact_s) + " s",
                           std::string("0 (no approach)") + why);
  }
}

}  // namespace

void RequireCanRun(const core::Scenario& scenario, ModelKind kind) {
  if (kind == ModelKind::kScene3d) {
    // The recorder samples every 1/output_hz on the fixed step: the step must divide it.
    const double step_s = scenario.scene3d.time_step_s;
    const double steps_per_sample = 1.0 / (scenario.solver.output_hz * step_s);
    if (!(steps_per_sample >= 1.0 - 1e-9) ||
        std::abs(steps_per_sample - std::round(steps_per_sample)) > 1e-6) {
      throw core::InputError(
          scenario.source_file + ": scene3d.time_step_s", std::to_string(step_s) + " s",
          "a fixed step that divides the output interval 1/solver.output_hz = " +
              std::to_string(1.0 / scenario.solver.output_hz) + " s for --model scene3d");
    }
  }
  if (kind == ModelKind::kScene3d) RequireScene3dTires(scenario);
  RequireDriverCanRun(scenario, kind);
  const core::EffectsParams& fx = scenario.effects;
  if (fx.BodyRollOn() && fx.SprungOn() && kind != ModelKind::kImpulse) {
    // Both stand for the body's give on its wheels, in the same states (analytic/body_roll.h).
    throw core::InputError(scenario.source_file + ": effects.sprung_frequency_hz",
                           std::to_string(fx.sprung_frequency_hz),
                           "0 (off) with effects.body_roll, the other model of the body's give on "
                           "its wheels (docs/body-roll.md)");
  }
  if (fx.BodyRollOn() && (scenario.bullet_driver.Any() || scenario.target_driver.Any())) {
    // The driven-vehicle solve (friction circles, load transfer) has no roll freedom yet.
    throw core::InputError(scenario.source_file + ": effects.body_roll", "true",
                           "false with driver inputs ([bullet.driver], [target.driver]): the two "
                           "are not combined yet (docs/body-roll.md)");
  }
  for (const RequestedEffect& effect : RequestedEffects(scenario.effects)) {
    const std::string why = Refusal(kind, effect);
    if (!why.empty()) {
      throw core::InputError(scenario.source_file + ": effects." + effect.key,
                             std::to_string(effect.value),
                             "0 (off) with --model " + ModelName(kind) + ": " + why);
    }
  }
}

void Run(const core::Scenario& scenario, ModelKind kind, core::Trajectory& out,
         const RunOptions& options) {
  RequireCanRun(scenario, kind);
  // The approach (analytic/approach.h): integrated only where it changes the state at first
  // contact or its samples are kept; the 3-D scene has refused it above.
  analytic::Approach approach;
  if (kind != ModelKind::kScene3d) {
    approach =
        analytic::ApproachToContact(scenario, options.recording == core::Recording::kSamples);
  }
  switch (kind) {
    case ModelKind::kSpring:
    case ModelKind::kSmac: {
      analytic::PlanarOptions planar;
      planar.record_forces = options.record_forces;
      planar.recording = options.recording;
      planar.contact_model = kind == ModelKind::kSmac ? analytic::ContactModel::kSmac
                                                      : analytic::ContactModel::kSpring;
      analytic::SimulatePlanarFromInto(scenario, approach.start, planar, out);
      break;
    }
    case ModelKind::kScene3d:
      scenes::SimulateScene3dInto(scenario, out);
      break;
    case ModelKind::kImpulse: {
      analytic::PlanarOptions planar;
      planar.record_forces = options.record_forces;
      // Its first sample is replaced by the pre-impact state after the run, so the summary needs
      // the stored samples whatever was asked.
      planar.recording = core::Recording::kSamples;
      analytic::SimulateImpulseFromInto(scenario, approach.start, planar, out);
      break;
    }
  }
  out.model = ModelName(kind);
  out.approach = std::move(approach.samples);
  out.events.insert(out.events.begin(), approach.events.begin(), approach.events.end());
}

core::Trajectory Run(const core::Scenario& scenario, ModelKind kind, const RunOptions& options) {
  core::Trajectory out;
  Run(scenario, kind, out, options);
  return out;
}

}  // namespace sideswipe::models
