// Verifies the 2nd-order Butterworth low-pass and its zero-phase forward-backward application:
// coefficients equal to scipy.signal.butter(2, 40/500), unit DC gain, 0.5 amplitude (-6 dB) at
// the cut-off for filtfilt, a 5 Hz sine passed with < 1 % amplitude change and no phase shift,
// 200 Hz attenuated by more than 99 %, and steady-state initial conditions (a constant passes
// unchanged, with no start-up transient).
#include "core/butterworth_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace sideswipe::core {
namespace {

constexpr double kSampleHz = 1000.0;
constexpr double kCutoffHz = 40.0;

std::vector<double> Sine(double hz, double seconds, double phase_rad = 0.0) {
  std::vector<double> x(static_cast<std::size_t>(seconds * kSampleHz));
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::sin(2.0 * std::numbers::pi * hz * static_cast<double>(i) / kSampleHz + phase_rad);
  }
  return x;
}

/// Amplitude of the middle half of a signal (away from the ends' edge effects).
double MiddleAmplitude(const std::vector<double>& y) {
  double peak = 0.0;
  for (std::size_t i = y.size() / 4; i < 3 * y.size() / 4; ++i)
    peak = std::max(peak, std::abs(y[i]));
  return peak;
}

TEST(ButterworthFilterTest, CoefficientsMatchScipy) {
  // scipy.signal.butter(2, 0.08): b = [0.01335920, 0.02671840, 0.01335920],
  // a = [1, -1.64745998, 0.70089678] (printed to 8 digits).
  constexpr double kPrintedDigits = 5e-9;
  const BiquadCoefficients c = DesignButterworthLowPass(kCutoffHz, kSampleHz);
  EXPECT_NEAR(c.b[0], 0.01335920, kPrintedDigits);
  EXPECT_NEAR(c.b[1], 0.02671840, kPrintedDigits);
  EXPECT_NEAR(c.b[2], 0.01335920, kPrintedDigits);
  EXPECT_NEAR(c.a[1], -1.64745998, kPrintedDigits);
  EXPECT_NEAR(c.a[2], 0.70089678, kPrintedDigits);
}

TEST(ButterworthFilterTest, ConstantPassesUnchanged) {
  // DC gain is exactly 1 and the steady-state initial conditions leave no transient.
  constexpr double kRounding = 1e-12;
  const std::vector<double> x(500, 3.25);
  for (double y : LowPassZeroPhase(x, kCutoffHz, kSampleHz)) EXPECT_NEAR(y, 3.25, kRounding);
}

TEST(ButterworthFilterTest, HalfAmplitudeAtCutoff) {
  // |H|^2 = 1/2 at the prewarped cut-off; 1 % allows for the sampled peak missing the crest.
  constexpr double kSampledPeakTolerance = 0.01;
  const double amplitude =
      MiddleAmplitude(LowPassZeroPhase(Sine(kCutoffHz, 4.0), kCutoffHz, kSampleHz));
  EXPECT_NEAR(amplitude, 0.5, kSampledPeakTolerance);
}

TEST(ButterworthFilterTest, PassbandSineUnchangedAndInPhase) {
  // At 5 Hz |H|^4 = 1 - 6e-5: the amplitude changes far less than the 1 % required.
  constexpr double kAmplitudeTolerance = 0.01;
  // Zero phase: sample by sample the output equals the input within the amplitude change.
  constexpr double kSampleTolerance = 0.01;
  const std::vector<double> x = Sine(5.0, 2.0, 0.3);
  const std::vector<double> y = LowPassZeroPhase(x, kCutoffHz, kSampleHz);
  EXPECT_NEAR(MiddleAmplitude(y), 1.0, kAmplitudeTolerance);
  for (std::size_t i = x.size() / 4; i < 3 * x.size() / 4; ++i) {
    ASSERT_NEAR(y[i], x[i], kSampleTolerance) << "sample " << i;
  }
}

TEST(ButterworthFilterTest, StopbandAttenuated) {
  // 200 Hz: |H|^2 ~ 1.6e-3 after both passes; required attenuation > 99 %.
  EXPECT_LT(MiddleAmplitude(LowPassZeroPhase(Sine(200.0, 2.0), kCutoffHz, kSampleHz)), 0.01);
}

TEST(ButterworthFilterTest, ShortSignalsAndBadCutoff) {
  EXPECT_EQ(LowPassZeroPhase({1.0}, kCutoffHz, kSampleHz).size(), 1u);
  EXPECT_EQ(LowPassZeroPhase({1.0, 2.0, 3.0}, kCutoffHz, kSampleHz).size(), 3u);
  EXPECT_THROW(DesignButterworthLowPass(600.0, kSampleHz), std::invalid_argument);
  EXPECT_THROW(DesignButterworthLowPass(0.0, kSampleHz), std::invalid_argument);
}

TEST(ButterworthFilterTest, SignalsFilteredTogetherEqualEachFilteredAlone) {
  // Five signals run as a group of four lanes and one; each must equal its own single-lane
  // filtering exactly (the same operations in the same order), since the summary filters its
  // four accelerations together and the golden runs must not move.
  const BiquadCoefficients c = DesignButterworthLowPass(kCutoffHz, kSampleHz);
  std::vector<std::vector<double>> signals;
  for (int k = 0; k < 5; ++k) signals.push_back(Sine(3.0 + 40.0 * k, 0.5, 0.1 * k));
  const std::vector<std::vector<double>> together = FiltFiltEach(c, signals);
  ASSERT_EQ(together.size(), signals.size());
  for (std::size_t k = 0; k < signals.size(); ++k) {
    const std::vector<double> alone = FiltFiltEach(c, {signals[k]}).front();
    ASSERT_EQ(together[k].size(), alone.size());
    for (std::size_t i = 0; i < alone.size(); ++i) {
      ASSERT_EQ(together[k][i], alone[i]) << "signal " << k << ", sample " << i;
    }
  }
  EXPECT_THROW(FiltFiltEach(c, {{1.0, 2.0}, {1.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace sideswipe::core
