// Offsets and noise of the measured channels from the pre-contact samples (t < 0; spec/
// docs/measured-data.md: "samples before first contact show the offsets and the noise"): the offset is
// the mean of data less the model's pre-contact value (zero for accelerations, yaw rates and
// forces; the approach speed for forward speeds), the noise the standard deviation. Without
// pre-contact samples the offset is taken as zero and the noise as kFallbackNoiseFraction of the
// channel's largest |value| (stated in the report). The data are low-pass filtered (the paper's 40
// Hz), so neighbouring noise samples are correlated: for white noise through a filter with impulse
// response h, the sum of the autocorrelation coefficients is (sum h)^2 / sum h^2, and a record of n
// samples carries n_eff = n * sum h^2 / (sum h)^2 independent ones. EffectiveSampleFraction gives
// that ratio for the zero-phase 2nd-order Butterworth filter of core/butterworth_filter.
#pragma once

#include <array>

#include "core/measured_series.h"
#include "diagnose/model_channels.h"

namespace sideswipe::diagnose {

/// Noise share of max|data| assumed when a channel has no pre-contact samples [-].
inline constexpr double kFallbackNoiseFraction = 0.01;
/// Fewest pre-contact samples that give an estimate.
inline constexpr int kMinPreContactSamples = 20;

struct ChannelNoise {
  double offset = 0.0;            ///< Constant offset [SI unit of the channel].
  double sigma = 0.0;             ///< Noise standard deviation [SI unit].
  int pre_contact_samples = 0;    ///< Samples with t < 0 used.
  bool from_pre_contact = false;  ///< false: fallback (no offset, sigma from the signal size).
};

/// Per channel (indexed by MeasuredChannel); channels absent from `series` stay default.
/// `pre_model` (may be null: taken as zero) gives the model's values before contact.
std::array<ChannelNoise, core::kMeasuredChannelCount> EstimateNoise(
    const core::MeasuredSeries& series, const ChannelGrid* pre_model);

/// n_eff / n for white noise through the zero-phase Butterworth low-pass at `cutoff_hz`, sampled
/// at `sample_hz` (1 when the cut-off is at or above Nyquist).
double EffectiveSampleFraction(double cutoff_hz, double sample_hz);

/// Median sampling rate of the series [Hz].
double MedianSampleRate_hz(const core::MeasuredSeries& series);

}  // namespace sideswipe::diagnose
