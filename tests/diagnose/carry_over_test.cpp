// Verifies the carry-over rule of discovery (diagnose/carry_over.h, issue 29 item 3): the chi2
// quantile it uses, the independent samples of a residual (white noise keeps its n_eff, a
// systematic error counts as one), that at the noise it is the plain likelihood-ratio test, and,
// on a second case far from its noise, that it rejects wrong-place terms that the rule before it
// (a chi2 drop of ln n_eff) accepts, while it keeps the term where the hidden effect acts.
//
// The cases: synthetic O4 (first) and M6 (second) data with a braked target (mu_b 0.1, outside
// the library: a force -mu_b W sgn_u on the target's x), seeds 101 and 102 as in
// discovery_slow_test. Each term's coefficient is fitted with k on O4, then carried to M6 with
// it fixed and only k refitted.
#include "diagnose/carry_over.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "core/butterworth_filter.h"
#include "core/generic_terms.h"
#include "core/scenario_loader.h"
#include "diagnose/effect_library.h"
#include "diagnose/gap.h"
#include "diagnose/noise_estimate.h"
#include "diagnose/synthetic_data.h"

namespace sideswipe::diagnose {
namespace {

using core::MeasuredChannel;
using core::TermPlace;

// Wilson-Hilferty at 3 degrees of freedom and the 99 % point: 11.369 against the table's 11.345.
constexpr double kQuantileTolerance = 0.003;

TEST(CarryOver, ChiSquareQuantileMatchesTables) {
  // Tables (99 %): 6.635 (1), 9.210 (2), 11.345 (3), 13.277 (4).
  EXPECT_NEAR(ChiSquareQuantile(1, 0.99), 6.635, 6.635 * 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(2, 0.99), 9.210, 9.210 * 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(3, 0.99), 11.345, 11.345 * kQuantileTolerance);
  EXPECT_NEAR(ChiSquareQuantile(4, 0.99), 13.277, 13.277 * kQuantileTolerance);
}

/// One target a_x channel from 0 to 1.5 s at 1 kHz: white noise of sigma 1 through the 40 Hz
/// filter (its n_eff fraction from EffectiveSampleFraction, as PrepareSeries sets it), plus
/// `bias`.
SeriesData NoiseData(unsigned seed, double bias) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> x;
  for (int i = 0; i <= 1500; ++i) x.push_back(n(rng));
  x = core::LowPassZeroPhase(x, 40.0, 1000.0);
  double var = 0.0;
  for (double v : x) var += v * v;
  SeriesData d;
  ChannelData ch;
  ch.channel = MeasuredChannel::kTargetAx;
  ch.sigma = std::sqrt(var / static_cast<double>(x.size()));
  ch.weight = EffectiveSampleFraction(40.0, 1000.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    ch.t_s.push_back(1e-3 * static_cast<double>(i));
    ch.value.push_back(x[i] + bias * ch.sigma);
  }
  d.channels.push_back(ch);
  return d;
}

ChannelGrid ZeroModel() {
  ChannelGrid g;
  g.values[static_cast<int>(MeasuredChannel::kTargetAx)].assign(1501, 0.0);
  return g;
}

// Filtered noise has n_eff = weight * n independent samples; its own autocorrelation must find
// about as many (five seeds: 83-99 of 100). The count is capped at n_eff, so the test is that it
// is not far below it.
constexpr double kNoiseCountShare = 0.6;

TEST(CarryOver, NoiseKeepsItsEffectiveCountAndABiasCountsAsOne) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::vector<ChannelScore> noise = ScoreChannels(NoiseData(seed, 0.0), ZeroModel());
    ASSERT_EQ(noise.size(), 1u);
    EXPECT_GE(noise[0].n_res, kNoiseCountShare * noise[0].n_eff) << seed;
    EXPECT_LE(noise[0].n_res, noise[0].n_eff);
    // A bias of 10 sigma over the whole channel: one systematic error, a couple of samples.
    const std::vector<ChannelScore> biased = ScoreChannels(NoiseData(seed, 10.0), ZeroModel());
    EXPECT_LT(biased[0].n_res, 3.0) << seed;
  }
}

