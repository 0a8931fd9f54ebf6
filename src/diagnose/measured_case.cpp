// Measured case loading and model channel values: see measured_case.h.
#include "diagnose/measured_case.h"

#include <cmath>

#include "core/scenario_loader.h"

namespace sideswipe::diagnose {

using core::MeasuredChannel;

MeasuredCase LoadMeasuredCase(const std::string& scene_path, const std::string& csv_path,
                              const std::vector<std::string>& sets) {
  MeasuredCase c;
  c.scenario = core::LoadScenario(scene_path, sets);
  if (!csv_path.empty()) c.series = core::ReadMeasuredCsv(csv_path);
  return c;
}

double ChannelValue(const core::Sample& s, MeasuredChannel channel) {
  switch (channel) {
    case MeasuredChannel::kTargetAx:
      return s.target.ax_mps2;
    case MeasuredChannel::kTargetAy:
      return s.target.ay_mps2;
    case MeasuredChannel::kBulletAx:
      return s.bullet.ax_mps2;
    case MeasuredChannel::kBulletAy:
      return s.bullet.ay_mps2;
    case MeasuredChannel::kTargetYawRate:
      return s.target.r_radps;
    case MeasuredChannel::kBulletYawRate:
      return s.bullet.r_radps;
    case MeasuredChannel::kTargetVx:
      return s.target.u_mps;
    case MeasuredChannel::kBulletVx:
      return s.bullet.u_mps;
    case MeasuredChannel::kContactFn:
      return s.contact.normal_force_N;
    case MeasuredChannel::kContactFt:
      return s.contact.tangent_force_N;
    case MeasuredChannel::kContactS:
      return s.contact.position_m;
    case MeasuredChannel::kChannelCount:
      break;
  }
  return 0.0;
}

double PreContactValue(const core::Sample& first, MeasuredChannel channel) {
  switch (channel) {
    case MeasuredChannel::kTargetVx:
    case MeasuredChannel::kBulletVx:
    case MeasuredChannel::kContactS:
      return ChannelValue(first, channel);
    default:
      return 0.0;
  }
}

std::vector<MeasuredChannel> PresentChannels(const core::MeasuredSeries& series) {
  std::vector<MeasuredChannel> out;
  for (int c = 0; c < core::kMeasuredChannelCount; ++c) {
    const auto channel = static_cast<MeasuredChannel>(c);
    if (!series.Has(channel)) continue;
    for (double v : series.Of(channel)) {
      if (std::isfinite(v)) {
        out.push_back(channel);
        break;
      }
    }
  }
  return out;
}

bool IsContactChannel(MeasuredChannel channel) {
  return channel == MeasuredChannel::kContactFn || channel == MeasuredChannel::kContactFt ||
         channel == MeasuredChannel::kContactS;
}

std::string ChannelLabel(MeasuredChannel channel) { return core::ChannelColumn(channel); }

}  // namespace sideswipe::diagnose
