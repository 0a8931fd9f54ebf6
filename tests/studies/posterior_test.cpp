// Verifies the posterior reconstruction (docs/reconstruction.md): the same seed gives bit-identical
// weights and percentiles on 1 and 2 threads; the two methods (root solve weighted by
// prior / |d damage / d v|, and prior sampling weighted by the damage likelihood) give the same
// posterior median within its Monte Carlo error; a second evidence item (delta-V) narrows the
// interval; the weighted percentile reduces to type 5 for equal weights and follows the weights;
// damage no speed in the prior gives is a ModelError naming the prior; too few effective samples is
// a ModelError naming the ESS; evidence a model cannot compute and an exact damage length with
// prior sampling are InputErrors. The input draws: the quantile inverts the normal CDF, a
// truncated normal stays in its bounds with the right mean, and a Gaussian copula gives the rank
// correlation it promises.
#include "studies/posterior.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "core/errors.h"
#include "core/units.h"
#include "report/posterior_tables.h"
#include "studies/input_draws.h"
#include "studies/study_run.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

using core::EvidenceItem;
using core::EvidenceKind;
using core::EvidenceSpread;
using core::units::kKph_mps;

bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

EvidenceItem Item(double value, double spread, EvidenceSpread form) {
  EvidenceItem item;
  item.value = value;
  item.spread = spread;
  item.form = form;
  item.origin = "test";
  item.written = "test item";
  return item;
}

/// O4's damage length with a 2 cm standard deviation and the prior 4-9 km/h of the calibration.
core::EvidenceParams O4Evidence() {
  core::EvidenceParams e;
  e[EvidenceKind::kDamageLength] = Item(0.99, 0.02, EvidenceSpread::kStandardDeviation);
  e.approach_speed_prior_mps = std::array<double, 2>{4.0 * kKph_mps, 9.0 * kKph_mps};
  return e;
}

/// Samples of the determinism test.
constexpr int kDeterminismSamples = 16;

TEST(Posterior, BitIdenticalForOneAndTwoThreads) {
  const core::Scenario o4 = testing::LoadTest("O4");
  PosteriorOptions options;
  options.samples = kDeterminismSamples;
  options.min_effective_samples = 4;
  options.seed = 7;
  options.evidence = O4Evidence();
  options.threads = 1;
  const PosteriorResult one = ReconstructPosterior(o4, options);
  options.threads = 2;
  const PosteriorResult two = ReconstructPosterior(o4, options);
  ASSERT_EQ(one.samples.size(), two.samples.size());
  for (std::size_t i = 0; i < one.samples.size(); ++i) {
    EXPECT_TRUE(BitEqual(one.samples[i].weight, two.samples[i].weight)) << i;
    EXPECT_TRUE(
        BitEqual(one.samples[i].run.closing_speed_mps, two.samples[i].run.closing_speed_mps))
        << i;
  }
  EXPECT_TRUE(BitEqual(one.closing_speed_mps.p5, two.closing_speed_mps.p5));
  EXPECT_EQ(report::PosteriorSamplesCsv(one), report::PosteriorSamplesCsv(two));
  EXPECT_EQ(one.options.method, PosteriorMethod::kRootSolve);
}

/// Samples of the two-method comparison: root solve, and prior sampling (each one run).
constexpr int kRootSamples = 200;
constexpr int kPriorSamples = 800;
/// The medians agree within this [km/h]: 2.5 standard errors of their difference. The posterior sd
/// is about 1 km/h; a median's standard error is about 1.25 sd / sqrt(ESS), with ESS about 185
/// (root solve) and 90 (prior sampling): 0.09 and 0.13 km/h, 0.16 km/h for the difference. The
/// root solve's 1 mm tolerance adds under 0.01 km/h.
constexpr double kMethodAgreement_kph = 0.4;