TEST(CarryOver, AtTheNoiseItIsThePlainLikelihoodRatioTest) {
  // One channel at its noise (chi2 = n_eff, every sample independent): T is the chi2 drop.
  CarryOverScore without, with;
  without.chi2 = 1000.0;
  without.channels = {{1000.0, 1000.0, 1000.0}};
  with = without;
  with.chi2 = with.channels[0].chi2 = 1000.0 - 7.0;
  const CarryOverTest t = JudgeCarryOver(without, with, 1);
  EXPECT_DOUBLE_EQ(t.statistic, 7.0);
  EXPECT_TRUE(t.passed);
  with.chi2 = with.channels[0].chi2 = 1000.0 - 6.0;
  EXPECT_FALSE(JudgeCarryOver(without, with, 1).passed);  // below 6.63
  EXPECT_FALSE(JudgeCarryOver(without, without, 0).passed);
}

core::Scenario LoadTest(const std::string& id) {
  return core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/" + id + ".toml");
}

struct Prepared {
  core::Scenario scene;
  SeriesData data;
};

/// Synthetic data of test `id` with a braked target, prepared as the diagnosis prepares a case.
Prepared BrakedTarget(const std::string& id, std::uint64_t seed) {
  Prepared p;
  p.scene = LoadTest(id);
  SynthOptions o;
  o.effect = "braked_target";
  o.params = {{"braked_target_mu", 0.1}};
  o.seed = seed;
  const core::MeasuredSeries series =
      core::ParseMeasuredCsv(MakeSyntheticCsv(p.scene, o), id + ".csv");
  const SeriesData raw = PrepareSeries(series, p.scene.solver.filter_hz, nullptr);
  core::Trajectory scratch;
  const ChannelGrid pre = ModelChannels(p.scene, raw.grid, scratch);
  p.data = PrepareSeries(series, p.scene.solver.filter_hz, &pre);
  return p;
}

FitParam Stiffness(double k_N_per_m) {
  return {"k_N_per_m", k_N_per_m / 3.0, k_N_per_m * 3.0,
          true,        k_N_per_m,       [](core::Scenario& s, double v) { SetStiffness(s, v); }};
}

double Chi2Of(const SeriesData& d, const core::Scenario& s) {
  core::Trajectory scratch;
  return Chi2(d, ModelChannels(s, d.grid, scratch));
}

/// A term, the range its coefficient is fitted in on the first case, and its chi2 there.
struct TermFit {
  core::GenericTerm term;
  double chi2_first = 0.0;
};

TermFit FitOnFirst(const Prepared& p, TermPlace place, const char* feature, double lo, double hi) {
  core::Scenario s = p.scene;
  s.effects.terms.push_back({place, core::FindTermFeature(feature), 0.5 * (lo + hi)});
  const FitParam c{"c", lo, hi, false, 0.5 * (lo + hi), [](core::Scenario& m, double v) {
                     m.effects.terms.back().coefficient = v;
                   }};
  const Objective chi2 = [&p](const core::Scenario& m) { return Chi2Of(p.data, m); };
  const FitOutcome f = FitParameters(s, {Stiffness(s.contact.law.stiffness_N_per_m), c}, chi2, 80);
  return {f.scenario.effects.terms.back(), f.objective};
}

CarryOverCase SecondCase(const Prepared& p) {
  const SeriesData* d = &p.data;
  return {d,
          [d](const core::Scenario& s) {
            core::Trajectory scratch;
            return ModelChannels(s, d->grid, scratch);
          },
          p.scene, Stiffness(p.scene.contact.law.stiffness_N_per_m)};
}

struct Cases {
  Prepared first = BrakedTarget("O4", 101);
  Prepared second = BrakedTarget("M6", 102);
  double chi2_first_base = 0.0;  ///< O4 with k fitted, no term.
};

