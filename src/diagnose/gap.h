// The gap between model and data (docs/measured-data.md "The gap"): over first contact to 1.5 s
// (or the end of the data), per channel NRMSE = RMS(model - data) / max|data|, the case's gap the
// mean over its channels; data are taken less the offset that the pre-contact samples show.
// Per channel also the peak error and the timing of the peak, and the windows where the residual
// stands above the noise (|model - data| > kWindowSigmas * sigma for at least kMinWindow_s).
// The same prepared data give the weighted sum of squares of the Gaussian likelihood,
//   chi2 = sum_c (n_eff/n)_c * sum_i (model_i - data_i)^2 / sigma_c^2,
// over all samples, or over alternate blocks (fit on the even blocks, score on the odd ones: the
// held-out check of diagnosis.h).
#pragma once

#include <array>
#include <vector>

#include "core/measured_series.h"
#include "diagnose/model_channels.h"
#include "diagnose/noise_estimate.h"

namespace sideswipe::diagnose {

inline constexpr double kGapWindowEnd_s = 1.5;  ///< End of the gap window after first contact [s].
inline constexpr double kWindowSigmas = 3.0;    ///< Residual threshold in noise sigmas [-].
inline constexpr double kMinWindow_s = 0.01;    ///< Shortest reported disagreement window [s].

/// One channel of data within the gap window, offset removed.
struct ChannelData {
  core::MeasuredChannel channel{};
  std::vector<double> t_s;    ///< Sample times in [0, window end] [s].
  std::vector<double> value;  ///< Data less offset [SI].
  double sigma = 0.0;         ///< Noise [SI].
  double weight = 1.0;        ///< n_eff / n of the filtered noise [-].
  double max_abs = 0.0;       ///< max |value| [SI].
};

struct SeriesData {
  std::vector<ChannelData> channels;
  std::array<ChannelNoise, core::kMeasuredChannelCount> noise{};
  ModelChannelOptions grid;  ///< What the model must produce.
  double window_end_s = kGapWindowEnd_s;
  double sample_hz = 1000.0;        ///< Median data rate [Hz].
  double effective_fraction = 1.0;  ///< n_eff / n [-].
};

/// Prepares `series` for scoring with the scene's filter cut-off `filter_hz`; `pre_model` (may be
/// null) gives the model's pre-contact values for the offsets (noise_estimate.h).
SeriesData PrepareSeries(const core::MeasuredSeries& series, double filter_hz,
                         const ChannelGrid* pre_model);

/// Which samples a score counts: all, the fit blocks (even), the held-out blocks (odd).
enum class Subset { kAll, kFitBlocks, kHeldOutBlocks };
inline constexpr double kHeldOutBlock_s = 0.1;  ///< Block length of the held-out split [s].

/// Weighted chi2 (header comment) of `model` against `data` over `subset`.
double Chi2(const SeriesData& data, const ChannelGrid& model, Subset subset = Subset::kAll);
/// Effective number of samples in `subset` [-].
double EffectiveCount(const SeriesData& data, Subset subset = Subset::kAll);

struct ChannelGap {
  core::MeasuredChannel channel{};
  double nrmse = 0.0;              ///< RMS(model - data) / max|data| [-].
  double peak_data = 0.0;          ///< Signed data sample of largest magnitude [SI].
  double peak_model = 0.0;         ///< Signed model value of largest magnitude [SI].
  double peak_error = 0.0;         ///< peak_model - peak_data [SI].
  double peak_time_data_s = 0.0;   ///< [s]
  double peak_time_model_s = 0.0;  ///< [s]
};

std::vector<ChannelGap> ChannelGaps(const SeriesData& data, const ChannelGrid& model);
/// Mean NRMSE over the channels.
double MeanGap(const std::vector<ChannelGap>& gaps);

struct ResidualWindow {
  core::MeasuredChannel channel{};
  double t0_s = 0.0, t1_s = 0.0;
  double peak_residual = 0.0;  ///< Signed model - data of largest magnitude in the window [SI].
  double sigma = 0.0;          ///< Noise of the channel [SI].
};

std::vector<ResidualWindow> ResidualWindows(const SeriesData& data, const ChannelGrid& model);

}  // namespace sideswipe::diagnose