TEST(Posterior, RootSolveAndPriorSamplingAgree) {
  const core::Scenario o4 = testing::LoadTest("O4");
  PosteriorOptions options;
  options.evidence = O4Evidence();
  options.samples = kRootSamples;
  options.method = PosteriorMethod::kRootSolve;
  const PosteriorResult root = ReconstructPosterior(o4, options);
  options.samples = kPriorSamples;
  options.method = PosteriorMethod::kPriorSampling;
  const PosteriorResult prior = ReconstructPosterior(o4, options);
  EXPECT_NEAR(root.closing_speed_mps.p50 / kKph_mps, prior.closing_speed_mps.p50 / kKph_mps,
              kMethodAgreement_kph);
  // The 95 % point sits near the prior's 9 km/h edge, where both estimates are pinned.
  EXPECT_NEAR(root.closing_speed_mps.p95 / kKph_mps, prior.closing_speed_mps.p95 / kKph_mps,
              kMethodAgreement_kph);
  // The root solve weighs every sample it solves: its ESS stays near its sample count.
  EXPECT_GT(root.effective_samples, 0.8 * kRootSamples);
  EXPECT_LT(prior.effective_samples, 0.5 * kPriorSamples);
  // The test's own speed (6.4 km/h) lies in the interval.
  EXPECT_LT(root.closing_speed_mps.p5, ClosingSpeed_mps(o4));
  EXPECT_GT(root.closing_speed_mps.p95, ClosingSpeed_mps(o4));
}

TEST(Posterior, SpeedScanAgreesWithTheRootSolveWhereTheDamageRises) {
  // O4's sliding distance rises with speed over 4-9 km/h: its one root is every root, so the
  // quadrature over a scan and the root solve weigh the same posterior.
  const core::Scenario o4 = testing::LoadTest("O4");
  PosteriorOptions options;
  options.evidence = O4Evidence();
  options.samples = kRootSamples;
  options.method = PosteriorMethod::kRootSolve;
  const PosteriorResult root = ReconstructPosterior(o4, options);
  options.method = PosteriorMethod::kSpeedScan;
  options.half_resolution_check = true;
  const PosteriorResult scan = ReconstructPosterior(o4, options);
  EXPECT_NEAR(root.closing_speed_mps.p50 / kKph_mps, scan.closing_speed_mps.p50 / kKph_mps,
              kMethodAgreement_kph);
  EXPECT_NEAR(root.closing_speed_mps.p95 / kKph_mps, scan.closing_speed_mps.p95 / kKph_mps,
              kMethodAgreement_kph);
  // One sample per draw, every draw weighed, with the half-resolution check beside it.
  EXPECT_EQ(scan.samples.size(), static_cast<std::size_t>(kRootSamples));
  EXPECT_GT(scan.effective_samples, 0.8 * kRootSamples);
  ASSERT_TRUE(scan.half_resolution.ran);
  EXPECT_NEAR(scan.half_resolution.closing_speed_mps.p50 / kKph_mps,
              scan.closing_speed_mps.p50 / kKph_mps, kMethodAgreement_kph);
  // The quadrature needs a likelihood width: an exact damage length is refused.
  core::EvidenceParams exact = O4Evidence();
  exact[EvidenceKind::kDamageLength] = Item(0.99, 0.0, EvidenceSpread::kExact);
  options.evidence = exact;
  EXPECT_THROW(ReconstructPosterior(o4, options), core::InputError);
}

TEST(Posterior, DeltaVEvidenceNarrowsTheInterval) {
  const core::Scenario o4 = testing::LoadTest("O4");
  PosteriorOptions options;
  options.samples = kRootSamples;
  options.evidence = O4Evidence();
  const PosteriorResult damage = ReconstructPosterior(o4, options);
  // The target's delta-V at the posterior median, measured to 5 %: it fixes the speed far better
  // than the damage length under these ranges.
  core::EvidenceParams both = O4Evidence();
  const double dv = damage.target_delta_v_mps.p50;
  both[EvidenceKind::kTargetDeltaV] = Item(dv, 0.05 * dv, EvidenceSpread::kStandardDeviation);
  options.evidence = both;
  const PosteriorResult two = ReconstructPosterior(o4, options);
  const double width = damage.closing_speed_mps.p95 - damage.closing_speed_mps.p5;
  const double width_two = two.closing_speed_mps.p95 - two.closing_speed_mps.p5;
  EXPECT_LT(width_two, 0.8 * width);
  EXPECT_LT(two.target_delta_v_mps.p95 - two.target_delta_v_mps.p5,
            damage.target_delta_v_mps.p95 - damage.target_delta_v_mps.p5);
}