const Cases& BrakedCases() {
  static const Cases c = [] {
    Cases out;
    const Objective chi2 = [&out](const core::Scenario& m) { return Chi2Of(out.first.data, m); };
    out.chi2_first_base =
        FitParameters(out.first.scene, {Stiffness(out.first.scene.contact.law.stiffness_N_per_m)},
                      chi2, 40)
            .objective;
    return out;
  }();
  return c;
}

/// The rule before issue 29: a drop of ln n_eff of the second case's chi2 per term.
bool OldRuleAccepts(const CarryOverTest& t) {
  return t.chi2_without - t.chi2_with > std::log(std::max(t.effective_count, 2.0));
}

struct WrongPlace {
  TermPlace place;
  const char* feature;
  double lo, hi;  ///< Its coefficient's range on the first case.
};

// Measured 2026-12-22: O4 chi2 1.405e6 with k alone (n_eff 800). A normal force growing with the
// overlap rate (a contact damping, +1379 N/(m/s), fitted inside its range) gives O4 1.358e6 and
// M6 3.833e6 -> 3.573e6 (6.8 %), and a yaw damping of the bullet (-2988 N m/(rad/s), at the end of
// its range) O4 1.386e6 and M6 3.833e6 -> 3.740e6 (2.4 %): both far more than ln n_eff = 6.7, so
// the old rule carries them over; T is -11.0 and 1.8 (limit 6.63): the channels near their noise
// get worse or hardly better, and the far ones drop by a few of their few independent samples
// (31 in M6's eight channels). The braking force on the target (-1415 N sgn_u, truth 1313 N)
// gives M6 3.833e6 -> 7 728 (99.8 %), T 31.2.
TEST(CarryOver, WrongPlaceTermsTheOldRuleAcceptsAreRejectedOnAFarCase) {
  const Cases& c = BrakedCases();
  const CarryOverCase second = SecondCase(c.second);
  const double first_price = 10.0 + std::log(EffectiveCount(c.first.data));  // discovery's
  for (const WrongPlace& w : {WrongPlace{TermPlace::kContactNormal, "dd", 3.0, 3000.0},
                              WrongPlace{TermPlace::kBulletYaw, "r", -3000.0, -30.0}}) {
    const TermFit fit = FitOnFirst(c.first, w.place, w.feature, w.lo, w.hi);
    const CarryOverTest t = TestCarryOver(second, {}, {fit.term}, 40);
    const std::string name = core::PlaceKey(w.place) + " " + w.feature;
    std::cout << name << " " << fit.term.coefficient << ": O4 chi2 " << c.chi2_first_base << " -> "
              << fit.chi2_first << "; M6 " << t.Describe() << "\n";
    // The case is one the old rule accepts: the term pays its price on the first case and
    // lowers the second case's chi2 by more than ln n_eff.
    ASSERT_GT(c.chi2_first_base - fit.chi2_first, first_price) << name;
    ASSERT_TRUE(OldRuleAccepts(t)) << name << ": " << t.Describe();
    // The second case is far from its noise.
    ASSERT_GT(t.chi2_without, 10.0 * t.effective_count) << name;
    EXPECT_FALSE(t.passed) << name << ": " << t.Describe();
  }
}

TEST(CarryOver, TheTermWhereTheHiddenEffectActsCarriesOver) {
  const Cases& c = BrakedCases();
  const TermFit fit = FitOnFirst(c.first, TermPlace::kTargetX, "sgn_u", -3000.0, -300.0);
  const CarryOverTest t = TestCarryOver(SecondCase(c.second), {}, {fit.term}, 40);
  std::cout << "term_target_x sgn_u " << fit.term.coefficient << ": O4 chi2 " << c.chi2_first_base
            << " -> " << fit.chi2_first << "; M6 " << t.Describe() << "\n";
  EXPECT_TRUE(t.passed) << t.Describe();
}

}  // namespace
}  // namespace sideswipe::diagnose
