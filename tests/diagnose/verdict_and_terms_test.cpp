// Verifies the adequacy verdict (diagnose/adequacy.h) and the generic force terms (core/
// generic_terms.h, analytic/generic_force_terms.h) one part at a time: the chi-square quantile,
// the null limits of filtered noise, the verdict on noise and on a bias, the scene format of the
// terms, that a term acts as the force it names, the refusals, and the final scene file.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/body_roll.h"
#include "core/butterworth_filter.h"
#include "core/errors.h"
#include "core/generic_terms.h"
#include "core/scenario_loader.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "diagnose/adequacy.h"
#include "diagnose/discovery.h"
#include "diagnose/gap.h"
#include "diagnose/synthetic_data.h"
#include "models/model_run.h"
#include "report/diagnosis_files.h"

namespace sideswipe::diagnose {
namespace {

using core::MeasuredChannel;

core::Scenario LoadTest(const std::string& id, const std::vector<std::string>& sets = {}) {
  return core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/" + id + ".toml",
                            sets);
}

/// One target a_x channel of white noise through the 40 Hz filter at 1 kHz, from -0.2 s to 1.8 s,
/// plus `bias` on 0.3 s < t < 0.6 s.
core::MeasuredSeries NoiseSeries(unsigned seed, double bias) {
  core::MeasuredSeries s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> x;
  for (int i = -200; i <= 1800; ++i) {
    s.t_s.push_back(i * 1e-3);
    x.push_back(n(rng));
  }
  x = core::LowPassZeroPhase(x, 40.0, 1000.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (s.t_s[i] > 0.3 && s.t_s[i] < 0.6) x[i] += bias;
  }
  s.values[static_cast<int>(MeasuredChannel::kTargetAx)] = x;
  return s;
}

ChannelGrid ZeroModel() {
  ChannelGrid g;
  g.t0_s = -0.2;
  g.values[static_cast<int>(MeasuredChannel::kTargetAx)].assign(2001, 0.0);
  return g;
}

TEST(Adequacy, ChiSquareQuantileMatchesTables) {
  // Tables: chi2(10) 95 % = 18.307, chi2(3) 95 % = 7.815; Wilson-Hilferty is within 1 %.
  EXPECT_NEAR(ChiSquareQuantile(10.0, 0.95), 18.307, 0.01 * 18.307);
  EXPECT_NEAR(ChiSquareQuantile(3.0, 0.95), 7.815, 0.01 * 7.815);
  EXPECT_NEAR(ChiSquareQuantile(100.0, 0.5), 99.33, 0.01 * 99.33);
}

TEST(Adequacy, NoiseOnlyIsExplainedAtTheNominalRate) {
  // 40 noise-only records: the two tests at 97.5 % each allow at most about 5 % false alarms;
  // 40 draws of a 5 % event give more than 6 only with probability < 1 %.
  int unexplained = 0;
  NullModel null;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const SeriesData data = PrepareSeries(NoiseSeries(seed, 0.0), 40.0, nullptr);
    if (seed == 1) {
      null = CalibrateNull(data, 40.0, 300);
      // The noise estimate from ~12 independent pre-contact samples widens the limit well past
      // a chi2's (whose 97.5 % point for ~100 samples would be about 1.3).
      EXPECT_GT(null.chi2_mean, 1.0);
      EXPECT_GT(null.chi2_limit, 1.3);
      EXPECT_GT(null.run_limit_s, 0.0);
    }
    unexplained += JudgeSeries(data, ZeroModel(), 1, null).explained ? 0 : 1;
  }
  EXPECT_LE(unexplained, 6);
}

TEST(Adequacy, ABiasOfFourSigmaIsUnexplainedWithItsWindow) {
  const core::MeasuredSeries s = NoiseSeries(3, 0.0);
  const SeriesData clean = PrepareSeries(s, 40.0, nullptr);
  const double sigma = clean.channels[0].sigma;
  const SeriesData data = PrepareSeries(NoiseSeries(3, 4.0 * sigma), 40.0, nullptr);
  const Adequacy a = JudgeSeries(data, ZeroModel(), 1, CalibrateNull(data, 40.0, 300));
  EXPECT_FALSE(a.explained);
  EXPECT_EQ(a.verdict, "unexplained");
  ASSERT_FALSE(a.windows.empty());
  // The window lies inside the biased stretch 0.3-0.6 s (filter edges aside: 20 ms).
  EXPECT_GT(a.windows.front().t0_s, 0.28);
  EXPECT_LT(a.windows.back().t1_s, 0.62);
  ASSERT_EQ(a.channels.size(), 1u);
}

