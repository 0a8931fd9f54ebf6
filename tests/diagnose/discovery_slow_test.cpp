// Proof outside the library (docs/diagnosis.md): synthetic measured data from effects the
// diagnosis library does not hold (a braked target, tires with a cornering stiffness, a friction
// that grows with the sliding speed) and from the 3-D scene in suspension mode, each in O4 with a
// second case (M6, the same hidden effect) for the carry-over. For each: the library stage does
// not end "explained" with a wrong effect; its verdict is "unexplained"; discovery picks terms
// that act where the truth acts and brings the excess chi2 per sample (over its noise-only mean)
// down to at most half the library's. Noise-only data stay "explained" with nothing discovered,
// and two library effects together are still named.
#include <gtest/gtest.h>

#include <iostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario_loader.h"
#include "diagnose/diagnosis.h"
#include "diagnose/synthetic_data.h"
#include "models/model_run.h"

namespace sideswipe::diagnose {
namespace {

constexpr double kRequiredExcessShrink = 0.5;  // issue 12: chi2 - 1 down to at most half

struct TruthCase {
  std::string name;
  std::string effect;  ///< Truth effect of SynthOptions, or "" for a model truth.
  std::vector<std::pair<std::string, double>> params;
  std::vector<std::string> sets;  ///< Scene overrides of the data's model.
  models::ModelKind model = models::ModelKind::kSpring;
  std::set<std::string> places;  ///< "target x", "contact", "target y", ...: where the truth acts.
};

std::ostream& operator<<(std::ostream& out, const TruthCase& c) { return out << c.name; }

MeasuredCase MakeCase(const TruthCase& c, const std::string& test, std::uint64_t seed) {
  MeasuredCase m;
  const std::string path = std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/" + test + ".toml";
  const core::Scenario truth = core::LoadScenario(path, c.sets);
  m.scenario = core::LoadScenario(path);  // the diagnosis is told nothing of the truth
  SynthOptions o;
  o.effect = c.effect;
  o.params = c.params;
  o.seed = seed;
  if (c.model == models::ModelKind::kSpring) {
    m.series = core::ParseMeasuredCsv(MakeSyntheticCsv(truth, o), test + ".csv");
  } else {
    const core::Trajectory t = models::Run(truth, c.model);
    m.series = core::ParseMeasuredCsv(MeasuredCsvFromTrajectory(t, truth, o, "model truth"),
                                      test + ".csv");
  }
  return m;
}

bool ActsWhereTruthActs(const Discovered& d, const std::set<std::string>& places) {
  if (d.acts_on == "contact") return places.count("contact") > 0;
  return places.count(d.acts_on + " " + d.direction) > 0;
}

class OutsideLibrary : public ::testing::TestWithParam<TruthCase> {};

TEST_P(OutsideLibrary, UnexplainedByTheLibraryThenDiscovered) {
  const TruthCase& c = GetParam();
  const DiagnosisResult r = Diagnose(MakeCase(c, "O4", 101), {}, {MakeCase(c, "M6", 102)});
  std::cout << c.name << ": library " << r.library_verdict << " (";
  for (const std::string& e : r.library_effects) std::cout << e << " ";
  std::cout << "), chi2/sample " << r.chi2_per_sample_library << " -> " << r.chi2_per_sample
            << ", gap " << r.gap_before << " -> " << r.gap_library << " -> " << r.gap_after << ", "
            << r.seconds << " s; discovery: " << r.discovery.reason << "; "
            << r.discovery.carry_over << "\n";
  for (const Discovered& d : r.discovered) {
    std::cout << "  " << d.acts_on << " " << d.direction << ":";
    for (const DiscoveredTerm& t : d.terms) std::cout << " " << t.coefficient << "*" << t.name;
    std::cout << " -- " << d.interpretation << "\n";
  }
  EXPECT_EQ(r.library_verdict, "unexplained");
  ASSERT_FALSE(r.discovered.empty()) << r.discovery.reason;
  bool right_place = false;
  for (const Discovered& d : r.discovered)
    right_place = right_place || ActsWhereTruthActs(d, c.places);
  EXPECT_TRUE(right_place) << "no discovered term acts where the truth acts";
  const double null_mean = r.adequacy.chi2_null_mean;
  EXPECT_LE(r.chi2_per_sample - null_mean,
            kRequiredExcessShrink * (r.chi2_per_sample_library - null_mean));
  EXPECT_LT(r.gap_after, r.gap_library);
}

INSTANTIATE_TEST_SUITE_P(
    Truths, OutsideLibrary,
    ::testing::Values(TruthCase{"braked_target",
                                "braked_target",
                                {{"braked_target_mu", 0.1}},
                                {},
                                models::ModelKind::kSpring,
                                {"target x"}},
                      TruthCase{"cornering_tires",
                                "cornering_tires",
                                {{"cornering_coefficient_per_rad", 8.0}},
                                {},
                                models::ModelKind::kSpring,
                                {"bullet y", "bullet yaw", "target y", "target yaw", "bullet tires",
                                 "target tires"}},
                      TruthCase{"speed_friction",
                                "speed_friction",
                                {{"friction_speed_slope_s_per_m", -0.5}},
                                {},
                                models::ModelKind::kSpring,
                                {"contact"}}),
    [](const ::testing::TestParamInfo<TruthCase>& info) { return info.param.name; });

// Truths made after the discovery code was written (docs/diagnosis.md "Known limits"), of kinds
// it was not tuned on. braked_bullet failed last session (a force put on the target, the wrong
// vehicle) until the screen ranked its best candidates by a full run at their linear estimate and
// kept the best of each place (discovery.h).
INSTANTIATE_TEST_SUITE_P(Unseen, OutsideLibrary,
                         ::testing::Values(TruthCase{"bullet_drag",
                                                     "bullet_drag",
                                                     {{"bullet_drag_N_s_per_m", 400.0}},
                                                     {},
                                                     models::ModelKind::kSpring,
                                                     {"bullet x"}},
                                           TruthCase{"braked_bullet",
                                                     "braked_bullet",
                                                     {{"braked_bullet_mu", 0.08}},
                                                     {},
                                                     models::ModelKind::kSpring,
                                                     {"bullet x"}},
                                           TruthCase{"load_friction",
                                                     "load_friction",
                                                     {{"friction_load_slope_per_kN", -0.1}},
                                                     {},
                                                     models::ModelKind::kSpring,
                                                     {"contact"}},
                                           TruthCase{"quadratic_drag",
                                                     "quadratic_drag",
                                                     {{"bullet_drag_N_s2_per_m2", 250.0}},
                                                     {},
                                                     models::ModelKind::kSpring,
                                                     {"bullet x"}},
                                           TruthCase{"loading_friction",
                                                     "loading_friction",
                                                     {{"friction_loading_share", 0.4}},
                                                     {},
                                                     models::ModelKind::kSpring,
                                                     {"contact"}},
                                           TruthCase{"rebound_push",
                                                     "rebound_push",
                                                     {{"rebound_push_share", 0.5}},
                                                     {},
                                                     models::ModelKind::kSpring,
                                                     {"contact"}}),
                         [](const ::testing::TestParamInfo<TruthCase>& info) {
                           return info.param.name;
                         });

// Truths that act at the contact keep their discovered terms at the contact (issue 29 item 3):
// the carry-over test on M6 (diagnose/carry_over.h) rejects what the rule before it (a chi2 drop
// of ln n_eff on M6) let through. Measured 2026-12-22 with that comparison put back in place of
// JudgeCarryOver's (then this test fails): load friction kept a force on the bullet's x, -0.0171
// (m/s)^-1 fn*vs, beside its friction law and normal force; rebound push kept -0.0608 (m/s)^-1
// fn*vs on the bullet's x beside -0.472 fn*dd on the normal force (M6's chi2 falling 95.8 % and
// 80.5 % with the terms together). With the test every term acts at the contact: fn*d on the
// friction law and +201 N/(m/s) vs on the normal force, and -0.313 fn*sgn_vs on the normal force.
TEST(OutsideLibrary, ContactTruthsKeepNoForceOnAVehicle) {
  const std::vector<TruthCase> truths{{"load_friction",
                                       "load_friction",
                                       {{"friction_load_slope_per_kN", -0.1}},
                                       {},
                                       models::ModelKind::kSpring,
                                       {"contact"}},
                                      {"rebound_push",
                                       "rebound_push",
                                       {{"rebound_push_share", 0.5}},
                                       {},
                                       models::ModelKind::kSpring,
                                       {"contact"}}};
  for (const TruthCase& c : truths) {
    const DiagnosisResult r = Diagnose(MakeCase(c, "O4", 101), {}, {MakeCase(c, "M6", 102)});
    ASSERT_FALSE(r.discovered.empty()) << c.name << ": " << r.discovery.reason;
    for (const Discovered& d : r.discovered) {
      EXPECT_EQ(d.acts_on, "contact") << c.name << ": a term on the " << d.acts_on << " "
                                      << d.direction << "; " << r.discovery.carry_over;
    }
  }
}

/// The 3-D scene in suspension mode as the truth: its bodies roll, heave and pitch on their
/// suspensions, so it acts on both vehicles' lateral, yaw and roll motion and on the contact.
TruthCase Scene3dSuspensionTruth() {
  return {"scene3d_suspension",
          "",
          {},
          {"scene3d.mode=\"suspension\""},
          models::ModelKind::kScene3d,
          {"target y", "target yaw", "target roll", "bullet y", "bullet yaw", "bullet roll",
           "contact"}};
}

// The 3-D scene in suspension mode as the truth (docs/diagnosis.md "Known limits"): its bodies
// roll, heave and pitch on their suspensions. The library's body_roll is the effect that acts where
// the truth acts, and it leaves the data unexplained (measured 2026-12-21: chi2 per sample 2.94).
// With M6 as the carry-over case nothing is discovered, also with the roll features and roll-moment
// places (docs/diagnosis.md "Known limits"): the four terms that fit O4 (on the bullet; the best
// linear ones grow with its speed or its roll rate) do not predict M6, another bumper pair, with
// their coefficients fixed, so the carry-over rejects them (the test below carries over within
// the pair). What must hold is what is true: unexplained after the library and at the end, no
// library effect that acts elsewhere, and no discovered term that acts elsewhere.
TEST(OutsideLibrary, Scene3dSuspensionStaysUnexplainedWithoutAWrongEffect) {
  const TruthCase c = Scene3dSuspensionTruth();
  const DiagnosisResult r = Diagnose(MakeCase(c, "O4", 101), {}, {MakeCase(c, "M6", 102)});
  std::cout << c.name << ": library " << r.library_verdict << " (";
  for (const std::string& e : r.library_effects) std::cout << e << " ";
  std::cout << "), chi2/sample " << r.chi2_per_sample_library << " -> " << r.chi2_per_sample
            << ", gap " << r.gap_before << " -> " << r.gap_library << " -> " << r.gap_after
            << "; discovery: " << r.discovery.reason << "\n";
  EXPECT_EQ(r.library_verdict, "unexplained");
  EXPECT_EQ(r.verdict, "unexplained");
  // Effects that act where a rolling, heaving 3-D body acts: its roll and its wheel loads.
  const std::set<std::string> rolling{"body_roll", "sprung_mass_compliance"};
  for (const std::string& e : r.library_effects) EXPECT_TRUE(rolling.count(e)) << e;
  for (const Discovered& d : r.discovered) {
    EXPECT_TRUE(ActsWhereTruthActs(d, c.places)) << d.acts_on << " " << d.direction;
  }
}

// The same 3-D truth with the carry-over case of the same bumper pair at another speed (O6: the
// original corner on the target's left side at 9.5 km/h). What the library's body_roll leaves is
// mostly the bullet's front axle sliding from common velocity on (0.8 s) at a limit the 3-D bodies
// change (the door, tilted by the target's roll, pushes the striking corner up; the bullet pitches)
// and the roll that the tilted share of the normal force takes off the target. Their size follows
// the striking corner's place on the bullet (its lever to the front axle and to the roll axis),
// which M6's modified corner (0.20 m forward and outboard, the other side) changes, so terms with
// fixed coefficients can carry over within the pair only, as the series fits what belongs to a
// bumper pair once per pair (docs/diagnosis.md "Known limits"). Measured 2026-12-21: chi2 per
// sample 2.94 -> 1.49, a lateral force on the bullet and a roll moment on it.
TEST(OutsideLibrary, Scene3dSuspensionCarriesOverWithinTheBumperPair) {
  const TruthCase c = Scene3dSuspensionTruth();
  const DiagnosisResult r = Diagnose(MakeCase(c, "O4", 101), {}, {MakeCase(c, "O6", 102)});
  std::cout << c.name << " (carry-over O6): library " << r.library_verdict << ", chi2/sample "
            << r.chi2_per_sample_library << " -> " << r.chi2_per_sample << ", gap " << r.gap_before
            << " -> " << r.gap_library << " -> " << r.gap_after << "; " << r.discovery.carry_over
            << "\n";
  for (const Discovered& d : r.discovered) {
    std::cout << "  " << d.acts_on << " " << d.direction << ":";
    for (const DiscoveredTerm& t : d.terms) std::cout << " " << t.coefficient << "*" << t.name;
    std::cout << " -- " << d.interpretation << "\n";
  }
  EXPECT_EQ(r.library_verdict, "unexplained");
  ASSERT_FALSE(r.discovered.empty()) << r.discovery.reason;
  for (const Discovered& d : r.discovered) {
    EXPECT_TRUE(ActsWhereTruthActs(d, c.places)) << d.acts_on << " " << d.direction;
  }
  const double null_mean = r.adequacy.chi2_null_mean;
  EXPECT_LE(r.chi2_per_sample - null_mean,
            kRequiredExcessShrink * (r.chi2_per_sample_library - null_mean));
  EXPECT_LT(r.gap_after, r.gap_library);
}

TEST(OutsideLibrary, NoiseOnlyStaysExplainedWithNothingDiscovered) {
  // Ten noise-only cases: the verdict allows about 5 % false alarms, so at most 2 of 10 may be
  // called unexplained (probability 1 % at a 5 % rate); none may name an effect or discover a term.
  const TruthCase none{"none", "", {}, {}, models::ModelKind::kSpring, {}};
  int unexplained = 0;
  for (std::uint64_t seed = 211; seed < 221; ++seed) {
    const DiagnosisResult r = Diagnose(MakeCase(none, seed % 2 ? "O4" : "M6", seed));
    unexplained += r.verdict == "explained" ? 0 : 1;
    EXPECT_EQ(r.effect, "none") << seed;
    EXPECT_TRUE(r.discovered.empty()) << seed << ": " << r.discovery.reason;
    EXPECT_EQ(r.verdict, r.library_verdict);
  }
  EXPECT_LE(unexplained, 2);
}

TEST(OutsideLibrary, TwoLibraryEffectsTogetherAreNamed) {
  MeasuredCase m;
  m.scenario = core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/O4.toml");
  core::Scenario truth = m.scenario;
  truth.effects.contact_damping_N_s_per_m = 2000.0;
  truth.effects.rolling_resistance_c_rr = 0.02;
  SynthOptions o;
  o.seed = 301;
  m.series = core::ParseMeasuredCsv(MakeSyntheticCsv(truth, o), "two.csv");
  const DiagnosisResult r = Diagnose(m);
  const std::set<std::string> named(r.effects.begin(), r.effects.end());
  EXPECT_TRUE(named.count("contact_damping")) << "effects named: " << r.effects.size();
  EXPECT_TRUE(named.count("rolling_resistance"));
  // The second effect is fitted with the first's parameters held, so the verdict may stay
  // "unexplained" (printed, not required).
  std::cout << "two effects: verdict " << r.verdict << " (" << r.adequacy.reason << ")\n";
}

}  // namespace
}  // namespace sideswipe::diagnose
