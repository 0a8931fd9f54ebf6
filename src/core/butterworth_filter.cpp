// 2nd-order Butterworth low-pass and zero-phase filtering (see butterworth_filter.h).
// Design: analogue prototype H(s) = wc^2 / (s^2 + sqrt(2) wc s + wc^2) with prewarped
// wc = 2 fs tan(pi fc / fs), mapped by s = 2 fs (1 - z^-1) / (1 + z^-1). With K = tan(pi fc / fs)
// and n = 1 + sqrt(2) K + K^2: b = K^2 / n * (1, 2, 1), a = (1, 2 (K^2 - 1) / n,
// (1 - sqrt(2) K + K^2) / n). Same coefficients as scipy.signal.butter(2, fc / (fs / 2)).
#include "core/butterworth_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sideswipe::core {

BiquadCoefficients DesignButterworthLowPass(double cutoff_hz, double sample_hz) {
  if (!(cutoff_hz > 0.0) || !(sample_hz > 0.0) || !(cutoff_hz < 0.5 * sample_hz)) {
    throw std::invalid_argument("Butterworth low-pass: cut-off must be in (0, sample_hz/2)");
  }
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_hz);
  const double k2 = k * k;
  const double n = 1.0 + std::numbers::sqrt2 * k + k2;
  BiquadCoefficients c;
  c.b = {k2 / n, 2.0 * k2 / n, k2 / n};
  c.a = {1.0, 2.0 * (k2 - 1.0) / n, (1.0 - std::numbers::sqrt2 * k + k2) / n};
  return c;
}

std::vector<double> FilterForward(const BiquadCoefficients& c, const std::vector<double>& x,
                                  std::array<double, 2> z0) {
  std::vector<double> y(x.size());
  double z1 = z0[0];
  double z2 = z0[1];
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double yi = c.b[0] * x[i] + z1;
    z1 = c.b[1] * x[i] - c.a[1] * yi + z2;
    z2 = c.b[2] * x[i] - c.a[2] * yi;
    y[i] = yi;
  }
  return y;
}

std::array<double, 2> SteadyStateInitialState(const BiquadCoefficients& c) {
  // Constant input 1 gives constant output H(1) = sum(b) / sum(a); the DF-II-T states then follow.
  const double dc = (c.b[0] + c.b[1] + c.b[2]) / (c.a[0] + c.a[1] + c.a[2]);
  const double z2 = c.b[2] - c.a[2] * dc;
  const double z1 = c.b[1] - c.a[1] * dc + z2;
  return {z1, z2};
}

std::vector<double> FiltFilt(const BiquadCoefficients& c, const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < 2) return x;
  constexpr std::size_t kDefaultPad = 9;  // scipy: 3 * max(len(a), len(b)).
  const std::size_t pad = std::min(kDefaultPad, n - 1);
  // Odd extension: 2*x[0] - x[pad..1], x, 2*x[n-1] - x[n-2..n-1-pad].
  std::vector<double> ext;
  ext.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) ext.push_back(2.0 * x.front() - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) ext.push_back(2.0 * x.back() - x[n - 1 - i]);

  const std::array<double, 2> zi = SteadyStateInitialState(c);
  auto scaled = [&](double s) { return std::array<double, 2>{zi[0] * s, zi[1] * s}; };
  std::vector<double> forward = FilterForward(c, ext, scaled(ext.front()));
  std::reverse(forward.begin(), forward.end());
  std::vector<double> backward = FilterForward(c, forward, scaled(forward.front()));
  std::reverse(backward.begin(), backward.end());
  return std::vector<double>(backward.begin() + static_cast<std::ptrdiff_t>(pad),
                             backward.end() - static_cast<std::ptrdiff_t>(pad));
}

std::vector<double> LowPassZeroPhase(const std::vector<double>& x, double cutoff_hz,
                                     double sample_hz) {
  return FiltFilt(DesignButterworthLowPass(cutoff_hz, sample_hz), x);
}

}  // namespace sideswipe::core
