// Model channels on a grid: see model_channels.h.
#include "diagnose/model_channels.h"

#include <algorithm>
#include <cmath>

#include "core/butterworth_filter.h"
#include "diagnose/measured_case.h"
#include "models/model_run.h"

namespace sideswipe::diagnose {

double ChannelGrid::At(core::MeasuredChannel channel, double t_s) const {
  const std::vector<double>& v = values[static_cast<int>(channel)];
  if (v.empty()) return 0.0;
  const double x = (t_s - t0_s) / dt_s;
  if (x <= 0.0) return v.front();
  const auto last = static_cast<double>(v.size() - 1);
  if (x >= last) return v.back();
  const auto i = static_cast<std::size_t>(x);
  const double f = x - static_cast<double>(i);
  return v[i] + f * (v[i + 1] - v[i]);
}

ChannelGrid ModelChannels(const core::Scenario& scenario, const ModelChannelOptions& options,
                          core::Trajectory& scratch) {
  core::Scenario s = scenario;
  s.solver.end_time_s = options.end_s + 0.01;
  s.solver.separation_hold_s = std::max(s.solver.separation_hold_s, options.end_s + 0.01);
  bool forces = options.record_forces;
  for (int c = 0; c < core::kMeasuredChannelCount; ++c) {
    if (options.wanted[c] && IsContactChannel(static_cast<core::MeasuredChannel>(c))) forces = true;
  }
  models::Run(s, options.model, scratch, models::RunOptions{.record_forces = forces});
  return TrajectoryChannels(scratch, options, options.filter ? s.solver.filter_hz : 0.0);
}

ChannelGrid TrajectoryChannels(const core::Trajectory& trajectory,
                               const ModelChannelOptions& options, double filter_hz) {
  ChannelGrid grid;
  const double fs = trajectory.sample_hz;
  grid.dt_s = 1.0 / fs;
  const int n_pre = static_cast<int>(std::lround(options.pre_contact_s * fs));
  const int n_post = static_cast<int>(std::lround(options.end_s * fs)) + 1;
  grid.t0_s = -n_pre * grid.dt_s;
  const std::vector<core::Sample>& samples = trajectory.samples;
  for (int c = 0; c < core::kMeasuredChannelCount; ++c) {
    if (!options.wanted[c]) continue;
    const auto channel = static_cast<core::MeasuredChannel>(c);
    std::vector<double>& v = grid.values[c];
    v.resize(static_cast<std::size_t>(n_pre + n_post));
    const double pre = PreContactValue(samples.front(), channel);
    for (int i = 0; i < n_pre; ++i) v[i] = pre;
    for (int j = 0; j < n_post; ++j) {
      const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(j), samples.size() - 1);
      v[n_pre + j] = ChannelValue(samples[k], channel);
    }
    if (filter_hz > 0.0 && filter_hz < 0.5 * fs) v = core::LowPassZeroPhase(v, filter_hz, fs);
  }
  return grid;
}

}  // namespace sideswipe::diagnose
