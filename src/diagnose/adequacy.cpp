// The adequacy verdict: see adequacy.h.
#include "diagnose/adequacy.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "core/butterworth_filter.h"
#include "core/text_format.h"
#include "diagnose/measured_case.h"

namespace sideswipe::diagnose {
namespace {

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double x = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  const double f = x - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] + f * (v[i + 1] - v[i]) : v.back();
}

/// Standard normal quantile by bisection on erfc (only a few calls per run).
double NormalQuantile(double q) {
  double lo = -10.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// `v` with `digits` decimals.
std::string Fixed(double v, int digits) { return core::Format("%.*f", digits, v); }

}  // namespace

double ChiSquareQuantile(double nu, double q) {
  if (nu <= 0.0) return 0.0;
  const double z = NormalQuantile(q);
  const double a = 2.0 / (9.0 * nu);
  const double c = 1.0 - a + z * std::sqrt(a);
  return nu * c * c * c;
}

NullModel CalibrateNull(const SeriesData& data, double filter_hz, int draws) {
  NullModel out;
  out.draws = draws;
  const std::size_t nch = data.channels.size();
  out.channel_chi2_limit.assign(nch, 0.0);
  if (nch == 0 || draws <= 0) return out;
  const double fs = data.sample_hz;
  const bool filter = filter_hz > 0.0 && filter_hz < 0.5 * fs;
  std::mt19937_64 rng(20261215);
  std::normal_distribution<double> normal(0.0, 1.0);
  // The stationary standard deviation of the filtered noise (for channels without a pre-contact
  // estimate, whose sigma is then taken as known).
  double filtered_sd = 1.0;
  if (filter) {
    std::vector<double> probe(20000);
    for (double& x : probe) x = normal(rng);
    probe = core::LowPassZeroPhase(probe, filter_hz, fs);
    double sum_sq = 0.0;
    for (std::size_t i = 2000; i + 2000 < probe.size(); ++i) sum_sq += probe[i] * probe[i];
    filtered_sd = std::sqrt(sum_sq / static_cast<double>(probe.size() - 4000));
  }
  double n_eff = 0.0;
  for (const ChannelData& ch : data.channels) {
    n_eff += ch.weight * static_cast<double>(ch.t_s.size());
  }
  std::vector<double> stat(static_cast<std::size_t>(draws)), run(static_cast<std::size_t>(draws));
  std::vector<std::vector<double>> channel_stat(nch, std::vector<double>(draws));
  constexpr int kTail = 200;  // samples past the window, as the records run on past 1.5 s
  std::vector<double> x;
  for (int d = 0; d < draws; ++d) {
    double chi2 = 0.0, longest = 0.0;
    for (std::size_t c = 0; c < nch; ++c) {
      const ChannelData& ch = data.channels[c];
      const ChannelNoise& noise = data.noise[static_cast<int>(ch.channel)];
      const int n_pre = noise.from_pre_contact ? noise.pre_contact_samples : 0;
      const int n_post = static_cast<int>(ch.t_s.size());
      x.resize(static_cast<std::size_t>(n_pre + n_post + kTail));
      for (double& v : x) v = normal(rng);
      if (filter) x = core::LowPassZeroPhase(x, filter_hz, fs);
      double offset = 0.0, sigma = filtered_sd;
      if (n_pre >= 2) {
        double mean = 0.0;
        for (int i = 0; i < n_pre; ++i) mean += x[i];
        mean /= n_pre;
        double var = 0.0;
        for (int i = 0; i < n_pre; ++i) var += (x[i] - mean) * (x[i] - mean);
        offset = mean;
        sigma = std::sqrt(var / (n_pre - 1));
      }
      double sum = 0.0;
      int current = 0, best = 0;
      for (int i = 0; i < n_post; ++i) {
        const double r = (x[static_cast<std::size_t>(n_pre + i)] - offset) / sigma;
        sum += r * r;
        current = std::abs(r) > kWindowSigmas ? current + 1 : 0;
        best = std::max(best, current);
      }
      chi2 += ch.weight * sum;
      channel_stat[c][static_cast<std::size_t>(d)] = sum / n_post;
      longest = std::max(longest, best > 1 ? (best - 1) / fs : 0.0);
    }
    stat[static_cast<std::size_t>(d)] = chi2 / n_eff;
    run[static_cast<std::size_t>(d)] = longest;
  }
  double mean = 0.0;
  for (double s : stat) mean += s;
  out.chi2_mean = mean / draws;
  out.chi2_limit = Quantile(stat, kNullQuantile);
  out.run_limit_s = std::max(Quantile(run, kNullQuantile), kMinWindow_s);
  for (std::size_t c = 0; c < nch; ++c) {
    // Per channel: a limit at the same family-wise level over the channels (Bonferroni).
    out.channel_chi2_limit[c] =
        Quantile(channel_stat[c], 1.0 - (1.0 - kNullQuantile) / static_cast<double>(nch));
  }
  return out;
}

