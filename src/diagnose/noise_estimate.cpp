// Offsets, noise and effective sample count: see noise_estimate.h.
#include "diagnose/noise_estimate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/butterworth_filter.h"

namespace sideswipe::diagnose {

std::array<ChannelNoise, core::kMeasuredChannelCount> EstimateNoise(
    const core::MeasuredSeries& series, const ChannelGrid* pre_model) {
  std::array<ChannelNoise, core::kMeasuredChannelCount> out{};
  for (int c = 0; c < core::kMeasuredChannelCount; ++c) {
    const std::vector<double>& v = series.values[c];
    if (v.empty()) continue;
    std::vector<double> pre;
    double max_abs = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) continue;
      if (series.t_s[i] < 0.0) {
        const double model =
            pre_model ? pre_model->At(static_cast<core::MeasuredChannel>(c), series.t_s[i]) : 0.0;
        pre.push_back(v[i] - model);
      }
      max_abs = std::max(max_abs, std::abs(v[i]));
    }
    ChannelNoise& n = out[c];
    n.pre_contact_samples = static_cast<int>(pre.size());
    if (static_cast<int>(pre.size()) >= kMinPreContactSamples) {
      double mean = 0.0;
      for (double x : pre) mean += x;
      mean /= static_cast<double>(pre.size());
      double var = 0.0;
      for (double x : pre) var += (x - mean) * (x - mean);
      var /= static_cast<double>(pre.size() - 1);
      n.offset = mean;
      n.sigma = std::sqrt(var);
      n.from_pre_contact = true;
    } else {
      n.sigma = kFallbackNoiseFraction * max_abs;
    }
    // A noise-free record still needs a finite weight.
    n.sigma = std::max(n.sigma, 1e-6 * max_abs + 1e-12);
  }
  return out;
}

double EffectiveSampleFraction(double cutoff_hz, double sample_hz) {
  if (!(cutoff_hz > 0.0) || cutoff_hz >= 0.5 * sample_hz) return 1.0;
  const int n = 4001;
  std::vector<double> impulse(n, 0.0);
  impulse[n / 2] = 1.0;
  const std::vector<double> h = core::LowPassZeroPhase(impulse, cutoff_hz, sample_hz);
  double sum = 0.0, sum_sq = 0.0;
  for (double x : h) {
    sum += x;
    sum_sq += x * x;
  }
  if (!(sum != 0.0)) return 1.0;
  return std::clamp(sum_sq / (sum * sum), 1.0 / n, 1.0);
}

double MedianSampleRate_hz(const core::MeasuredSeries& series) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < series.t_s.size(); ++i)
    dt.push_back(series.t_s[i] - series.t_s[i - 1]);
  if (dt.empty()) return 1000.0;
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  const double median = dt[dt.size() / 2];
  return median > 0.0 ? 1.0 / median : 1000.0;
}

}  // namespace sideswipe::diagnose
