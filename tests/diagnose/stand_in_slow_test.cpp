// Verifies that the diagnosis names a stand-in as such (issue 29 item 4): synthetic O4 data with a
// contact hysteresis of ku/k 60, three times the top of the library's range (1.1-20), so the fit
// can only reach the bound. The library's effects must each be reported "stand-in (parameter at
// bound)" (result, diagnosis.json `"stand_in": true`), the case must stay "unexplained" after the
// library, and discovery must run on top of it. And synthetic O3 data with a rolling resistance of
// c_rr 0.045, inside the fit range (0.001-0.06) but beyond any car's 0.005-0.03: the fit explains
// the data within the noise, and the verdict must still be "unexplained" after the library
// (only a stand-in explains it), with discovery run on top. And a measurement error that no
// library effect holds (synthetic O4 data whose target channels lag by 18 ms, one logger late):
// whatever the library names for it must not explain it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "core/scenario_loader.h"
#include "diagnose/diagnosis.h"
#include "diagnose/synthetic_data.h"
#include "report/diagnosis_files.h"

namespace sideswipe::diagnose {
namespace {

constexpr double kTruthKuOverK = 60.0;  // the library's range ends at 20
constexpr double kTruthCrr = 0.045;     // typical 0.005-0.03 (docs/measured-data.md)

DiagnosisResult DiagnoseSynthetic(const std::string& test, const std::string& effect,
                                  const std::string& param, double value, std::uint64_t seed) {
  MeasuredCase measured;
  measured.scenario =
      core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/" + test + ".toml");
  SynthOptions o;
  o.effect = effect;
  o.params = {{param, value}};
  o.seed = seed;
  measured.series = core::ParseMeasuredCsv(MakeSyntheticCsv(measured.scenario, o), "synth.csv");
  return Diagnose(measured);
}

const DiagnosisResult& Result() {
  static const DiagnosisResult r =
      DiagnoseSynthetic("O4", "contact_hysteresis", "ku_over_k", kTruthKuOverK, 43);
  return r;
}

TEST(StandInCase, HysteresisBeyondItsRangeIsNamedAStandIn) {
  const DiagnosisResult& r = Result();
  ASSERT_FALSE(r.library_effects.empty());
  ASSERT_EQ(r.library_stand_ins.size(), r.library_effects.size());
  EXPECT_EQ(r.library_effects.front(), "contact_hysteresis");
  EXPECT_EQ(r.library_stand_ins.front().rfind("stand-in (parameter at bound)", 0), 0u)
      << r.library_stand_ins.front();
  EXPECT_NE(r.library_stand_ins.front().find("upper bound 20"), std::string::npos)
      << r.library_stand_ins.front();
  EXPECT_NE(report::DiagnosisJson(r).find("\"stand_in\": true"), std::string::npos);
}

TEST(StandInCase, AllStandInsLeaveItUnexplainedAndDiscoveryRuns) {
  const DiagnosisResult& r = Result();
  bool all = !r.library_stand_ins.empty();
  for (const std::string& why : r.library_stand_ins) all = all && !why.empty();
  ASSERT_TRUE(all) << "a library effect was taken as the effect itself";
  EXPECT_EQ(r.library_verdict, "unexplained") << r.adequacy_library.reason;
  EXPECT_TRUE(r.discovery.tried);
}

TEST(StandInCase, AnAtypicalRollingResistanceThatFitsIsStillNotTheAnswer) {
  const DiagnosisResult r = DiagnoseSynthetic("O3", "rolling_resistance", "c_rr", kTruthCrr, 11);
  ASSERT_EQ(r.library_effects.size(), 1u);
  EXPECT_EQ(r.library_effects.front(), "rolling_resistance");
  EXPECT_NE(r.library_stand_ins.front().find("beyond its typical range 0.005-0.03"),
            std::string::npos)
      << r.library_stand_ins.front();
  EXPECT_EQ(r.library_verdict, "unexplained");
  EXPECT_EQ(r.adequacy_library.reason.rfind("only stand-ins explain it", 0), 0u)
      << r.adequacy_library.reason;
  EXPECT_TRUE(r.discovery.tried);
}

constexpr double kTargetLag_s = 0.018;  // issue 29: "one car's channels 18 ms late"

/// Synthetic O4 data (no hidden physics) whose target channels are recorded kTargetLag_s late:
/// each target sample holds the value kTargetLag_s before it (the first sample held before that).
MeasuredCase LateTargetChannels(std::uint64_t seed) {
  MeasuredCase m;
  m.scenario = core::LoadScenario(std::string(SIDESWIPE_SOURCE_DIR) + "/data/tests/O4.toml");
  SynthOptions o;
  o.seed = seed;
  core::MeasuredSeries s = core::ParseMeasuredCsv(MakeSyntheticCsv(m.scenario, o), "late.csv");
  const auto lag = static_cast<std::size_t>(std::lround(kTargetLag_s / (s.t_s[1] - s.t_s[0])));
  using core::MeasuredChannel;
  for (MeasuredChannel c : {MeasuredChannel::kTargetAx, MeasuredChannel::kTargetAy,
                            MeasuredChannel::kTargetYawRate, MeasuredChannel::kTargetVx}) {
    std::vector<double>& v = s.values[static_cast<int>(c)];
    if (v.size() <= lag) continue;
    for (std::size_t i = v.size(); i-- > lag;) v[i] = v[i - lag];
    for (std::size_t i = 0; i < lag; ++i) v[i] = v[lag];
  }
  m.series = s;
  return m;
}

// Measured 2026-12-22 (seed 61): the library names progressive_stiffness (inside its range, not
// a stand-in) and leaves chi2 per sample 4.43; discovery accepts nothing (the gap shrinks by less
// than 5 %). The same shift on M4 and O6, and on the bullet's channels, and an accelerometer 0.8 m
// ahead of either car's CG on O3, O4, M4, M6 and O6, gave no library effect at a bound either.
TEST(StandInCase, ALateLoggerIsNotExplainedByTheLibrary) {
  const DiagnosisResult r = Diagnose(LateTargetChannels(61));
  std::cout << "target channels 18 ms late: library " << r.library_verdict << " (";
  for (std::size_t i = 0; i < r.library_effects.size(); ++i) {
    std::cout << r.library_effects[i] << " " << r.library_stand_ins[i] << " ";
  }
  std::cout << "), chi2/sample " << r.chi2_per_sample_library << " -> " << r.chi2_per_sample
            << ", verdict " << r.verdict << "; discovery: " << r.discovery.reason << "\n";
  ASSERT_EQ(r.library_stand_ins.size(), r.library_effects.size());
  EXPECT_EQ(r.library_verdict, "unexplained") << r.adequacy_library.reason;
  EXPECT_EQ(r.verdict, "unexplained") << r.adequacy.reason;
  EXPECT_TRUE(r.discovery.tried);
}

}  // namespace
}  // namespace sideswipe::diagnose
