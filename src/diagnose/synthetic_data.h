// Measured-like data from the model with an effect switched on (issue 7, "Proof on hidden-effect
// data"): the model's channels on a 1 kHz grid from kSynthPreContact_s before first contact,
// plus white Gaussian noise, plus a constant offset per channel, then the scene's low-pass filter
// (the paper's 40 Hz, zero-phase), written in the docs/measured-data.md CSV format with '#'
// comments. Noise and offsets are drawn from a seeded std::mt19937_64, so a seed always gives the
// same file on one platform.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/measured_series.h"
#include "core/scenario.h"
#include "core/trajectory.h"
#include "models/model_kind.h"

namespace sideswipe::diagnose {

inline constexpr double kSynthPreContact_s = 0.2;  ///< Record start before first contact [s].
inline constexpr double kSynthEnd_s = 1.8;         ///< Record end after first contact [s].

/// Truth effects outside the diagnosis library (core::EffectsParams) and their one parameter:
/// braked_target (braked_target_mu), cornering_tires (cornering_coefficient_per_rad),
/// speed_friction (friction_speed_slope_s_per_m); and, made of generic terms, bullet_drag
/// (bullet_drag_N_s_per_m), braked_bullet (braked_bullet_mu), load_friction
/// (friction_load_slope_per_kN: mu_slide times 1 + slope * F_n in kN); and of truth features the
/// discovery never offers: quadratic_drag (bullet_drag_N_s2_per_m2: -c*u*|u| on the bullet),
/// loading_friction (friction_loading_share: mu_slide times 1 + share * sgn(overlap
/// rate)), rebound_push (rebound_push_share: the normal force times 1 + share while unloading).
const std::vector<std::pair<std::string, std::string>>& TruthEffects();

struct SynthOptions {
  /// Effect name: one of the library's five, a truth effect of TruthEffects(), or "none" / "".
  std::string effect;
  models::ModelKind model = models::ModelKind::kSpring;  ///< The model that makes the data.
  std::vector<std::pair<std::string, double>> params;    ///< docs/measured-data.md parameter names.
  std::uint64_t seed = 1;
  double noise_scale = 1.0;  ///< Multiplies the default white-noise levels [-].
  bool offset = true;        ///< Add a constant offset per channel.
  /// Channels written (default: accelerations, yaw rates and forward speeds of both vehicles).
  std::vector<core::MeasuredChannel> channels;
};

/// Default white-noise standard deviation before the filter [SI unit of the channel].
double DefaultNoise(core::MeasuredChannel channel);

/// The scenario with the effect of `options` switched on. Throws InputError for an unknown effect
/// or parameter.
core::Scenario SynthScenario(const core::Scenario& base, const SynthOptions& options);

/// The CSV text.
std::string MakeSyntheticCsv(const core::Scenario& base, const SynthOptions& options);

/// The same from a recorded trajectory of `scenario` (e.g. the Bullet scene); `options.effect`
/// and `options.params` only label the file.
std::string MeasuredCsvFromTrajectory(const core::Trajectory& trajectory,
                                      const core::Scenario& scenario, const SynthOptions& options,
                                      const std::string& source);

}  // namespace sideswipe::diagnose