TEST(Adequacy, ScalarsAgainstChiSquare) {
  EXPECT_TRUE(JudgeScalars({0.5, -0.7, 1.0, 0.2}, 1).explained);
  const Adequacy a = JudgeScalars({0.5, -0.7, 5.0, 0.2}, 1);
  EXPECT_FALSE(a.explained);
  // 3 degrees of freedom: chi2 = 25.78 / 3.
  EXPECT_NEAR(a.chi2_per_sample, (0.25 + 0.49 + 25.0 + 0.04) / 3.0, 1e-12);
}

TEST(GenericTerms, ParseFormatAndRefuseBadText) {
  const auto terms =
      core::ParseTerms(core::TermPlace::kTargetX, "-2800*sgn_u + 1.5e-02*ft - 3*fn*vs", "here");
  ASSERT_EQ(terms.size(), 3u);
  EXPECT_DOUBLE_EQ(terms[0].coefficient, -2800.0);
  EXPECT_DOUBLE_EQ(terms[1].coefficient, 0.015);
  EXPECT_DOUBLE_EQ(terms[2].coefficient, -3.0);
  EXPECT_EQ(core::TermFeatures()[terms[2].feature].name, "fn*vs");
  const auto again = core::ParseTerms(core::TermPlace::kTargetX,
                                      core::FormatTerms(terms, core::TermPlace::kTargetX), "x");
  ASSERT_EQ(again.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(again[i].coefficient, terms[i].coefficient);
  EXPECT_THROW(core::ParseTerms(core::TermPlace::kTargetX, "2*speed", "k"), core::InputError);
  EXPECT_THROW(core::ParseTerms(core::TermPlace::kTargetX, "fn", "k"), core::InputError);
  // A vehicle's own speed is no feature of the contact.
  EXPECT_THROW(core::ParseTerms(core::TermPlace::kContactNormal, "2*sgn_u", "k"), core::InputError);
  EXPECT_EQ(core::CoefficientUnit(core::TermPlace::kTargetX, core::FindTermFeature("du")),
            "N/(m/s)");
  EXPECT_EQ(core::CoefficientUnit(core::TermPlace::kTargetYaw, core::FindTermFeature("fn")), "m");
}

TEST(GenericTerms, SceneKeyLoadsAndTheTermActsAsTheForceItNames) {
  const core::Scenario base = LoadTest("O4");
  const core::Scenario braked = LoadTest("O4", {"effects.term_target_x=\"-1500*sgn_u\""});
  ASSERT_EQ(braked.effects.terms.size(), 1u);
  EXPECT_EQ(braked.effects.terms[0].place, core::TermPlace::kTargetX);
  const core::Trajectory a = models::Run(base, models::ModelKind::kSpring);
  const core::Trajectory b = models::Run(braked, models::ModelKind::kSpring);
  // A force against the target's longitudinal motion (in O4 the friction drives it rearward)
  // lowers its speed at the end of the run.
  EXPECT_LT(std::abs(b.samples.back().target.u_mps),
            std::abs(a.samples.back().target.u_mps) - 0.05);
  EXPECT_THROW(LoadTest("O4", {"effects.term_target_x=\"2*nothing\""}), core::InputError);
}

TEST(GenericTerms, ModelsRefuseWhatTheyCannotApply) {
  const core::Scenario body = LoadTest("O4", {"effects.term_target_x=\"-1500*sgn_u\""});
  const core::Scenario contact = LoadTest("O4", {"effects.term_contact_normal=\"0.1*fn\""});
  EXPECT_NO_THROW(models::RequireCanRun(body, models::ModelKind::kSmac));
  EXPECT_THROW(models::RequireCanRun(contact, models::ModelKind::kSmac), core::InputError);
  EXPECT_THROW(models::RequireCanRun(body, models::ModelKind::kScene3d), core::InputError);
  const core::Scenario cornering = LoadTest("O4", {"effects.cornering_coefficient_per_rad=8"});
  EXPECT_THROW(models::RequireCanRun(cornering, models::ModelKind::kScene3d), core::InputError);
}

TEST(GenericTerms, LawPlacesTakeTheirOwnFeatures) {
  const auto tires = core::ParseTerms(core::TermPlace::kTargetTires, "-8*alpha*load", "t");
  ASSERT_EQ(tires.size(), 1u);
  EXPECT_EQ(core::TermFeatures()[tires[0].feature].name, "alpha*load");
  EXPECT_EQ(core::CoefficientUnit(core::TermPlace::kTargetTires, tires[0].feature), "1/(rad)");
  EXPECT_EQ(
      core::CoefficientUnit(core::TermPlace::kContactFriction, core::FindTermFeature("abs_vs")),
      "1/(m/s)");
  // A tire law is a law of the axle's slip; the axle's slip is no body force's feature.
  EXPECT_THROW(core::ParseTerms(core::TermPlace::kTargetTires, "2*fn", "t"), core::InputError);
  EXPECT_THROW(core::ParseTerms(core::TermPlace::kTargetX, "2*alpha", "t"), core::InputError);
  EXPECT_THROW(core::ParseTerms(core::TermPlace::kContactFriction, "2*sgn_u", "t"),
               core::InputError);
  const core::Scenario law = LoadTest("O4", {"effects.term_target_tires=\"-8*alpha*load\""});
  EXPECT_NO_THROW(models::RequireCanRun(law, models::ModelKind::kSmac));
  EXPECT_THROW(models::RequireCanRun(law, models::ModelKind::kScene3d), core::InputError);
  const core::Scenario friction = LoadTest("O4", {"effects.term_contact_friction=\"-0.3*abs_vs\""});
  EXPECT_THROW(models::RequireCanRun(friction, models::ModelKind::kSmac), core::InputError);
}

TEST(GenericTerms, EachDiscoveredPlaceIsAForceOrALawInDiagnosisJson) {
  // Issue 29's contract: "kind" is "law" on the tire and friction laws, "force" on every place
  // that adds a force or moment (x, y, yaw, normal, tangential, roll).
  int laws = 0;
  for (int p = 0; p < core::kTermPlaceCount; ++p) {
    const auto place = static_cast<core::TermPlace>(p);
    const std::string_view direction = core::PlaceDirection(place);
    const bool law = direction == "tires" || direction == "friction";
    laws += law ? 1 : 0;
    EXPECT_EQ(TermKind(place), law ? "law" : "force") << core::PlaceKey(place);
  }
  EXPECT_EQ(laws, 3);  // two tire laws and the contact's friction law
  DiagnosisResult r;
  Discovered d;
  d.kind = TermKind(core::TermPlace::kContactFriction);
  d.acts_on = "contact";
  d.direction = "friction";
  r.discovered.push_back(d);
  EXPECT_NE(report::DiagnosisJson(r).find("{\"kind\": \"law\", \"acts_on\": \"contact\""),
            std::string::npos);
}

TEST(GenericTerms, TireLawTermsAreTheCorneringTireTruth) {
  // The cornering-tire truth is the tire law -C*alpha*load on both vehicles: the same run.
  const core::Scenario truth = LoadTest("O4", {"effects.cornering_coefficient_per_rad=8"});
  const core::Scenario terms = LoadTest("O4", {"effects.term_bullet_tires=\"-8*alpha*load\"",
                                               "effects.term_target_tires=\"-8*alpha*load\""});
  const core::Trajectory a = models::Run(truth, models::ModelKind::kSpring);
  const core::Trajectory b = models::Run(terms, models::ModelKind::kSpring);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  constexpr double kSameRun_mps = 1e-12;  // one law, one code path: equal to round-off
  EXPECT_NEAR(a.samples.back().target.v_mps, b.samples.back().target.v_mps, kSameRun_mps);
  EXPECT_NEAR(a.samples.back().bullet.u_mps, b.samples.back().bullet.u_mps, kSameRun_mps);
  // A tire that yields lets the target slide sideways more than the gripping base tires do.
  const core::Trajectory base = models::Run(LoadTest("O4"), models::ModelKind::kSpring);
  double max_v = 0.0, max_v_base = 0.0;
  for (const core::Sample& s : a.samples) max_v = std::max(max_v, std::abs(s.target.v_mps));
  for (const core::Sample& s : base.samples)
    max_v_base = std::max(max_v_base, std::abs(s.target.v_mps));
  EXPECT_GT(max_v, max_v_base);
}

TEST(GenericTerms, AFrictionLawLowersTheSlidingForce) {
  // mu_slide times (1 - 0.5): the sliding tangential force halves while the contact slides.
  const core::Scenario base = LoadTest("O4");
  const core::Scenario half = LoadTest("O4", {"effects.term_contact_friction=\"-0.5*contact\""});
  const core::Trajectory a = models::Run(base, models::ModelKind::kSpring);
  const core::Trajectory b = models::Run(half, models::ModelKind::kSpring);
  double peak_a = 0.0, peak_b = 0.0;
  for (const core::Sample& s : a.samples)
    peak_a = std::max(peak_a, std::abs(s.contact.tangent_force_N));
  for (const core::Sample& s : b.samples)
    peak_b = std::max(peak_b, std::abs(s.contact.tangent_force_N));
  EXPECT_LT(peak_b, 0.8 * peak_a);  // the normal force changes too: not exactly one half
}

TEST(GenericTerms, RollMomentTermIsAStifferRollSpring) {
  // A roll moment -dK*phi on the target's body (term_target_roll) is a roll spring dK stiffer:
  // the same run as a ride frequency sqrt(1 + dK/K) times higher with the damping ratio lowered
  // by that factor (the roll damping C = 2 zeta omega m (b t_f^2 + a t_r^2) / (4 L) unchanged;
  // analytic/body_roll.h).
  const core::Scenario base = LoadTest("O4", {"effects.body_roll=true"});
  const analytic::BodyRollModel m =
      analytic::BodyRollModel::Of(base.target, base.suspension.ride[1], base.suspension, "target");
  constexpr double kStiffer = 0.2;  // dK / K
  const double factor = std::sqrt(1.0 + kStiffer);
  const core::Scenario term =
      LoadTest("O4", {"effects.body_roll=true",
                      "effects.term_target_roll=\"" +
                          std::to_string(-kStiffer * m.stiffness_Nm_per_rad) + "*phi\""});
  const core::Scenario spring =
      LoadTest("O4", {"effects.body_roll=true",
                      "suspension.target_ride_frequency_hz=" +
                          std::to_string(base.suspension.ride[1].frequency_hz * factor),
                      "suspension.target_damping_ratio=" +
                          std::to_string(base.suspension.ride[1].damping_ratio / factor)});
  const core::Trajectory a = models::Run(term, models::ModelKind::kSpring);
  const core::Trajectory b = models::Run(spring, models::ModelKind::kSpring);
  const core::Trajectory flat = models::Run(base, models::ModelKind::kSpring);
  double peak_a = 0.0, peak_b = 0.0, peak_base = 0.0;
  for (const core::Sample& s : a.samples) peak_a = std::max(peak_a, std::abs(s.target.roll_rad));
  for (const core::Sample& s : b.samples) peak_b = std::max(peak_b, std::abs(s.target.roll_rad));
  for (const core::Sample& s : flat.samples)
    peak_base = std::max(peak_base, std::abs(s.target.roll_rad));
  // The two runs differ by the 6-digit text of the keys and the adaptive steps: 1e-4 relative.
  constexpr double kSameRoll = 1e-4;
  EXPECT_NEAR(peak_a, peak_b, kSameRoll * peak_b);
  EXPECT_LT(peak_a, peak_base);  // a stiffer spring rolls less
}

TEST(GenericTerms, RollPlacesNeedBodyRollAndRollFeaturesAreZeroWithout) {
  // A roll moment on a body that cannot roll is refused, naming the key.
  const core::Scenario flat = LoadTest("O4", {"effects.term_target_roll=\"-1000*phi\""});
  EXPECT_THROW(models::Run(flat, models::ModelKind::kSpring), core::InputError);
  EXPECT_EQ(core::PlaceUnit(core::TermPlace::kBulletRoll), "N m");
  EXPECT_EQ(core::PlaceDirection(core::TermPlace::kTargetRoll), "roll");
  // Without body roll the roll features are zero along a run (so the screening skips them);
  // with it the target rolls and the contact height moves.
  const int phi = core::FindTermFeature("phi"), dh = core::FindTermFeature("dh");
  ASSERT_GE(phi, 0);
  ASSERT_GE(dh, 0);
  const core::Trajectory plane = models::Run(LoadTest("O4"), models::ModelKind::kSpring);
  const core::Trajectory rolled =
      models::Run(LoadTest("O4", {"effects.body_roll=true"}), models::ModelKind::kSpring);
  const auto along_plane = InputsAlong(plane), along_rolled = InputsAlong(rolled);
  EXPECT_EQ(MaxAbsFeature(along_plane, phi, core::TermPlace::kTargetY), 0.0);
  EXPECT_EQ(MaxAbsFeature(along_plane, dh, core::TermPlace::kContactNormal), 0.0);
  constexpr double kSomeRoll_rad = 0.01;  // O4 rolls the target by about 3 deg
  EXPECT_GT(MaxAbsFeature(along_rolled, phi, core::TermPlace::kTargetY), kSomeRoll_rad);
  EXPECT_GT(MaxAbsFeature(along_rolled, dh, core::TermPlace::kContactNormal), 0.0);
}

TEST(TruthEffects, BrakedTargetHoldsTheTargetBack) {
  const core::Scenario base = LoadTest("O4");
  const core::Scenario braked = LoadTest("O4", {"effects.braked_target_mu=0.3"});
  const core::Trajectory a = models::Run(base, models::ModelKind::kSpring);
  const core::Trajectory b = models::Run(braked, models::ModelKind::kSpring);
  // 0.3 g of braking against at most mu_slide*F_n of push: the target barely rolls.
  double max_u = 0.0;
  for (const core::Sample& s : b.samples) max_u = std::max(max_u, std::abs(s.target.u_mps));
  EXPECT_LT(max_u, 0.05);
  double max_u_free = 0.0;
  for (const core::Sample& s : a.samples)
    max_u_free = std::max(max_u_free, std::abs(s.target.u_mps));
  EXPECT_GT(max_u_free, 0.2);
}

TEST(TruthEffects, QuadraticDragIsATruthFeatureThatActsAsItsLaw) {
  // synth's quadratic_drag uses a truth feature: no place of the term library takes it (a scene
  // cannot name it, the discovery never offers it), and at first contact it decelerates the
  // bullet by c u0^2 / m beyond the base run.
  const int f = core::FindTermFeature("truth_u_abs_u");
  ASSERT_GE(f, 0);
  for (int p = 0; p < core::kTermPlaceCount; ++p) {
    EXPECT_FALSE(core::FeatureAllowed(static_cast<core::TermPlace>(p), f)) << p;
  }
  EXPECT_THROW(core::ParseTerms(core::TermPlace::kBulletX, "-100*truth_u_abs_u", "k"),
               core::InputError);
  const core::Scenario base = LoadTest("O4");
  SynthOptions o;
  o.effect = "quadratic_drag";
  o.params = {{"bullet_drag_N_s2_per_m2", 250.0}};
  const core::Scenario dragged = SynthScenario(base, o);
  const core::Trajectory a = models::Run(base, models::ModelKind::kSpring);
  const core::Trajectory b = models::Run(dragged, models::ModelKind::kSpring);
  ASSERT_GT(a.samples.size(), 2u);
  const double u0 = a.samples.front().bullet.u_mps;
  const double expected_mps2 = -250.0 * u0 * u0 / base.bullet.mass_kg;
  // At the first sample the contact force of both runs is the same (zero overlap); 1 % covers
  // the sample's own time step.
  const double extra_mps2 = b.samples.front().bullet.ax_mps2 - a.samples.front().bullet.ax_mps2;
  EXPECT_NEAR(extra_mps2, expected_mps2, 0.01 * std::abs(expected_mps2));
}

}  // namespace
}  // namespace sideswipe::diagnose
