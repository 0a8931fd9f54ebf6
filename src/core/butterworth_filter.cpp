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
#include <utility>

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

namespace {

/// One pass of the DF-II-T recurrence over `lanes` interleaved signals of `buffer` (sample i of
/// signal j at i * stride + first + j), in place, forward or backward, each signal's state
/// started at the steady state `zi` scaled by its first sample of the pass. The same operations
/// in the same order as FilterForward, so every value is FilterForward's.
template <std::size_t kLanes>
void PassLanes(const BiquadCoefficients& c, const std::array<double, 2>& zi, double* buffer,
               std::size_t samples, std::size_t stride, bool backward) {
  double z1[kLanes], z2[kLanes];
  const std::size_t start = backward ? samples - 1 : 0;
  for (std::size_t j = 0; j < kLanes; ++j) {
    z1[j] = zi[0] * buffer[start * stride + j];
    z2[j] = zi[1] * buffer[start * stride + j];
  }
  for (std::size_t n = 0; n < samples; ++n) {
    double* row = buffer + (backward ? samples - 1 - n : n) * stride;
    for (std::size_t j = 0; j < kLanes; ++j) {
      const double x = row[j];
      const double yi = c.b[0] * x + z1[j];
      z1[j] = c.b[1] * x - c.a[1] * yi + z2[j];
      z2[j] = c.b[2] * x - c.a[2] * yi;
      row[j] = yi;
    }
  }
}

void Pass(const BiquadCoefficients& c, const std::array<double, 2>& zi, double* buffer,
          std::size_t samples, std::size_t stride, std::size_t lanes, bool backward) {
  // Four lanes at a time keeps every state in a register.
  for (; lanes >= 4; lanes -= 4, buffer += 4)
    PassLanes<4>(c, zi, buffer, samples, stride, backward);
  switch (lanes) {
    case 3:
      return PassLanes<3>(c, zi, buffer, samples, stride, backward);
    case 2:
      return PassLanes<2>(c, zi, buffer, samples, stride, backward);
    case 1:
      return PassLanes<1>(c, zi, buffer, samples, stride, backward);
    default:
      return;
  }
}

}  // namespace

void FiltFiltInterleaved(const BiquadCoefficients& c, std::size_t lanes,
                         std::vector<double>& signals) {
  if (lanes == 0 || signals.size() % lanes != 0) {
    throw std::invalid_argument("FiltFiltInterleaved: size is not a multiple of the lane count");
  }
  const std::size_t n = signals.size() / lanes;
  if (n < 2) return;
  constexpr std::size_t kDefaultPad = 9;  // scipy: 3 * max(len(a), len(b)).
  const std::size_t pad = std::min(kDefaultPad, n - 1);
  const std::size_t m = n + 2 * pad;
  // Odd extension of each signal: 2*x[0] - x[pad..1], x, 2*x[n-1] - x[n-2..n-1-pad].
  std::vector<double> buffer(m * lanes);
  const double* x = signals.data();
  for (std::size_t j = 0; j < lanes; ++j) {
    for (std::size_t k = pad, i = 0; k >= 1; --k, ++i)
      buffer[i * lanes + j] = 2.0 * x[j] - x[k * lanes + j];
    for (std::size_t k = 1; k <= pad; ++k) {
      buffer[(pad + n - 1 + k) * lanes + j] =
          2.0 * x[(n - 1) * lanes + j] - x[(n - 1 - k) * lanes + j];
    }
  }
  std::copy(signals.begin(), signals.end(),
            buffer.begin() + static_cast<std::ptrdiff_t>(pad * lanes));
  const std::array<double, 2> zi = SteadyStateInitialState(c);
  Pass(c, zi, buffer.data(), m, lanes, lanes, /*backward=*/false);
  Pass(c, zi, buffer.data(), m, lanes, lanes, /*backward=*/true);
  const auto first = buffer.begin() + static_cast<std::ptrdiff_t>(pad * lanes);
  std::copy(first, first + static_cast<std::ptrdiff_t>(n * lanes), signals.begin());
}

std::vector<std::vector<double>> FiltFiltEach(const BiquadCoefficients& c,
                                              const std::vector<std::vector<double>>& signals) {
  if (signals.empty()) return {};
  const std::size_t n = signals.front().size();
  for (const std::vector<double>& x : signals) {
    if (x.size() != n) throw std::invalid_argument("FiltFiltEach: signals of different lengths");
  }
  if (n < 2) return signals;
  const std::size_t lanes = signals.size();
  std::vector<double> interleaved(n * lanes);
  for (std::size_t j = 0; j < lanes; ++j) {
    for (std::size_t k = 0; k < n; ++k) interleaved[k * lanes + j] = signals[j][k];
  }
  FiltFiltInterleaved(c, lanes, interleaved);
  std::vector<std::vector<double>> out(lanes, std::vector<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < lanes; ++j) out[j][k] = interleaved[k * lanes + j];
  }
  return out;
}

std::vector<double> FiltFilt(const BiquadCoefficients& c, const std::vector<double>& x) {
  return std::move(FiltFiltEach(c, {x}).front());
}

std::vector<double> LowPassZeroPhase(const std::vector<double>& x, double cutoff_hz,
                                     double sample_hz) {
  return FiltFilt(DesignButterworthLowPass(cutoff_hz, sample_hz), x);
}

}  // namespace sideswipe::core
