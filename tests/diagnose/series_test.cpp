// The series diagnosis (src/diagnose/series.h) on what it must refuse, and its small parts: the
// chi2 quantile of the verdict, the bumper-pair key, the synthetic scalars, the tie rule of the
// candidates and the stability rule of the selection (stable when the re-runs agree, undecided
// when they part; a clear effect on small budgets is stable); and the command line
// `diagnose --series`, whose bad input must exit 2 naming what is wrong.
#include "diagnose/series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "../cli/cli_test_fixture.h"
#include "../shipped_scenes.h"
#include "core/errors.h"
#include "core/units.h"
#include "diagnose/effect_library.h"
#include "diagnose/series_limits.h"
#include "diagnose/series_synthetic.h"
#include "report/series_markdown.h"

namespace sideswipe::diagnose {
namespace {

using sideswipe::testing::LoadTest;

TEST(SeriesParts, Chi2QuantileMatchesTables) {
  // Tabulated 95 % points of chi2: 18.307 (10 dof), 43.773 (30 dof), 124.342 (100 dof). The
  // Wilson-Hilferty approximation is within 0.2 % from 10 dof up.
  EXPECT_NEAR(Chi2Quantile95(10.0), 18.307, 0.002 * 18.307);
  EXPECT_NEAR(Chi2Quantile95(30.0), 43.773, 0.002 * 43.773);
  EXPECT_NEAR(Chi2Quantile95(100.0), 124.342, 0.002 * 124.342);
  EXPECT_EQ(Chi2Quantile95(0.0), 0.0);
}

TEST(SeriesParts, BumperPairsOfThePaperSeries) {
  // The M tests share the modified corner on the right side, the O tests the original corner on
  // the left side: two pairs.
  EXPECT_EQ(BumperPairKey(LoadTest("M2")), BumperPairKey(LoadTest("M6")));
  EXPECT_EQ(BumperPairKey(LoadTest("O2")), BumperPairKey(LoadTest("O6")));
  EXPECT_NE(BumperPairKey(LoadTest("M4")), BumperPairKey(LoadTest("O4")));
}

TEST(SeriesParts, SyntheticScalarsWithoutNoiseAreTheTruthsValues) {
  const core::Scenario nominal = LoadTest("O4");
  core::Scenario truth = nominal;
  truth.impact.approach_speed_mps += 0.3 * core::units::kKph_mps;
  const core::Scenario exact = WithSyntheticScalars(nominal, truth, 1, 0.0);
  const core::Scenario noisy = WithSyntheticScalars(nominal, truth, 1, 1.0);
  ASSERT_TRUE(exact.measured.delta_v_mps && exact.measured.damage_length_m);
  // A faster bullet: more delta-V than the base model at the nominal speed gives (Table 3's
  // O4 is 3.4 km/h measured; the model's is about 2.7 km/h at 6.4 km/h).
  EXPECT_GT(*exact.measured.delta_v_mps, 2.0 * core::units::kKph_mps);
  EXPECT_FALSE(exact.measured.bullet_fx_N.has_value());
  // The noise is of the size of the uncertainties: a few sigma at most.
  EXPECT_LT(std::abs(*noisy.measured.delta_v_mps - *exact.measured.delta_v_mps),
            5.0 * 0.3 * core::units::kKph_mps);
  EXPECT_NE(*noisy.measured.delta_v_mps, *exact.measured.delta_v_mps);
  // The scene keeps its nominal speed: the diagnosis is not told the truth.
  EXPECT_EQ(exact.impact.approach_speed_mps, nominal.impact.approach_speed_mps);
}

TEST(SeriesParts, GenericTermNamesAreSceneKeyAndFeature) {
  // The name a series gives a generic term is its [effects] key and its feature, so that a reader
  // can write it into a scene (core/generic_terms.h).
  const int f = core::FindTermFeature("fn*vs");
  ASSERT_GE(f, 0);
  EXPECT_EQ(GenericTermName({core::TermPlace::kContactTangential, f, 1.0}),
            "term_contact_tangential:fn*vs");
  EXPECT_EQ(GenericTermName({core::TermPlace::kTargetX, core::FindTermFeature("sgn_u"), -2.0}),
            "term_target_x:sgn_u");
}

TEST(SeriesDiscovery, ScreeningRanksTermsByALinearisedDropNoLargerThanTheChi2) {
  // Two tests, discovery only, one round with a tiny budget: the screening must rank the generic
  // terms by their linearised chi2 drop, best first; a drop is the squared projection of the
  // residual on one column, so it can be neither negative nor larger than the model's chi2 (the
  // residual's squared norm) -- beyond round-off of 1e-9 relative.
  SeriesOptions o;
  o.terms = {kDiscoveryTerms};
  o.max_rounds = 1;
  o.fit_evaluations = 30;
  o.heldout_evaluations = 10;
  o.parallel = false;
  MeasuredCase a{LoadTest("O2"), std::nullopt}, b{LoadTest("O4"), std::nullopt};
  const SeriesResult r = DiagnoseSeries({a, b}, o);
  ASSERT_FALSE(r.screened.empty());
  for (std::size_t i = 0; i < r.screened.size(); ++i) {
    EXPECT_GE(r.screened[i].delta_chi2, 0.0) << r.screened[i].term;
    EXPECT_LE(r.screened[i].delta_chi2, r.chi2_base * (1.0 + 1e-9)) << r.screened[i].term;
    if (i > 0) {
      EXPECT_LE(r.screened[i].delta_chi2, r.screened[i - 1].delta_chi2);
    }
    EXPECT_EQ(r.screened[i].term.rfind("term_", 0), 0u) << r.screened[i].term;
  }
  // The best screened terms were candidates of the round, fitted in full.
  int generic_candidates = 0;
  for (const SeriesCandidate& c : r.candidates) {
    if (c.term.rfind("term_", 0) == 0) ++generic_candidates;
  }
  EXPECT_EQ(generic_candidates, kSeriesScreenedCandidates);
}

/// A test of one bumper pair with the given measured scalars (SI) and nominal speed.
SeriesTestResult LimitTest(const std::string& pair, double speed_kph, double ax, double dv,
                           double duration_s, double bound_mps) {
  SeriesTestResult t;
  t.pair = pair;
  t.speed_nominal_kph = speed_kph;
  t.bound_nominal_mps = bound_mps;
  for (const auto& [name, value] :
       {std::pair<std::string, double>{"peak_ax", ax}, {"delta_v", dv}, {"duration", duration_s}}) {
    SeriesQuantityRow row;
    row.quantity.name = name;
    row.quantity.measured = value;
    row.quantity.uncertainty = 1.0;
    t.rows.push_back(row);
  }
  return t;
}

double FloorOf(const std::vector<SeriesLimit>& limits, const std::string& q) {
  for (const SeriesLimit& l : limits) {
    if (l.quantity == q) return l.floor_mae;
  }
  ADD_FAILURE() << "no limit for " << q;
  return -1.0;
}

TEST(SeriesLimits, FloorsOfAModelThatScalesWithSpeed) {
  // Pair A: a_x exactly proportional to speed (1 and 2 at 1 and 2 km/h), one duration, delta-V
  // at its bound: every floor 0 there. Pair B: a_x 1 and 3 at 1 and 2 km/h; the best constant
  // meets one test: c = 1 leaves |2 - 3| / 3 = 1/3, c = 1.5 leaves 0.5, so 1/3, or 1/12 over the
  // four tests. Durations 1 and 1.5 s: at c = 1 s the second is off by 0.5 / 1.5 = 1/3, at
  // c = 1.5 s the first by 0.5: 1/12 again. Delta-V 1.2 against a
  // bound of 1 in pair B's first test: 0.2 / 1.2 above it whatever the share (at most 1), so
  // 1/24 over the four. Exact but for round-off (1e-12).
  const std::vector<SeriesTestResult> tests = {
      LimitTest("A", 1.0, 1.0, 1.0, 1.0, 1.0), LimitTest("A", 2.0, 2.0, 1.0, 1.0, 1.0),
      LimitTest("B", 1.0, 1.0, 1.2, 1.0, 1.0), LimitTest("B", 2.0, 3.0, 2.0, 1.5, 2.0)};
  const std::vector<SeriesLimit> limits = ScalingLimits(tests);
  EXPECT_NEAR(FloorOf(limits, "peak_ax"), (1.0 / 3.0) / 4.0, 1e-12);
  EXPECT_NEAR(FloorOf(limits, "duration"), (1.0 / 3.0) / 4.0, 1e-12);
  EXPECT_NEAR(FloorOf(limits, "delta_v (bound)"), (0.2 / 1.2) / 4.0, 1e-12);
  // Pair B's delta-V share is capped at the whole bound: c = 1 leaves only the first test's 1/6.
  EXPECT_NEAR(FloorOf(limits, "delta_v"), (0.2 / 1.2) / 4.0, 1e-12);
}

TEST(SeriesRefusal, TwoModelsOfTheBodysGiveAreNotFittedTogether) {
  // body_roll and sprung_mass_compliance are refused together (models::RequireCanRun): once one
  // is in the model, the other must be listed "refused: ..." naming the key, and not fitted.
  SeriesOptions o;
  o.terms = {"sprung_mass_compliance", "body_roll"};
  o.max_rounds = 2;
  o.fit_evaluations = 40;
  o.heldout_evaluations = 10;
  o.parallel = false;
  o.stability_runs = 0;  // the refusal is of one run; SeriesStability checks the re-runs
  MeasuredCase a{LoadTest("O2"), std::nullopt}, b{LoadTest("O4"), std::nullopt};
  const SeriesResult r = DiagnoseSeries({a, b}, o);
  ASSERT_EQ(r.terms.size(), 1u) << "round 1 added no body term on O2 and O4";
  const std::string other =
      r.terms.front() == "body_roll" ? "sprung_mass_compliance" : std::string("body_roll");
  bool seen = false;
  for (const SeriesCandidate& c : r.candidates) {
    if (c.round != 2 || c.term != other) continue;
    seen = true;
    EXPECT_EQ(c.verdict.rfind("refused: ", 0), 0u) << c.verdict;
    EXPECT_NE(c.refused.find("sprung_frequency_hz"), std::string::npos) << c.refused;
    EXPECT_EQ(c.chi2, 0.0);
    EXPECT_TRUE(c.shared.empty());
    EXPECT_FALSE(c.justified);
  }
  EXPECT_TRUE(seen);
}

SeriesCandidate Fitted(const std::string& term, double delta_bic, int free_parameters) {
  SeriesCandidate c;
  c.term = term;
  c.delta_bic = delta_bic;
  c.free_parameters = free_parameters;
  return c;
}

TEST(SeriesSelectionRule, DbicTiesGoToFewerParametersThenToTheListOrder) {
  // A dBIC difference below kSeriesBicTie is no evidence: round-off in the fits must not decide.
  // Inside the tie, the term of fewer free parameters is checked first; among equals the earlier
  // in the term list; outside it the lower dBIC; a dBIC above -6 is never checked.
  const double kRoundOff = 1e-6;  // a fit's change under a 2e-7 change of an input (well above)
  const std::vector<SeriesCandidate> c = {
      Fitted("body_roll", -228.7, 13),
      Fitted("sprung_mass_compliance", -228.7 - kRoundOff, 13),
      Fitted("contact_damping", -228.7 + 0.5 * kSeriesBicTie, 12),
      Fitted("k_per_test", -240.0, 16),
      Fitted("rolling_resistance", -3.0, 12),
  };
  const std::vector<std::size_t> order = SeriesCheckOrder(c);
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(c[order[0]].term, "k_per_test");       // 11 below the rest: not a tie
  EXPECT_EQ(c[order[1]].term, "contact_damping");  // tied, one parameter fewer
  EXPECT_EQ(c[order[2]].term, "body_roll");        // tied, equal parameters, earlier in the list
  EXPECT_EQ(c[order[3]].term, "sprung_mass_compliance");
  // The round-off the other way round gives the same order.
  std::vector<SeriesCandidate> flipped = c;
  flipped[1].delta_bic = -228.7 + kRoundOff;
  const std::vector<std::size_t> again = SeriesCheckOrder(flipped);
  ASSERT_EQ(again.size(), order.size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(again[i], order[i]) << i;
}

SeriesStabilityRun MadeRun(const std::string& perturbation, const std::vector<std::string>& terms,
                           double chi2_final) {
  SeriesStabilityRun run;
  run.perturbation = perturbation;
  run.terms = terms;
  run.chi2_final = chi2_final;
  return run;
}

TEST(SeriesStability, RunsThatAgreeAreStableRunsThatPartAreUndecided) {
  // The stability rule on constructed runs: six runs of one selection are "stable"; one run of
  // the six whose round-2 term differs (a tie the perturbations break both ways) makes the
  // selection "undecided", with both selections listed, every run under the one it gave, and
  // the round-1 term as the common first term.
  SeriesResult r;
  SummariseStability(r);
  EXPECT_EQ(r.selection, "not checked") << "no stability runs";
  const std::vector<std::string> a = {"body_roll", "term_bullet_x:d"};
  const std::vector<std::string> b = {"body_roll", "term_bullet_x:dh"};
  for (const char* label :
       {"as given", "start seed 1", "start seed 2", "inputs 1", "inputs 2", "other start order"}) {
    r.stability.push_back(MadeRun(label, a, 69.9));
  }
  SummariseStability(r);
  EXPECT_EQ(r.selection, "stable");
  ASSERT_EQ(r.selection_candidates.size(), 1u);
  EXPECT_EQ(r.selection_candidates.front().terms, a);
  EXPECT_EQ(r.selection_candidates.front().runs.size(), 6u);
  EXPECT_EQ(r.selection_common_terms, a);

  r.stability[4] = MadeRun("inputs 2", b, 100.3);
  SummariseStability(r);
  EXPECT_EQ(r.selection, "undecided");
  ASSERT_EQ(r.selection_candidates.size(), 2u);
  EXPECT_EQ(r.selection_candidates[0].terms, a);  // the reported run's selection first
  EXPECT_EQ(r.selection_candidates[0].runs.size(), 5u);
  EXPECT_EQ(r.selection_candidates[1].terms, b);
  EXPECT_EQ(r.selection_candidates[1].runs, std::vector<std::string>{"inputs 2"});
  EXPECT_EQ(r.selection_candidates[1].chi2_final, 100.3);
  EXPECT_EQ(r.selection_common_terms, std::vector<std::string>{"body_roll"});

  // A run that adds nothing: the runs share no first term.
  r.stability[2] = MadeRun("start seed 2", {}, 395.0);
  SummariseStability(r);
  EXPECT_EQ(r.selection, "undecided");
  EXPECT_EQ(r.selection_candidates.size(), 3u);
  EXPECT_TRUE(r.selection_common_terms.empty());
}

// Two tests of one bumper pair made from a truth with a body on its wheels far above the noise
// (sprung_mass_compliance at 1 Hz, zeta 0.15: it changes peak a_y and the duration by many
// sigma), the true k and speeds off the nominal ones.
std::vector<MeasuredCase> ClearBodyCompliance() {
  constexpr double kTruthFs_hz = 1.0;
  constexpr double kTruthZeta = 0.15;
  constexpr double kTruthK_lbf_per_in = 125.0;
  const std::vector<std::pair<std::string, double>> tests = {{"O2", 0.2}, {"O4", -0.2}};
  std::vector<MeasuredCase> cases;
  std::uint64_t seed = 4200;
  for (const auto& [id, offset_kph] : tests) {
    const core::Scenario nominal = LoadTest(id);
    core::Scenario truth = nominal;
    ApplyEffect(truth, "sprung_mass_compliance", {kTruthFs_hz, kTruthZeta});
    SetStiffness(truth, kTruthK_lbf_per_in * core::units::kLbfPerIn_N_per_m);
    truth.impact.approach_speed_mps += offset_kph * core::units::kKph_mps;
    cases.push_back({WithSyntheticScalars(nominal, truth, seed++), std::nullopt});
  }
  return cases;
}

TEST(SeriesStability, AClearEffectIsStableOnEveryRerun) {
  // Small budgets, one round, the true effect and a wrong one open: the reported run and its
  // five perturbations (two start seeds, inputs x (1 + 1e-9 u) with two seeds, the other start
  // order) must each name the true effect, so the selection is "stable".
  SeriesOptions o;
  o.terms = {"sprung_mass_compliance", "contact_damping"};
  o.max_rounds = 1;
  o.fit_evaluations = 40;
  o.heldout_evaluations = 10;
  o.parallel = false;
  const SeriesResult r = DiagnoseSeries(ClearBodyCompliance(), o);
  auto describe = [&r] {
    std::string out;
    for (const SeriesStabilityRun& s : r.stability) {
      out += "\n  " + s.perturbation + ":";
      for (const std::string& t : s.terms) out += " " + t;
    }
    return out;
  };
  ASSERT_EQ(r.stability.size(), static_cast<std::size_t>(1 + kSeriesStabilityRuns));
  EXPECT_EQ(r.stability.front().perturbation, "as given");
  EXPECT_EQ(r.stability.front().terms, r.terms);
  EXPECT_EQ(r.terms, std::vector<std::string>{"sprung_mass_compliance"}) << describe();
  EXPECT_EQ(r.selection, "stable") << describe();
  ASSERT_EQ(r.selection_candidates.size(), 1u) << describe();
  EXPECT_EQ(r.selection_candidates.front().runs.size(), r.stability.size());
  EXPECT_EQ(r.selection_common_terms, r.terms);
  EXPECT_GT(r.stability_model_runs, 0);
  EXPECT_GT(r.stability_seconds, 0.0);

  // The report says which, and lists every selection when they part (here: one run's changed).
  EXPECT_NE(report::SeriesMarkdown(r, "##", nullptr).find("**Selection stable:**"),
            std::string::npos);
  SeriesResult parted = r;
  parted.stability.back().terms = {"contact_damping"};
  SummariseStability(parted);
  const std::string md = report::SeriesMarkdown(parted, "##", nullptr);
  EXPECT_NE(md.find("**Selection undecided:**"), std::string::npos);
  EXPECT_NE(md.find("| `sprung_mass_compliance` |"), std::string::npos);
  EXPECT_NE(md.find("| `contact_damping` |"), std::string::npos);

  o.stability_runs = kSeriesStabilityRuns + 1;
  EXPECT_THROW(DiagnoseSeries(ClearBodyCompliance(), o), core::InputError);
}

TEST(SeriesStability, InputPerturbationIsRoundOffNotNoise) {
  // The stability runs' inputs move by 1e-9 relative: far below any measurement's uncertainty.
  // With no term open, the fitted base model's chi2 moves by no more than the fit's own tie.
  SeriesOptions o;
  o.terms = {"contact_damping"};
  o.max_rounds = 1;
  o.fit_evaluations = 40;
  o.heldout_evaluations = 10;
  o.parallel = false;
  o.stability_runs = 0;
  MeasuredCase a{LoadTest("O2"), std::nullopt}, b{LoadTest("O4"), std::nullopt};
  const SeriesResult given = DiagnoseSeries({a, b}, o);
  o.input_seed = 7;
  const SeriesResult nudged = DiagnoseSeries({a, b}, o);
  const double kFitTie = 1.0;  // series.cpp kFitTieChi2
  EXPECT_NEAR(nudged.chi2_base, given.chi2_base, kFitTie);
  EXPECT_NE(nudged.tests.front().speed_nominal_kph, given.tests.front().speed_nominal_kph);
  EXPECT_NEAR(nudged.tests.front().speed_nominal_kph, given.tests.front().speed_nominal_kph,
              2e-9 * given.tests.front().speed_nominal_kph);
}

TEST(SeriesInput, OneCaseIsRefused) {
  MeasuredCase c{LoadTest("O3"), std::nullopt};
  EXPECT_THROW(DiagnoseSeries({c}), core::InputError);
}

TEST(SeriesInput, UnknownTermIsRefused) {
  SeriesOptions o;
  o.terms = {"snagging"};
  MeasuredCase a{LoadTest("O3"), std::nullopt}, b{LoadTest("O4"), std::nullopt};
  try {
    DiagnoseSeries({a, b}, o);
    FAIL() << "an unknown term was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("snagging"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(kDiscoveryTerms), std::string::npos) << e.what();
  }
}

class SeriesCli : public sideswipe::testing::CliTest {};

TEST_F(SeriesCli, OneSceneExitsTwo) {
  EXPECT_EQ(Run("diagnose --series " + ShippedScene("O3") + " --out '" + dir_.string() + "/s'"), 2);
  EXPECT_NE(err_.find("at least two scenes"), std::string::npos) << err_;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "s" / "series.json"));
}

TEST_F(SeriesCli, MeasuredCountMismatchExitsTwo) {
  EXPECT_EQ(Run("diagnose --series " + ShippedScene("O3") + " " + ShippedScene("O4") +
                " --measured a.csv --out '" + dir_.string() + "/s'"),
            2);
  EXPECT_NE(err_.find("--measured"), std::string::npos) << err_;
  EXPECT_NE(err_.find("1 files for 2 scenes"), std::string::npos) << err_;
}

TEST_F(SeriesCli, SeveralScenesWithoutSeriesExitTwo) {
  EXPECT_EQ(Run("diagnose " + ShippedScene("O3") + " " + ShippedScene("O4")), 2);
  EXPECT_NE(err_.find("--series"), std::string::npos) << err_;
}

TEST_F(SeriesCli, StabilityRunsOutsideZeroToFiveExitTwoBeforeAnyWork) {
  // Both commands that run the series take a stability run count of 0 to 5 and refuse another
  // before loading a scene or writing a folder.
  EXPECT_EQ(Run("diagnose --series " + ShippedScene("O3") + " " + ShippedScene("O4") +
                " --stability-runs 6 --out '" + dir_.string() + "/s'"),
            2);
  EXPECT_NE(err_.find("--stability-runs"), std::string::npos) << err_;
  EXPECT_NE(err_.find("0 to 5"), std::string::npos) << err_;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "s"));
  EXPECT_EQ(Run("reproduce --series-stability-runs -1 --data '" + dir_.string() + "/none' --out '" +
                dir_.string() + "/r'"),
            2);
  EXPECT_NE(err_.find("--series-stability-runs"), std::string::npos) << err_;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "r"));
}

}  // namespace
}  // namespace sideswipe::diagnose
