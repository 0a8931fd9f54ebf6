// Synthetic measured data: see synthetic_data.h.
#include "diagnose/synthetic_data.h"

#include <cmath>
#include <random>
#include <sstream>

#include "core/butterworth_filter.h"
#include "core/csv_table.h"
#include "core/errors.h"
#include "core/generic_terms.h"
#include "core/units.h"
#include "diagnose/effect_library.h"
#include "diagnose/model_channels.h"

namespace sideswipe::diagnose {

using core::MeasuredChannel;

double DefaultNoise(MeasuredChannel channel) {
  constexpr double kG = 9.80665;
  switch (channel) {
    case MeasuredChannel::kTargetAx:
    case MeasuredChannel::kTargetAy:
    case MeasuredChannel::kBulletAx:
    case MeasuredChannel::kBulletAy:
      return 0.02 * kG;  // 0.02 g
    case MeasuredChannel::kTargetYawRate:
    case MeasuredChannel::kBulletYawRate:
      return 0.5 * M_PI / 180.0;  // 0.5 deg/s
    case MeasuredChannel::kTargetVx:
    case MeasuredChannel::kBulletVx:
      return 0.05 / 3.6;  // 0.05 km/h
    case MeasuredChannel::kContactFn:
    case MeasuredChannel::kContactFt:
      return 50.0;  // N
    default:
      return 0.005;  // m
  }
}

const std::vector<std::pair<std::string, std::string>>& TruthEffects() {
  static const std::vector<std::pair<std::string, std::string>> kTruths = {
      {"braked_target", "braked_target_mu"},
      {"cornering_tires", "cornering_coefficient_per_rad"},
      {"speed_friction", "friction_speed_slope_s_per_m"},
      // Truths made of generic terms (core/generic_terms.h), added after the discovery was
      // written, to check it on kinds it was not tuned on (docs/diagnosis.md "Known limits").
      {"bullet_drag", "bullet_drag_N_s_per_m"},
      {"braked_bullet", "braked_bullet_mu"},
      {"load_friction", "friction_load_slope_per_kN"},
      // Truths of kinds the term library holds no feature for (truth features, core/
      // generic_terms.cpp), added after the discovery's last change.
      {"quadratic_drag", "bullet_drag_N_s2_per_m2"},
      {"loading_friction", "friction_loading_share"},
      {"rebound_push", "rebound_push_share"},
  };
  return kTruths;
}

namespace {

/// The generic-term truths: a viscous drag -c*u on the bullet; a brake -mu_b*W*sgn(u) on the
/// bullet (the smoothed sign of the term library); an inter-vehicle friction coefficient times
/// (1 + slope * F_n); and, of truth features no place of the library takes: a drag on the bullet
/// that grows with the square of its speed (-c*u*|u|, a scrubbing part); a friction coefficient
/// times (1 + share * sgn(overlap rate)), higher while the bumper digs in than while it unloads; a
/// bumper that pushes back at rebound, the normal force times (1 + share) while the overlap
/// shrinks.
void AddTermTruth(core::Scenario& s, const std::string& name, double v) {
  using core::TermPlace;
  if (name == "bullet_drag") {
    s.effects.terms.push_back({TermPlace::kBulletX, core::FindTermFeature("u"), -v});
  } else if (name == "braked_bullet") {
    s.effects.terms.push_back({TermPlace::kBulletX, core::FindTermFeature("sgn_u"),
                               -v * s.bullet.mass_kg * core::units::kG_mps2});
  } else if (name == "load_friction") {
    s.effects.terms.push_back({TermPlace::kContactFriction, core::FindTermFeature("fn"), v / 1e3});
  } else if (name == "quadratic_drag") {
    s.effects.terms.push_back({TermPlace::kBulletX, core::FindTermFeature("truth_u_abs_u"), -v});
  } else if (name == "loading_friction") {
    s.effects.terms.push_back(
        {TermPlace::kContactFriction, core::FindTermFeature("truth_sgn_dd"), v});
  } else if (name == "rebound_push") {
    s.effects.terms.push_back(
        {TermPlace::kContactNormal, core::FindTermFeature("truth_fn_unloading"), v});
  }
}

}  // namespace

core::Scenario SynthScenario(const core::Scenario& base, const SynthOptions& options) {
  core::Scenario s = base;
  if (options.effect.empty() || options.effect == "none") return s;
  for (const auto& [name, param] : TruthEffects()) {
    if (options.effect != name) continue;
    if (options.params.size() != 1 || options.params[0].first != param) {
      throw core::InputError("--param for " + name,
                             options.params.empty() ? "nothing" : options.params[0].first,
                             "exactly one " + param + "=value");
    }
    const double v = options.params[0].second;
    core::EffectsParams& fx = s.effects;
    if (name == "braked_target") fx.braked_target_mu = v;
    if (name == "cornering_tires") fx.cornering_coefficient_per_rad = v;
    if (name == "speed_friction") fx.friction_speed_slope_s_per_m = v;
    AddTermTruth(s, name, v);
    return s;
  }
  ApplyEffectParams(s, options.effect, options.params);
  return s;
}

namespace {

std::vector<MeasuredChannel> Channels(const SynthOptions& options) {
  if (!options.channels.empty()) return options.channels;
  return {MeasuredChannel::kTargetAx,      MeasuredChannel::kTargetAy,
          MeasuredChannel::kBulletAx,      MeasuredChannel::kBulletAy,
          MeasuredChannel::kTargetYawRate, MeasuredChannel::kBulletYawRate,
          MeasuredChannel::kTargetVx,      MeasuredChannel::kBulletVx};
}

ModelChannelOptions GridOptions(const std::vector<MeasuredChannel>& channels,
                                models::ModelKind model = models::ModelKind::kSpring) {
  ModelChannelOptions grid_options;
  grid_options.model = model;
  grid_options.pre_contact_s = kSynthPreContact_s;
  grid_options.end_s = kSynthEnd_s;
  grid_options.filter = false;
  for (MeasuredChannel c : channels) grid_options.wanted[static_cast<int>(c)] = true;
  return grid_options;
}

/// Noise, offsets and the filter on `grid`, written as CSV.
std::string NoisyCsv(ChannelGrid grid, const std::vector<MeasuredChannel>& channels,
                     const core::Scenario& s, const SynthOptions& options,
                     const std::string& source) {
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.5, 1.0);
  const double fs = 1.0 / grid.dt_s;
  std::vector<double> offsets;
  for (MeasuredChannel c : channels) {
    std::vector<double>& v = grid.values[static_cast<int>(c)];
    const double sigma = options.noise_scale * DefaultNoise(c);
    const double offset =
        options.offset ? (uniform(rng) * (normal(rng) >= 0.0 ? 1.0 : -1.0)) * 0.5 * DefaultNoise(c)
                       : 0.0;
    offsets.push_back(offset);
    for (double& x : v) x += offset + sigma * normal(rng);
    if (s.solver.filter_hz > 0.0 && s.solver.filter_hz < 0.5 * fs) {
      v = core::LowPassZeroPhase(v, s.solver.filter_hz, fs);
    }
  }
  std::ostringstream out;
  out << "# sideswipe synth: " << source << ", scene " << s.id << ", effect "
      << (options.effect.empty() ? "none" : options.effect);
  for (const auto& [name, value] : options.params) out << ", " << name << " = " << value;
  out << "\n# seed " << options.seed << ", white noise x" << options.noise_scale
      << (options.offset ? ", constant offsets" : ", no offsets") << ", zero-phase low-pass "
      << s.solver.filter_hz << " Hz, sampled " << fs << " Hz, t = 0 at first contact\n";
  // One column per channel, in the channel's docs/measured-data.md unit, 8 significant digits.
  std::vector<core::CsvColumn<std::size_t>> columns = {
      {"t_s", [&grid](std::size_t i) {
         return core::CsvNumber(grid.t0_s + static_cast<double>(i) * grid.dt_s, "%.8g");
       }}};
  for (MeasuredChannel c : channels) {
    columns.push_back({core::ChannelColumn(c), [&grid, c](std::size_t i) {
                         return core::CsvNumber(
                             grid.values[static_cast<int>(c)][i] / core::ChannelToSi(c), "%.8g");
                       }});
  }
  std::vector<std::size_t> rows(grid.values[static_cast<int>(channels.front())].size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  out << core::CsvTable<std::size_t>(std::move(columns)).Text(rows);
  return out.str();
}

}  // namespace

std::string MakeSyntheticCsv(const core::Scenario& base, const SynthOptions& options) {
  const core::Scenario s = SynthScenario(base, options);
  const std::vector<MeasuredChannel> channels = Channels(options);
  core::Trajectory scratch;
  return NoisyCsv(ModelChannels(s, GridOptions(channels, options.model), scratch), channels, s,
                  options, models::ModelName(options.model) + " model");
}

std::string MeasuredCsvFromTrajectory(const core::Trajectory& trajectory,
                                      const core::Scenario& scenario, const SynthOptions& options,
                                      const std::string& source) {
  const std::vector<MeasuredChannel> channels = Channels(options);
  return NoisyCsv(TrajectoryChannels(trajectory, GridOptions(channels), 0.0), channels, scenario,
                  options, source);
}

}  // namespace sideswipe::diagnose
