// Second-order Butterworth low-pass filter, designed by the bilinear transform with frequency
// prewarping (so the -3 dB point of one pass falls exactly at the cut-off), and its zero-phase
// forward-backward application, as the paper's test data were filtered (1 kHz, 40 Hz; docs/model.md
// "Outputs"). FiltFilt follows scipy.signal.filtfilt: odd-extension padding of 3*(order+1) samples
// at both ends and steady-state initial conditions (lfilter_zi) scaled by the first sample of each
// pass. Forward-backward squares the magnitude response: gain 0.5 (-6 dB) at the cut-off.
#pragma once

#include <array>
#include <vector>

namespace sideswipe::core {

/// Coefficients of H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2).
struct BiquadCoefficients {
  std::array<double, 3> b{};  ///< Numerator b0, b1, b2 [-].
  std::array<double, 3> a{};  ///< Denominator a0 = 1, a1, a2 [-].
};

/// 2nd-order Butterworth low-pass for cut-off `cutoff_hz` at sampling rate `sample_hz`;
/// throws std::invalid_argument unless 0 < cutoff_hz < sample_hz / 2.
BiquadCoefficients DesignButterworthLowPass(double cutoff_hz, double sample_hz);

/// One causal pass (direct form II transposed) with initial state `z0` (zeros: start at rest).
std::vector<double> FilterForward(const BiquadCoefficients& c, const std::vector<double>& x,
                                  std::array<double, 2> z0 = {0.0, 0.0});

/// Steady-state filter state for a unit step input (scipy lfilter_zi).
std::array<double, 2> SteadyStateInitialState(const BiquadCoefficients& c);

/// Zero-phase forward-backward filtering of `x` (scipy filtfilt, padtype "odd"). Signals shorter
/// than the padding use a padding of size(x) - 1; fewer than 2 samples are returned unchanged.
std::vector<double> FiltFilt(const BiquadCoefficients& c, const std::vector<double>& x);

/// FiltFilt of several signals of one length at once; each result equals FiltFilt of that signal
/// bit for bit. The signals' recurrences run interleaved, so the processor overlaps them (one
/// biquad's recurrence is a chain of dependent multiply-adds; the summary filters four signals).
/// Throws std::invalid_argument when the lengths differ.
std::vector<std::vector<double>> FiltFiltEach(const BiquadCoefficients& c,
                                              const std::vector<std::vector<double>>& signals);

/// FiltFiltEach of `lanes` signals stored interleaved in `signals` (sample k of signal j at
/// k * lanes + j), filtered in place: every value equals FiltFilt of its signal bit for bit. The
/// summary builds its four accelerations this way and saves the copies of FiltFiltEach. Throws
/// std::invalid_argument when the size is not a multiple of `lanes`.
void FiltFiltInterleaved(const BiquadCoefficients& c, std::size_t lanes,
                         std::vector<double>& signals);

/// Convenience: zero-phase 2nd-order Butterworth low-pass of `x` sampled at `sample_hz` [Hz].
std::vector<double> LowPassZeroPhase(const std::vector<double>& x, double cutoff_hz,
                                     double sample_hz);

}  // namespace sideswipe::core
