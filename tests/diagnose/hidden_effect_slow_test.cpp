// Proof of the discrepancy workflow on hidden-effect data (issue 7, "Proof on hidden-effect
// data"): synthetic measured data from the model with one effect switched on (noise, a constant
// offset, the 40 Hz filter, pre-contact samples), diagnosed against the planar base model told
// nothing about how they were made. Each of the five effects in two configurations of the staged
// tests with different seeds must be named, with the gap shrinking by at least 50 %; data with
// noise only, and with noise and offsets, must give `none`. Each case also checks its time
// against the 60 s budget of one diagnosis.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "core/scenario_loader.h"
#include "diagnose/diagnosis.h"
#include "diagnose/synthetic_data.h"

namespace sideswipe::diagnose {
namespace {

constexpr double kRequiredGapShrink = 0.5;   // issue 7: the gap shrinks by at least 50 %
constexpr double kDiagnosisBudget_s = 60.0;  // issue 7: one diagnosis at most 60 s on 2 cores

struct HiddenCase {
  std::string test;
  std::string effect;
  std::vector<std::pair<std::string, double>> params;
  std::uint64_t seed;
  bool offset = true;
};

std::ostream& operator<<(std::ostream& out, const HiddenCase& c) {
  return out << c.test << "/" << c.effect << "/seed" << c.seed;
}

DiagnosisResult DiagnoseHidden(const HiddenCase& c) {
  MeasuredCase measured;
  measured.scenario =
      core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/" + c.test + ".toml");
  SynthOptions o;
  o.effect = c.effect;
  o.params = c.params;
  o.seed = c.seed;
  o.offset = c.offset;
  measured.series = core::ParseMeasuredCsv(MakeSyntheticCsv(measured.scenario, o), "synth.csv");
  return Diagnose(measured);
}

class HiddenEffect : public ::testing::TestWithParam<HiddenCase> {};

TEST_P(HiddenEffect, NamedAndGapShrinks) {
  const HiddenCase& c = GetParam();
  const DiagnosisResult r = DiagnoseHidden(c);
  EXPECT_EQ(r.effect, c.effect);
  ASSERT_FALSE(r.effects.empty());
  EXPECT_EQ(r.effects.size(), 1u) << "a second effect was added: " << r.effects.back();
  EXPECT_LE(r.gap_after, (1.0 - kRequiredGapShrink) * r.gap_before)
      << "gap " << r.gap_before << " -> " << r.gap_after;
  EXPECT_LT(r.seconds, kDiagnosisBudget_s);
}

INSTANTIATE_TEST_SUITE_P(
    FiveEffects, HiddenEffect,
    ::testing::Values(
        HiddenCase{"O3", "rolling_resistance", {{"c_rr", 0.02}}, 11},
        HiddenCase{"M4", "rolling_resistance", {{"c_rr", 0.015}}, 12},
        HiddenCase{"O4", "contact_damping", {{"c_N_s_per_m", 2000.0}}, 21},
        HiddenCase{"M6", "contact_damping", {{"c_N_s_per_m", 2000.0}}, 24},
        HiddenCase{"O6", "progressive_stiffness", {{"k2_N_per_m2", 5e4}}, 31},
        HiddenCase{"M6", "progressive_stiffness", {{"k2_N_per_m2", 8e4}}, 32},
        HiddenCase{"M4", "contact_hysteresis", {{"ku_over_k", 3.0}}, 42},
        HiddenCase{"O4", "contact_hysteresis", {{"ku_over_k", 5.0}}, 43},
        HiddenCase{"O6", "sprung_mass_compliance", {{"fs_hz", 1.2}, {"zeta_s", 0.25}}, 54},
        HiddenCase{"M6", "sprung_mass_compliance", {{"fs_hz", 2.0}, {"zeta_s", 0.2}}, 56}));

class NullCase : public ::testing::TestWithParam<HiddenCase> {};

TEST_P(NullCase, NamesNone) {
  const DiagnosisResult r = DiagnoseHidden(GetParam());
  EXPECT_EQ(r.effect, "none");
  EXPECT_TRUE(r.effects.empty());
  EXPECT_DOUBLE_EQ(r.gap_after, r.gap_before);
}

INSTANTIATE_TEST_SUITE_P(NoiseOnlyAndNoiseWithOffset, NullCase,
                         ::testing::Values(HiddenCase{"O2", "none", {}, 61, false},
                                           HiddenCase{"M6", "none", {}, 62, true},
                                           HiddenCase{"O4", "none", {}, 63, true}));

}  // namespace
}  // namespace sideswipe::diagnose
