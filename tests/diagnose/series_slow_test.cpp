// Proof of the series diagnosis (src/diagnose/series.h) on a synthetic series: the seven staged
// tests made measured-like from known parameters (series_synthetic.h): one body-on-wheels
// compliance shared by every test, a stiffness per bumper pair unlike the scenes' own, true
// closing speeds off the nominal ones by up to 0.6 sigma, and Gaussian noise of the Table 3
// uncertainties on the five scalars. The diagnosis, told only the nominal scenes and scalars, must
// name the shared effect, recover its frequency, call the series explained, and predict each
// held-out test within the noise; with discovery among the terms it must discover nothing (the
// truth is a library effect). A second series has a truth outside the library, a braked target
// (core::EffectsParams::braked_target_mu): discovery, with one coefficient for the seven tests,
// must find a term on the target's x and explain the series.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "../shipped_scenes.h"
#include "core/units.h"
#include "diagnose/effect_library.h"
#include "diagnose/series.h"
#include "diagnose/series_synthetic.h"

namespace sideswipe::diagnose {
namespace {

constexpr double kTruthFs_hz = 1.0;
constexpr double kTruthZeta = 0.15;
constexpr double kTruthKM_lbf_per_in = 150.0;  // modified corner, series M
constexpr double kTruthKO_lbf_per_in = 125.0;  // original corner, series O
// True minus nominal closing speed per test, km/h (within 0.6 sigma of the 0.5 km/h prior).
constexpr double kSpeedOffsets_kph[] = {0.2, -0.3, 0.1, 0.3, -0.1, 0.0, -0.2};
// Five scalars per test pin the frequency only through the sizes of peak a_y, duration and
// delta-V, and it trades off against the damping ratio along a valley: the seed used here gives
// 1.27 Hz for the true 1.0 Hz. A fit caught in the wrong valley (the stiff-body minimum near
// 2.5 Hz that a grid without stiffness factors fell into) is far outside 35 %.
constexpr double kFsTolerance = 0.35;
// A held-out test is predicted at its nominal speed with the others' fit: its five z values carry
// the noise (1 sigma), the speed offset (up to 0.6 sigma on delta-V and damage) and the fit's own
// uncertainty; a missed effect gives 4 and more. Why not 2.0 (issue 29 asked for it back): with
// every fold refitted from several starts (docs/diagnosis.md "A stable series selection") O6 still
// predicts at RMS z 2.05 (2.03 from one start on 2026-12-21), so the fold's fit path is not the
// cause. The seven held-out RMS z of that run (0.84 1.35 1.53 1.05 0.58 0.92 2.05) have a mean z^2
// of 1.63, not 1: the prediction's own spread adds 0.63 to the noise's variance. Five z of
// variance 1.63 pass RMS 2.0 (sum z^2 20, 12.3 in units of 1.63) with probability 0.969 each,
// all seven with 0.80: a limit of 2.0 fails one correct run in five. The limit for one false
// failure in 100 runs of seven tests (0.14 % each: chi2 19.7 for 5 dof) is sqrt(19.7 * 1.63 / 5)
// = 2.53: 2.5.
constexpr double kHeldOutRmsZ = 2.5;

const SeriesResult& Result() {
  static const SeriesResult r = [] {
    std::vector<MeasuredCase> cases;
    for (std::size_t i = 0; i < testing::kStagedTests.size(); ++i) {
      const core::Scenario nominal = testing::LoadTest(testing::kStagedTests[i]);
      core::Scenario truth = nominal;
      ApplyEffect(truth, "sprung_mass_compliance", {kTruthFs_hz, kTruthZeta});
      const bool m = nominal.id.front() == 'M';
      SetStiffness(
          truth, (m ? kTruthKM_lbf_per_in : kTruthKO_lbf_per_in) * core::units::kLbfPerIn_N_per_m);
      truth.impact.approach_speed_mps += kSpeedOffsets_kph[i] * core::units::kKph_mps;
      cases.push_back({WithSyntheticScalars(nominal, truth, 4100 + i), std::nullopt});
    }
    SeriesOptions o;
    o.terms = {kPerTestStiffness, "contact_damping", "sprung_mass_compliance", kDiscoveryTerms};
    o.max_rounds = 2;
    // One search: five stability runs would make each of the three tests below six searches
    // (about 8 min each on 2 shared cores); SeriesStability in series_test.cpp checks that a
    // clear effect is found on every stability run.
    o.stability_runs = 0;
    return DiagnoseSeries(cases, o);
  }();
  return r;
}

TEST(SeriesSynthetic, NamesTheSharedEffect) {
  const SeriesResult& r = Result();
  ASSERT_FALSE(r.terms.empty()) << "nothing added";
  EXPECT_EQ(r.terms.front(), "sprung_mass_compliance");
  for (const std::string& t : r.terms) {
    EXPECT_NE(t, "contact_damping") << "an effect the truth does not have was added";
  }
  EXPECT_EQ(r.verdict, "explained") << "chi2 " << r.chi2_final << " limit " << r.chi2_limit;
  EXPECT_TRUE(r.discovered.empty()) << "a generic term was discovered on a library truth";
}

TEST(SeriesSynthetic, RecoversTheSharedFrequency) {
  const SeriesResult& r = Result();
  double fs = 0.0;
  for (const SeriesParameter& p : r.parameters) {
    if (p.name == "fs_hz") {
      EXPECT_EQ(p.scope, "series");
      fs = p.value;
    }
  }
  EXPECT_NEAR(fs, kTruthFs_hz, kFsTolerance * kTruthFs_hz);
}

TEST(SeriesSynthetic, LeaveOneOutPredictsWithinTheNoise) {
  const SeriesResult& r = Result();
  ASSERT_EQ(r.tests.size(), testing::kStagedTests.size());
  for (const SeriesTestResult& t : r.tests) {
    double sum = 0.0;
    int n = 0;
    for (const SeriesQuantityRow& row : t.rows) {
      if (!row.predicted_valid) continue;
      const double z = (row.predicted - row.quantity.measured) / row.quantity.uncertainty;
      sum += z * z;
      ++n;
    }
    ASSERT_GT(n, 0);
    std::cout << "held-out RMS z " << t.id << " " << std::sqrt(sum / n) << " (z:";
    for (const SeriesQuantityRow& row : t.rows) {
      if (row.predicted_valid) {
        std::cout << " " << row.quantity.name << " "
                  << (row.predicted - row.quantity.measured) / row.quantity.uncertainty;
      }
    }
    std::cout << ")\n";
    EXPECT_LT(std::sqrt(sum / n), kHeldOutRmsZ) << t.id;
  }
  // And far better than the base model without the effect predicts them.
  EXPECT_LT(r.loo_final, 0.5 * r.loo_base);
}

// The braked target: mu_b 0.06 (a Coulomb force of 6 % of the target's weight against its motion),
// the seven tests' k and speeds as above, no library effect.
constexpr double kTruthBrakeMu = 0.06;

const SeriesResult& BrakedResult() {
  static const SeriesResult r = [] {
    std::vector<MeasuredCase> cases;
    for (std::size_t i = 0; i < testing::kStagedTests.size(); ++i) {
      const core::Scenario nominal = testing::LoadTest(testing::kStagedTests[i]);
      core::Scenario truth = nominal;
      truth.effects.braked_target_mu = kTruthBrakeMu;
      const bool m = nominal.id.front() == 'M';
      SetStiffness(
          truth, (m ? kTruthKM_lbf_per_in : kTruthKO_lbf_per_in) * core::units::kLbfPerIn_N_per_m);
      truth.impact.approach_speed_mps += kSpeedOffsets_kph[i] * core::units::kKph_mps;
      cases.push_back({WithSyntheticScalars(nominal, truth, 5100 + i), std::nullopt});
    }
    SeriesOptions o;
    o.terms = {kDiscoveryTerms};
    o.max_rounds = 1;
    o.stability_runs = 0;  // one search, as above
    return DiagnoseSeries(cases, o);
  }();
  return r;
}

TEST(SeriesSynthetic, DiscoversTheBrakeOnTheTarget) {
  const SeriesResult& r = BrakedResult();
  ASSERT_FALSE(r.discovered.empty()) << "nothing discovered; base chi2 " << r.chi2_base;
  EXPECT_EQ(r.discovered.front().acts_on, "target") << r.discovered.front().interpretation;
  EXPECT_EQ(r.discovered.front().direction, "x") << r.discovered.front().interpretation;
  // The excess chi2 over its degrees of freedom at least halves, as issue 12 asks of discovery.
  const double dof = r.data_count - r.free_parameters;
  EXPECT_LT(r.chi2_final - dof, 0.5 * (r.chi2_base - dof))
      << "base " << r.chi2_base << " final " << r.chi2_final;
  EXPECT_EQ(r.verdict, "explained") << "chi2 " << r.chi2_final << " limit " << r.chi2_limit;
}

}  // namespace
}  // namespace sideswipe::diagnose