TEST(Posterior, WeightedPercentileFollowsTheWeights) {
  // Equal weights: type 5, p_k = (k - 0.5) / n.
  EXPECT_DOUBLE_EQ(WeightedPercentile({4.0, 1.0, 3.0, 2.0}, {1, 1, 1, 1}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(WeightedPercentile({1.0, 2.0, 3.0, 4.0}, {1, 1, 1, 1}, 0.375), 2.0);
  EXPECT_DOUBLE_EQ(WeightedPercentile({1.0, 2.0}, {1, 1}, 0.01), 1.0);
  EXPECT_DOUBLE_EQ(WeightedPercentile({1.0, 2.0}, {1, 1}, 0.99), 2.0);
  // Weight 3 on 2.0 and 1 on 1.0: mid-points 0.125 and 0.625.
  EXPECT_DOUBLE_EQ(WeightedPercentile({1.0, 2.0}, {1, 3}, 0.625), 2.0);
  EXPECT_DOUBLE_EQ(WeightedPercentile({1.0, 2.0}, {1, 3}, 0.375), 1.5);
  // Zero weights do not count.
  EXPECT_DOUBLE_EQ(WeightedPercentile({1.0, 9.0, 2.0}, {1, 0, 1}, 0.75), 2.0);
  EXPECT_TRUE(std::isnan(WeightedPercentile({1.0}, {0.0}, 0.5)));
}

TEST(Posterior, DamageNoSpeedGivesIsAModelErrorNamingThePrior) {
  const core::Scenario o4 = testing::LoadTest("O4");
  PosteriorOptions options;
  options.samples = 4;
  options.min_effective_samples = 1;
  core::EvidenceParams e;
  e[EvidenceKind::kDamageLength] = Item(9.0, 0.0, EvidenceSpread::kExact);
  options.evidence = e;
  options.solve.speed_max_mps = 20.0 * kKph_mps;
  try {
    ReconstructPosterior(o4, options);
    FAIL() << "expected a ModelError";
  } catch (const core::ModelError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("no approach speed in 0.5-20.0 km/h"), std::string::npos) << text;
    EXPECT_NE(text.find("9.00 m of damage"), std::string::npos) << text;
  }
}

TEST(Posterior, TooFewEffectiveSamplesIsAModelError) {
  const core::Scenario o4 = testing::LoadTest("O4");
  PosteriorOptions options;
  options.samples = 40;
  options.min_effective_samples = 30;
  options.method = PosteriorMethod::kPriorSampling;
  core::EvidenceParams e = O4Evidence();
  // 1 mm on the damage over the default 0.5-60 km/h prior: a few samples carry all the weight.
  e[EvidenceKind::kDamageLength] = Item(0.99, 0.001, EvidenceSpread::kStandardDeviation);
  e.approach_speed_prior_mps.reset();
  options.evidence = e;
  try {
    ReconstructPosterior(o4, options);
    FAIL() << "expected a ModelError";
  } catch (const core::ModelError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("effective sample size"), std::string::npos) << text;
  }
}

TEST(Posterior, RunsThatFailEverywhereAreARunFailureNotAFindingAboutTheEvidence) {
  // 200 steps cannot reach O4's separation (its runs take about 330): every sample fails as drawn
  // and again with a tenth of the step. That is the computation's failure (RunFailure, exit 3),
  // never "no approach speed reproduces the damage".
  const core::Scenario o4 = testing::LoadTest("O4", {"solver.max_steps=200"});
  PosteriorOptions options;
  options.samples = 8;
  options.min_effective_samples = 1;
  options.evidence = O4Evidence();
  options.max_failed_share = 1.0;  // even a posterior that may drop every sample needs one
  try {
    ReconstructPosterior(o4, options);
    FAIL() << "expected a RunFailure";
  } catch (const NoPosteriorSolution& error) {
    FAIL() << "a failed computation reported as unmatched evidence: " << error.what();
  } catch (const RunFailure& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("failed in 8 of 8 samples"), std::string::npos) << text;
    EXPECT_NE(text.find("solver.max_steps = 200"), std::string::npos) << text;
  }
}