Adequacy JudgeSeries(const SeriesData& data, const ChannelGrid& model, int fitted_parameters,
                     const NullModel& null) {
  Adequacy a;
  const double n_eff = EffectiveCount(data);
  const double dof = std::max(n_eff - fitted_parameters, 1.0);
  a.chi2_per_sample = Chi2(data, model) / dof;
  a.chi2_limit = null.chi2_limit;
  a.chi2_null_mean = null.chi2_mean;
  a.run_limit_s = null.run_limit_s;
  for (const ResidualWindow& w : ResidualWindows(data, model)) {
    a.longest_run_s = std::max(a.longest_run_s, w.t1_s - w.t0_s);
    if (w.t1_s - w.t0_s > null.run_limit_s) a.windows.push_back(w);
  }
  auto flag = [&](core::MeasuredChannel c) {
    const std::string label = ChannelLabel(c);
    if (std::find(a.channels.begin(), a.channels.end(), label) == a.channels.end()) {
      a.channels.push_back(label);
    }
  };
  for (std::size_t c = 0; c < data.channels.size(); ++c) {
    const ChannelData& ch = data.channels[c];
    double sum = 0.0;
    for (std::size_t i = 0; i < ch.t_s.size(); ++i) {
      const double r = (model.At(ch.channel, ch.t_s[i]) - ch.value[i]) / ch.sigma;
      sum += r * r;
    }
    const double per_sample = sum / static_cast<double>(std::max<std::size_t>(ch.t_s.size(), 1));
    if (c < null.channel_chi2_limit.size() && per_sample > null.channel_chi2_limit[c]) {
      flag(ch.channel);
    }
  }
  for (const ResidualWindow& w : a.windows) flag(w.channel);
  const bool chi2_fails = a.chi2_per_sample > a.chi2_limit;
  const bool run_fails = !a.windows.empty();
  a.explained = !chi2_fails && !run_fails;
  a.verdict = a.explained ? "explained" : "unexplained";
  std::ostringstream why;
  why << "chi2 per sample " << Fixed(a.chi2_per_sample, 3) << (chi2_fails ? " above" : " within")
      << " the noise limit " << Fixed(a.chi2_limit, 3) << "; longest run above "
      << Fixed(kWindowSigmas, 0) << " sigma " << Fixed(1000.0 * a.longest_run_s, 0) << " ms"
      << (run_fails ? " above" : " within") << " the noise limit "
      << Fixed(1000.0 * a.run_limit_s, 0) << " ms";
  a.reason = why.str();
  return a;
}

Adequacy JudgeScalars(const std::vector<double>& z, int fitted_parameters) {
  Adequacy a;
  double chi2 = 0.0;
  for (double v : z) chi2 += v * v;
  const double dof = std::max(static_cast<double>(z.size()) - fitted_parameters, 1.0);
  a.chi2_per_sample = chi2 / dof;
  a.chi2_limit = ChiSquareQuantile(dof, kScalarQuantile) / dof;
  a.chi2_null_mean = 1.0;
  a.explained = a.chi2_per_sample <= a.chi2_limit;
  a.verdict = a.explained ? "explained" : "unexplained";
  a.reason = "chi2 per degree of freedom " + Fixed(a.chi2_per_sample, 3) +
             (a.explained ? " within" : " above") + " the limit " + Fixed(a.chi2_limit, 3) + " (" +
             Fixed(dof, 0) + " degrees of freedom)";
  return a;
}

}  // namespace sideswipe::diagnose
