// A measured case of the discrepancy workflow (docs/measured-data.md "A measured case"): a scene
// file (vehicles, configuration, measured scalars) and, optionally, one time-series CSV read by
// core/measured_series. Also the model's value of each measured channel at one recorded sample,
// in the channel's SI unit, so that model and data are compared channel by channel.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/measured_series.h"
#include "core/scenario.h"
#include "core/trajectory.h"

namespace sideswipe::diagnose {

struct MeasuredCase {
  core::Scenario scenario;                     ///< The scene with its --set overrides.
  std::optional<core::MeasuredSeries> series;  ///< The time series, when a CSV was given.
};

/// Loads the scene (with `sets`) and, when `csv_path` is not empty, the CSV. Throws InputError.
MeasuredCase LoadMeasuredCase(const std::string& scene_path, const std::string& csv_path,
                              const std::vector<std::string>& sets);

/// The model's value of `channel` at `sample` [SI: m/s^2, rad/s, m/s, N, m].
double ChannelValue(const core::Sample& sample, core::MeasuredChannel channel);

/// The value before first contact (t < 0): accelerations, yaw rates and forces zero, speeds and
/// the contact position as at t = 0.
double PreContactValue(const core::Sample& first, core::MeasuredChannel channel);

/// Channels that hold at least one sample.
std::vector<core::MeasuredChannel> PresentChannels(const core::MeasuredSeries& series);

/// True for the contact-force and contact-position channels (they need recorded forces).
bool IsContactChannel(core::MeasuredChannel channel);

/// Short label with unit for reports, e.g. "target a_y [g]", and the factor from SI to it.
std::string ChannelLabel(core::MeasuredChannel channel);

}  // namespace sideswipe::diagnose
