// The model's measured channels on a uniform grid that starts before first contact, low-pass
// filtered as the data were (docs/measured-data.md: the paper's data were filtered to 40 Hz; the
// zero-phase 2nd-order Butterworth of core/butterworth_filter at the scene's solver.filter_hz):
//   grid: t_i = -pre + i/f_out, values before t = 0 from PreContactValue, after the run's end the
//   last sample held (the run goes on to the window end unless both vehicles come to rest).
// The same grid makes synthetic data (synthetic_data.h) and scores the model against data.
#pragma once

#include <array>
#include <vector>

#include "core/measured_series.h"
#include "core/scenario.h"
#include "core/trajectory.h"
#include "models/model_kind.h"

namespace sideswipe::diagnose {

struct ChannelGrid {
  double t0_s = 0.0;   ///< Time of the first grid point (negative: before contact) [s].
  double dt_s = 1e-3;  ///< Grid spacing [s].
  /// Per channel (MeasuredChannel index): values [SI]; empty when not asked for.
  std::array<std::vector<double>, core::kMeasuredChannelCount> values;

  /// Linear interpolation of `channel` at `t_s` (clamped to the grid).
  double At(core::MeasuredChannel channel, double t_s) const;
};

struct ModelChannelOptions {
  double pre_contact_s = 0.2;                              ///< Grid start before first contact [s].
  double end_s = 1.6;                                      ///< Grid end after first contact [s].
  bool filter = true;                                      ///< Apply the scene's low-pass filter.
  std::array<bool, core::kMeasuredChannelCount> wanted{};  ///< Channels to fill.
  models::ModelKind model = models::ModelKind::kSpring;    ///< The model that runs.
  bool record_forces = false;  ///< Record the contact forces even without contact channels.
};

/// Simulates `scenario` (options.model with its effects, models::Run) and fills the grid; `scratch`
/// holds the trajectory afterwards. Throws ModelError / InputError from the model.
ChannelGrid ModelChannels(const core::Scenario& scenario, const ModelChannelOptions& options,
                          core::Trajectory& scratch);

/// The grid of an already recorded trajectory (any model: planar, Bullet), filtered at
/// `filter_hz` (0: unfiltered).
ChannelGrid TrajectoryChannels(const core::Trajectory& trajectory,
                               const ModelChannelOptions& options, double filter_hz);

}  // namespace sideswipe::diagnose
