// Gap, chi2 and disagreement windows: see gap.h.
#include "diagnose/gap.h"

#include <algorithm>
#include <cmath>

namespace sideswipe::diagnose {
namespace {

bool InSubset(double t_s, Subset subset) {
  if (subset == Subset::kAll) return true;
  const auto block = static_cast<long>(std::floor(t_s / kHeldOutBlock_s));
  return (block % 2 == 0) == (subset == Subset::kFitBlocks);
}

}  // namespace

SeriesData PrepareSeries(const core::MeasuredSeries& series, double filter_hz,
                         const ChannelGrid* pre_model) {
  SeriesData d;
  d.noise = EstimateNoise(series, pre_model);
  d.sample_hz = MedianSampleRate_hz(series);
  d.effective_fraction = EffectiveSampleFraction(filter_hz, d.sample_hz);
  const double t_last = series.t_s.empty() ? 0.0 : series.t_s.back();
  d.window_end_s = std::min(kGapWindowEnd_s, t_last);
  d.grid.end_s = d.window_end_s + 0.05;
  double t_first = series.t_s.empty() ? 0.0 : series.t_s.front();
  d.grid.pre_contact_s = std::clamp(-t_first, 0.2, 1.0);
  for (int c = 0; c < core::kMeasuredChannelCount; ++c) {
    const std::vector<double>& v = series.values[c];
    if (v.empty()) continue;
    ChannelData ch;
    ch.channel = static_cast<core::MeasuredChannel>(c);
    ch.sigma = d.noise[c].sigma;
    ch.weight = d.effective_fraction;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double t = series.t_s[i];
      if (t < 0.0 || t > d.window_end_s || !std::isfinite(v[i])) continue;
      ch.t_s.push_back(t);
      ch.value.push_back(v[i] - d.noise[c].offset);
      ch.max_abs = std::max(ch.max_abs, std::abs(ch.value.back()));
    }
    if (ch.t_s.empty()) continue;
    d.grid.wanted[c] = true;
    d.channels.push_back(std::move(ch));
  }
  return d;
}

double Chi2(const SeriesData& data, const ChannelGrid& model, Subset subset) {
  double chi2 = 0.0;
  for (const ChannelData& ch : data.channels) {
    double sum = 0.0;
    for (std::size_t i = 0; i < ch.t_s.size(); ++i) {
      if (!InSubset(ch.t_s[i], subset)) continue;
      const double r = model.At(ch.channel, ch.t_s[i]) - ch.value[i];
      sum += r * r;
    }
    chi2 += ch.weight * sum / (ch.sigma * ch.sigma);
  }
  return chi2;
}

double EffectiveCount(const SeriesData& data, Subset subset) {
  double n = 0.0;
  for (const ChannelData& ch : data.channels) {
    int count = 0;
    for (double t : ch.t_s) count += InSubset(t, subset) ? 1 : 0;
    n += ch.weight * count;
  }
  return n;
}

std::vector<ChannelGap> ChannelGaps(const SeriesData& data, const ChannelGrid& model) {
  std::vector<ChannelGap> out;
  for (const ChannelData& ch : data.channels) {
    ChannelGap g;
    g.channel = ch.channel;
    double sum = 0.0;
    double best_d = -1.0, best_m = -1.0;
    for (std::size_t i = 0; i < ch.t_s.size(); ++i) {
      const double m = model.At(ch.channel, ch.t_s[i]);
      const double r = m - ch.value[i];
      sum += r * r;
      if (std::abs(ch.value[i]) > best_d) {
        best_d = std::abs(ch.value[i]);
        g.peak_data = ch.value[i];
        g.peak_time_data_s = ch.t_s[i];
      }
      if (std::abs(m) > best_m) {
        best_m = std::abs(m);
        g.peak_model = m;
        g.peak_time_model_s = ch.t_s[i];
      }
    }
    const double rms = std::sqrt(sum / static_cast<double>(ch.t_s.size()));
    g.nrmse = ch.max_abs > 0.0 ? rms / ch.max_abs : 0.0;
    g.peak_error = g.peak_model - g.peak_data;
    out.push_back(g);
  }
  return out;
}

double MeanGap(const std::vector<ChannelGap>& gaps) {
  if (gaps.empty()) return 0.0;
  double sum = 0.0;
  for (const ChannelGap& g : gaps) sum += g.nrmse;
  return sum / static_cast<double>(gaps.size());
}

std::vector<ResidualWindow> ResidualWindows(const SeriesData& data, const ChannelGrid& model) {
  std::vector<ResidualWindow> out;
  for (const ChannelData& ch : data.channels) {
    const double threshold = kWindowSigmas * ch.sigma;
    bool open = false;
    ResidualWindow w;
    auto close = [&](double t_end) {
      w.t1_s = t_end;
      if (w.t1_s - w.t0_s >= kMinWindow_s) out.push_back(w);
      open = false;
    };
    for (std::size_t i = 0; i < ch.t_s.size(); ++i) {
      const double r = model.At(ch.channel, ch.t_s[i]) - ch.value[i];
      if (std::abs(r) > threshold) {
        if (!open) {
          w = ResidualWindow{ch.channel, ch.t_s[i], ch.t_s[i], r, ch.sigma};
          open = true;
        }
        if (std::abs(r) > std::abs(w.peak_residual)) w.peak_residual = r;
        w.t1_s = ch.t_s[i];
      } else if (open) {
        close(w.t1_s);
      }
    }
    if (open) close(w.t1_s);
  }
  return out;
}

}  // namespace sideswipe::diagnose
