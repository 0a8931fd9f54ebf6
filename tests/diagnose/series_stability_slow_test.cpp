// The series selection on the paper's seven tests (their Table 3 and Table 4 scalars, as
// `reproduce` runs it) must not be replaced by a change in the seventh digit of an input: run with
// --speed-sigma-kph 0.5 and 0.5000001 (a 2e-7 relative change, which before the stability rules
// turned sprung_mass_compliance, mu_slide_per_pair, term_bullet_x:du into body_roll,
// progressive_stiffness, term_bullet_x:s), each run with its five stability perturbations, the two
// give the same stable selection, or both say "undecided" and list the selections they found.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../shipped_scenes.h"
#include "diagnose/series.h"

namespace sideswipe::diagnose {
namespace {

// The measured pair of inputs: the default speed sigma and one 2e-7 above it.
constexpr double kSpeedSigma_kph = 0.5;
constexpr double kNudgedSpeedSigma_kph = 0.5000001;

SeriesResult Run(double speed_sigma_kph) {
  std::vector<MeasuredCase> cases;
  for (const std::string& id : testing::kStagedTests) {
    cases.push_back({testing::LoadTest(id), std::nullopt});
  }
  SeriesOptions o;
  o.speed_sigma_kph = speed_sigma_kph;
  return DiagnoseSeries(cases, o);
}

const SeriesResult& AtDefault() {
  static const SeriesResult r = Run(kSpeedSigma_kph);
  return r;
}

const SeriesResult& Nudged() {
  static const SeriesResult r = Run(kNudgedSpeedSigma_kph);
  return r;
}

std::string Terms(const std::vector<std::string>& terms) {
  std::string out;
  for (const std::string& t : terms) out += (out.empty() ? "" : ", ") + t;
  return out.empty() ? "none" : out;
}

std::string Describe(const SeriesResult& r) {
  std::string out = r.selection + ":";
  for (const SeriesStabilityRun& s : r.stability)
    out += "\n  " + s.perturbation + ": " + Terms(s.terms);
  return out;
}

// Each run checks itself: the reported run and its five perturbations, and a selection that is
// "undecided" lists at least two selections, the reported run's among them.
void ExpectSelfConsistent(const SeriesResult& r) {
  ASSERT_EQ(r.stability.size(), static_cast<std::size_t>(1 + kSeriesStabilityRuns));
  EXPECT_EQ(r.stability.front().terms, r.terms);
  ASSERT_TRUE(r.selection == "stable" || r.selection == "undecided") << r.selection;
  if (r.selection == "stable") {
    ASSERT_EQ(r.selection_candidates.size(), 1u) << Describe(r);
    EXPECT_EQ(r.selection_candidates.front().terms, r.terms);
    EXPECT_EQ(r.selection_candidates.front().runs.size(), r.stability.size());
  } else {
    EXPECT_GE(r.selection_candidates.size(), 2u) << Describe(r);
    EXPECT_TRUE(std::any_of(r.selection_candidates.begin(), r.selection_candidates.end(),
                            [&](const SeriesSelectionCandidate& c) { return c.terms == r.terms; }));
  }
}

TEST(SeriesStability, EachRunReportsItsStability) {
  ExpectSelfConsistent(AtDefault());
  ExpectSelfConsistent(Nudged());
}

TEST(SeriesStability, ASeventhDigitOfTheSpeedSigmaChangesNoSelection) {
  const SeriesResult& a = AtDefault();
  const SeriesResult& b = Nudged();
  if (a.selection == "stable" && b.selection == "stable") {
    EXPECT_EQ(a.terms, b.terms) << "0.5: " << Describe(a) << "\n0.5000001: " << Describe(b);
  } else {
    EXPECT_EQ(a.selection, "undecided") << "0.5: " << Describe(a) << "\n0.5000001: " << Describe(b);
    EXPECT_EQ(b.selection, "undecided") << "0.5: " << Describe(a) << "\n0.5000001: " << Describe(b);
  }
}

}  // namespace
}  // namespace sideswipe::diagnose
