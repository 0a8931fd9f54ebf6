// Verifies the parts of the discrepancy workflow (src/diagnose/) one at a time: noise and offset
// estimates, the effective sample count of filtered noise, the gap and its windows, the effect
// library, the bounded fit, and the synthetic data file.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/butterworth_filter.h"
#include "core/errors.h"
#include "core/scenario_loader.h"
#include "diagnose/effect_fit.h"
#include "diagnose/effect_library.h"
#include "diagnose/gap.h"
#include "diagnose/noise_estimate.h"
#include "diagnose/synthetic_data.h"

namespace sideswipe::diagnose {
namespace {

using core::MeasuredChannel;

core::Scenario LoadTest(const std::string& id) {
  return core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/" + id + ".toml");
}

/// A series with one channel: offset + white noise before t = 0, a half-sine pulse after.
core::MeasuredSeries PulseSeries(double offset, double sigma, unsigned seed) {
  core::MeasuredSeries s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  std::vector<double>& v = s.values[static_cast<int>(MeasuredChannel::kTargetAx)];
  for (int i = -500; i <= 1500; ++i) {
    const double t = i * 1e-3;
    s.t_s.push_back(t);
    const double pulse = t > 0.0 && t < 0.5 ? 2.0 * std::sin(M_PI * t / 0.5) : 0.0;
    v.push_back(offset + pulse + n(rng));
  }
  return s;
}

TEST(NoiseEstimate, OffsetAndSigmaFromPreContactSamples) {
  const core::MeasuredSeries s = PulseSeries(0.3, 0.05, 7);
  const auto noise = EstimateNoise(s, nullptr);
  const ChannelNoise& n = noise[static_cast<int>(MeasuredChannel::kTargetAx)];
  EXPECT_TRUE(n.from_pre_contact);
  EXPECT_EQ(n.pre_contact_samples, 500);
  // 500 white samples: the mean is within 4 standard errors, sigma within 15 %.
  EXPECT_NEAR(n.offset, 0.3, 4.0 * 0.05 / std::sqrt(500.0));
  EXPECT_NEAR(n.sigma, 0.05, 0.15 * 0.05);
}

TEST(NoiseEstimate, EffectiveSampleFractionMatchesFilteredNoise) {
  EXPECT_DOUBLE_EQ(EffectiveSampleFraction(600.0, 1000.0), 1.0);
  const double fraction = EffectiveSampleFraction(40.0, 1000.0);
  EXPECT_GT(fraction, 0.01);
  EXPECT_LT(fraction, 0.3);
  // Monte Carlo: the variance of the mean of n filtered samples is sigma_f^2 / n_eff.
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 400, trials = 400;
  double var_mean = 0.0, var_sample = 0.0;
  for (int k = 0; k < trials; ++k) {
    std::vector<double> x(3000);
    for (double& v : x) v = normal(rng);
    const std::vector<double> y = core::LowPassZeroPhase(x, 40.0, 1000.0);
    double mean = 0.0;
    for (int i = 1000; i < 1000 + n; ++i) mean += y[i];
    mean /= n;
    var_mean += mean * mean / trials;
    for (int i = 1000; i < 1000 + n; ++i) var_sample += y[i] * y[i] / (n * trials);
  }
  const double n_eff_measured = var_sample / var_mean;
  EXPECT_NEAR(n_eff_measured / (n * fraction), 1.0, 0.25);  // 400 trials: ~7 % scatter
}

TEST(Gap, NrmseDefinitionAndWindowsAboveNoise) {
  const core::MeasuredSeries s = PulseSeries(0.0, 0.01, 9);
  const SeriesData data = PrepareSeries(s, 0.0, nullptr);
  ASSERT_EQ(data.channels.size(), 1u);
  ChannelGrid model;
  model.t0_s = -0.5;
  model.dt_s = 1e-3;
  std::vector<double>& m = model.values[static_cast<int>(MeasuredChannel::kTargetAx)];
  // The model: the pulse, 10 % too high.
  for (int i = -500; i <= 1600; ++i) {
    const double t = i * 1e-3;
    m.push_back(t > 0.0 && t < 0.5 ? 2.2 * std::sin(M_PI * t / 0.5) : 0.0);
  }
  const std::vector<ChannelGap> gaps = ChannelGaps(data, model);
  ASSERT_EQ(gaps.size(), 1u);
  // RMS of 0.2*sin over 0.5 s of a 1.5 s window: 0.2*sqrt(1/2 * 1/3); max|data| ~ 2.
  const double expected = 0.2 * std::sqrt(0.5 / 3.0) / 2.0;
  EXPECT_NEAR(gaps[0].nrmse, expected, 0.1 * expected);
  EXPECT_NEAR(gaps[0].peak_error, 0.2, 0.05);
  EXPECT_NEAR(gaps[0].peak_time_model_s, 0.25, 0.002);
  const std::vector<ResidualWindow> windows = ResidualWindows(data, model);
  ASSERT_FALSE(windows.empty());
  EXPECT_GT(windows.front().t0_s, 0.0);
  EXPECT_LT(windows.back().t1_s, 0.5);
  // Held-out blocks split the samples roughly in half.
  EXPECT_NEAR(
      EffectiveCount(data, Subset::kFitBlocks) + EffectiveCount(data, Subset::kHeldOutBlocks),
      EffectiveCount(data), 1e-9);
}

TEST(EffectLibrary, NamesParametersAndValidation) {
  ASSERT_EQ(EffectLibrary().size(), 6u);
  core::Scenario s = LoadTest("O3");
  ApplyEffectParams(s, "progressive_stiffness", {{"k1_N_per_m", 20000.0}, {"k2_N_per_m2", 5e4}});
  EXPECT_DOUBLE_EQ(s.contact.law.stiffness_N_per_m, 20000.0);
  EXPECT_DOUBLE_EQ(s.effects.progressive_k2_N_per_m2, 5e4);
  ApplyEffectParams(s, "sprung_mass_compliance", {{"fs_hz", 2.0}, {"zeta_s", 0.2}});
  EXPECT_DOUBLE_EQ(s.effects.sprung_frequency_hz, 2.0);
  EXPECT_THROW(ApplyEffectParams(s, "sprung_mass_compliance", {{"fs_hz", 2.0}}), core::InputError);
  EXPECT_THROW(ApplyEffectParams(s, "contact_damping", {{"c", 2.0}}), core::InputError);
  EXPECT_THROW(FindEffect("tire_wear"), core::InputError);
}

TEST(EffectFit, RecoversMinimumOfTwoParameterBowl) {
  const core::Scenario s = LoadTest("O3");
  std::vector<FitParam> params = {
      {"k", 1e3, 1e6, true, 5e3, [](core::Scenario& x, double v) { SetStiffness(x, v); }},
      {"c", 0.0, 10.0, false, 1.0,
       [](core::Scenario& x, double v) { x.effects.contact_damping_N_s_per_m = v; }}};
  const Objective bowl = [](const core::Scenario& x) {
    const double a = std::log(x.contact.law.stiffness_N_per_m / 3e4);
    const double b = x.effects.contact_damping_N_s_per_m - 7.0;
    return a * a + b * b;
  };
  const FitOutcome fit = FitParameters(s, params, bowl, 200);
  EXPECT_NEAR(fit.values[0], 3e4, 3e4 * 1e-2);
  EXPECT_NEAR(fit.values[1], 7.0, 1e-2);
  EXPECT_LE(fit.evaluations, 200);
}

TEST(SyntheticData, MeasuredFormatSeededAndWithPreContactSamples) {
  const core::Scenario s = LoadTest("O4");
  SynthOptions o;
  o.effect = "contact_damping";
  o.params = {{"c_N_s_per_m", 2000.0}};
  o.seed = 5;
  const std::string a = MakeSyntheticCsv(s, o);
  EXPECT_EQ(a, MakeSyntheticCsv(s, o));
  o.seed = 6;
  EXPECT_NE(a, MakeSyntheticCsv(s, o));
  const core::MeasuredSeries series = core::ParseMeasuredCsv(a, "synth.csv");
  EXPECT_TRUE(series.warnings.empty());
  EXPECT_NEAR(series.t_s.front(), -kSynthPreContact_s, 1e-9);
  EXPECT_NEAR(series.t_s.back(), kSynthEnd_s, 1e-6);
  EXPECT_TRUE(series.Has(MeasuredChannel::kTargetAy));
  EXPECT_TRUE(series.Has(MeasuredChannel::kBulletVx));
  // Pre-contact forward speed of the bullet: the approach speed (plus offset and noise).
  const auto noise = EstimateNoise(series, nullptr);
  EXPECT_NEAR(noise[static_cast<int>(MeasuredChannel::kBulletVx)].offset,
              s.impact.approach_speed_mps, 0.05);
}

}  // namespace
}  // namespace sideswipe::diagnose