TEST(Posterior, SamplesWhoseRunFailsAreDroppedAndCounted) {
  // The lane change with rest evidence and a rest time limit of 4.0 s after separation: the
  // samples whose cars stop later (the faster ones) give no rest position and fail; in a run of
  // 40 measured at 4.2 s, 7 failed, at 3.6 s 37. They are dropped with weight 0 and counted;
  // the others answer.
  const core::Scenario s = core::LoadScenario(
      std::string(SIDESWIPE_SOURCE_DIR) + "/data/cases/lane_change_f150_corolla.toml",
      {"solver.rest_time_limit_s=4.0"});
  PosteriorOptions options;
  options.samples = 12;
  options.min_effective_samples = 1;
  options.max_failed_share = 1.0;
  const PosteriorResult r = ReconstructPosterior(s, options);
  EXPECT_GT(r.failures, 0);
  EXPECT_LT(r.failures, options.samples);
  int failed = 0;
  for (const PosteriorSample& sample : r.samples) {
    if (!sample.failed) continue;
    ++failed;
    EXPECT_EQ(sample.weight, 0.0);
    EXPECT_NE(sample.failure.find("still moves"), std::string::npos) << sample.failure;
  }
  EXPECT_EQ(failed, r.failures);
  EXPECT_FALSE(r.first_failure.empty());
  // With the default share (5 %) the same run is refused.
  options.max_failed_share = 0.05;
  EXPECT_THROW(ReconstructPosterior(s, options), RunFailure);
}

TEST(Posterior, StruckCarSpeedEvidenceIsDrawnAndStrikingCarSpeedEvidenceWeighs) {
  // The overtaking case, the Civic's EDR speed 50 km/h with sd 2 km/h: the struck car's speed is
  // drawn from it, so its posterior spreads about it (the damage hardly depends on it); a
  // striking-car speed record (sd 1 km/h) narrows the Camry's interval to about its own width.
  const core::Scenario s = core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) +
                                              "/data/cases/overtaking_camry_civic.toml");
  PosteriorOptions options;
  options.samples = 24;
  options.min_effective_samples = 1;
  core::EvidenceParams e = s.evidence;
  e[EvidenceKind::kTargetSpeed] =
      Item(50.0 * kKph_mps, 2.0 * kKph_mps, EvidenceSpread::kStandardDeviation);
  options.evidence = e;
  const PosteriorResult drawn = ReconstructPosterior(s, options);
  EXPECT_LT(drawn.target_speed_mps.p5, 48.5 * kKph_mps);
  EXPECT_GT(drawn.target_speed_mps.p95, 51.5 * kKph_mps);
  e[EvidenceKind::kBulletSpeed] =
      Item(drawn.bullet_speed_mps.p50, 1.0 * kKph_mps, EvidenceSpread::kStandardDeviation);
  options.evidence = e;
  const PosteriorResult known = ReconstructPosterior(s, options);
  EXPECT_LT(known.bullet_speed_mps.p95 - known.bullet_speed_mps.p5,
            drawn.bullet_speed_mps.p95 - drawn.bullet_speed_mps.p5);
  // Exact is refused: the input is drawn from the item's uncertainty.
  e[EvidenceKind::kTargetSpeed] = Item(50.0 * kKph_mps, 0.0, EvidenceSpread::kExact);
  options.evidence = e;
  EXPECT_THROW(ReconstructPosterior(s, options), core::InputError);
}

TEST(Posterior, EvidenceTheModelCannotUseIsAnInputError) {
  const core::Scenario o4 = testing::LoadTest("O4");
  PosteriorOptions options;
  options.samples = 4;
  core::EvidenceParams e = O4Evidence();
  e[EvidenceKind::kCrushDepth] = Item(0.006, 0.003, EvidenceSpread::kStandardDeviation);
  options.evidence = e;
  EXPECT_THROW(ReconstructPosterior(o4, options), core::InputError);
  e = O4Evidence();
  e[EvidenceKind::kDamageLength] = Item(0.99, 0.0, EvidenceSpread::kExact);
  options.evidence = e;
  options.method = PosteriorMethod::kPriorSampling;
  EXPECT_THROW(ReconstructPosterior(o4, options), core::InputError);
  options.method = PosteriorMethod::kRootSolve;
  options.solve.model = models::ModelKind::kSmac;
  EXPECT_THROW(ReconstructPosterior(o4, options), core::InputError);
}

