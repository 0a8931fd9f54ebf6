// Drawing the uncertain inputs (see input_draws.h).
#include "studies/input_draws.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.h"

namespace sideswipe::studies {
namespace {

/// Pivot below which the correlation matrix counts as singular [-].
constexpr double kSingularPivot = 1e-12;

}  // namespace

void RequireSampleCount(long long samples) {
  if (samples < 1 || samples > kMaxStudySamples) {
    throw core::InputError("--samples", std::to_string(samples),
                           "1 to " + std::to_string(kMaxStudySamples) + " samples");
  }
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::mt19937_64 SampleStream(std::uint64_t seed, std::uint64_t index) {
  return std::mt19937_64(SplitMix64(SplitMix64(seed) ^ index));
}

double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double StandardNormal(std::mt19937_64& rng) {
  const double u1 = 1.0 - Uniform01(rng);  // (0, 1]: the log is finite
  const double u2 = Uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double NormalQuantile(double p) {
  if (!(p > 0.0)) return -INFINITY;
  if (!(p < 1.0)) return INFINITY;
  // Acklam's rational approximation (relative error 1.15e-9), then one Halley step.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double x;
  if (p < kLow) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - kLow) {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double e = NormalCdf(x) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

InputSampler::InputSampler(const std::vector<StudyInput>& inputs, const std::vector<double>& values,
                           const std::vector<core::UncertainCorrelation>& correlations,
                           const std::string& model_name)
    : inputs_(inputs), values_(values) {
  auto index = [this](const std::string& path) {
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      if (inputs_[i].path == path) return i;
    }
    return inputs_.size();
  };
  for (const core::UncertainCorrelation& c : correlations) {
    for (const std::string& path : {c.a, c.b}) {
      const std::size_t i = index(path);
      if (i == inputs_.size()) {
        throw core::InputError(c.written, "a correlation with " + path,
                               "inputs the " + model_name + " model varies (it does not vary " +
                                   path + "); drop the correlation or use another --model");
      }
      if (std::find(correlated_.begin(), correlated_.end(), i) == correlated_.end()) {
        correlated_.push_back(i);
      }
    }
  }
  std::sort(correlated_.begin(), correlated_.end());
  const std::size_t n = correlated_.size();
  if (n == 0) return;
  auto slot = [&](std::size_t input) {
    return static_cast<std::size_t>(std::find(correlated_.begin(), correlated_.end(), input) -
                                    correlated_.begin());
  };
  std::vector<double>& m = cholesky_;
  m.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) m[i * n + i] = 1.0;
  for (const core::UncertainCorrelation& c : correlations) {
    const std::size_t a = slot(index(c.a)), b = slot(index(c.b));
    m[a * n + b] = m[b * n + a] = c.rho;
  }
  for (std::size_t j = 0; j < n; ++j) {
    double pivot = m[j * n + j];
    for (std::size_t k = 0; k < j; ++k) pivot -= m[j * n + k] * m[j * n + k];
    if (!(pivot > kSingularPivot)) {
      throw core::InputError(correlations.front().written, "the correlations of the drawn inputs",
                             "a positive definite correlation matrix");
    }
    m[j * n + j] = std::sqrt(pivot);
    for (std::size_t i = j + 1; i < n; ++i) {
      double x = m[i * n + j];
      for (std::size_t k = 0; k < j; ++k) x -= m[i * n + k] * m[j * n + k];
      m[i * n + j] = x / m[j * n + j];
    }
    for (std::size_t i = 0; i < j; ++i) m[i * n + j] = 0.0;
  }
}

double InputSampler::Low(std::size_t i) const {
  const double lo = inputs_[i].range.Low(values_[i]);
  return inputs_[i].path == "impact.contact_point_x" ? lo : std::max(0.0, lo);
}

double InputSampler::High(std::size_t i) const {
  const double hi = inputs_[i].range.High(values_[i]);
  return inputs_[i].path == "impact.contact_point_x" ? hi : std::max(0.0, hi);
}

double InputSampler::Quantile(std::size_t i, double u) const {
  const core::UncertainRange& r = inputs_[i].range;
  double x;
  if (r.distribution == core::UncertainRange::Distribution::kNormal) {
    const double mean = std::isnan(r.mean) ? values_[i] : r.mean;
    const double lo = r.Low(values_[i]), hi = r.High(values_[i]);
    const double a = NormalCdf((lo - mean) / r.sd), b = NormalCdf((hi - mean) / r.sd);
    x = std::clamp(mean + r.sd * NormalQuantile(a + u * (b - a)), lo, hi);
  } else if (r.form == core::UncertainRange::Form::kFraction) {
    // The value times a uniform factor, as the reconstruction always drew it.
    x = values_[i] * (r.lo + (r.hi - r.lo) * u);
  } else {
    const double lo = r.Low(values_[i]), hi = r.High(values_[i]);
    x = lo + (hi - lo) * u;
  }
  // Every input but the contact point is a non-negative quantity (friction may reach 0).
  if (inputs_[i].path != "impact.contact_point_x") x = std::max(0.0, x);
  return x;
}

std::vector<double> InputSampler::Draw(std::mt19937_64& rng) const {
  std::vector<double> u(inputs_.size());
  if (correlated_.empty()) {
    for (double& ui : u) ui = Uniform01(rng);
  } else {
    // Independent uniforms first (in input order, as without correlations), then the copula's
    // normals for the correlated inputs replace theirs.
    for (double& ui : u) ui = Uniform01(rng);
    const std::size_t n = correlated_.size();
    std::vector<double> z(n);
    for (double& zi : z) zi = StandardNormal(rng);
    for (std::size_t i = 0; i < n; ++i) {
      double y = 0.0;
      for (std::size_t k = 0; k <= i; ++k) y += cholesky_[i * n + k] * z[k];
      u[correlated_[i]] = std::min(NormalCdf(y), std::nextafter(1.0, 0.0));
    }
  }
  std::vector<double> x(inputs_.size());
  for (std::size_t i = 0; i < inputs_.size(); ++i) x[i] = Quantile(i, u[i]);
  return x;
}

}  // namespace sideswipe::studies