TEST(InputDraws, NormalQuantileInvertsTheCdf) {
  // The upper tail is limited by the rounding of p near 1 (1 - p loses digits), so it stops at 4.
  for (double z : {-8.0, -3.0, -1.0, -0.1, 0.0, 0.5, 2.0, 4.0}) {
    EXPECT_NEAR(NormalQuantile(NormalCdf(z)), z, 1e-9 * (1.0 + std::abs(z))) << z;
  }
  EXPECT_NEAR(NormalCdf(1.959963984540054), 0.975, 1e-15);
}

/// Draws of the distribution tests; the sample mean's standard error is sd / sqrt(n).
constexpr int kDraws = 4000;

TEST(InputDraws, TruncatedNormalAndCopula) {
  core::UncertainRange normal;
  normal.form = core::UncertainRange::Form::kInterval;
  normal.lo = 0.4;
  normal.hi = 0.9;
  normal.distribution = core::UncertainRange::Distribution::kNormal;
  normal.mean = 0.5;
  normal.sd = 0.1;
  core::UncertainRange uniform;
  uniform.form = core::UncertainRange::Form::kInterval;
  uniform.lo = 0.0;
  uniform.hi = 1.0;
  const std::vector<StudyInput> inputs = {{"tires.mu", normal}, {"contact.mu_slide", uniform}};
  const std::vector<core::UncertainCorrelation> rho = {{"tires.mu", "contact.mu_slide", 0.8, ""}};
  const InputSampler sampler(inputs, {0.6, 0.5}, rho, "spring");
  std::vector<double> a, b;
  for (int i = 0; i < kDraws; ++i) {
    std::mt19937_64 rng = SampleStream(3, static_cast<std::uint64_t>(i));
    const std::vector<double> x = sampler.Draw(rng);
    ASSERT_GE(x[0], 0.4);
    ASSERT_LE(x[0], 0.9);
    a.push_back(x[0]);
    b.push_back(x[1]);
  }
  // Mean of N(0.5, 0.1) truncated to [0.4, 0.9]: mu + sd (phi(alpha) - phi(beta)) / Z.
  auto phi = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); };
  const double z = NormalCdf(4.0) - NormalCdf(-1.0);
  const double mean = 0.5 + 0.1 * (phi(-1.0) - phi(4.0)) / z;
  double sum = 0.0;
  for (double v : a) sum += v;
  EXPECT_NEAR(sum / kDraws, mean, 4.0 * 0.1 / std::sqrt(kDraws));
  // Spearman's rank correlation of a Gaussian copula: (6 / pi) asin(rho / 2).
  auto ranks = [](const std::vector<double>& v) {
    std::vector<std::size_t> order(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&v](std::size_t x, std::size_t y) { return v[x] < v[y]; });
    std::vector<double> r(v.size());
    for (std::size_t k = 0; k < order.size(); ++k) r[order[k]] = static_cast<double>(k);
    return r;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  double d2 = 0.0;
  for (int i = 0; i < kDraws; ++i) d2 += (ra[i] - rb[i]) * (ra[i] - rb[i]);
  const double n = kDraws;
  const double spearman = 1.0 - 6.0 * d2 / (n * (n * n - 1.0));
  // Standard error of Spearman's rho near 0.8 at n = 4000 is about 0.006.
  EXPECT_NEAR(spearman, 6.0 / std::numbers::pi * std::asin(0.4), 0.03);
}

TEST(InputDraws, UncorrelatedUniformDrawsAreTheFormerDraws) {
  core::UncertainRange fraction;
  fraction.form = core::UncertainRange::Form::kFraction;
  fraction.lo = 0.95;
  fraction.hi = 1.05;
  const InputSampler sampler({{"bullet.mass", fraction}}, {1500.0}, {}, "spring");
  std::mt19937_64 rng = SampleStream(1, 5);
  std::mt19937_64 same = SampleStream(1, 5);
  const double u = static_cast<double>(same() >> 11) * 0x1.0p-53;
  EXPECT_TRUE(BitEqual(sampler.Draw(rng)[0], 1500.0 * (0.95 + (1.05 - 0.95) * u)));
}

}  // namespace
}  // namespace sideswipe::studies
