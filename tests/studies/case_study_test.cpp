// Verifies what the case study says of its prior on the striking car's speed (studies/case_study.h
// PriorExclusion): a prior that starts above the moving struck car's speed (the case default, the
// struck car's speed + 0.5 to + 60 km/h) says that it rules out a slower striker; one that ends
// below it rules out a faster striker; one that spans it, or a struck car at rest, says nothing.
#include "studies/case_study.h"

#include <gtest/gtest.h>

#include "core/units.h"

namespace sideswipe::studies {
namespace {

using core::units::kKph_mps;

std::array<double, 2> Kph(double lo, double hi) { return {lo * kKph_mps, hi * kKph_mps}; }

TEST(CaseStudyPrior, TheDefaultPriorSaysItRulesOutASlowerStriker) {
  const std::string s = PriorExclusion(Kph(55.5, 115.0), 55.0 * kKph_mps, true);
  EXPECT_NE(s.find("rules out a slower striker"), std::string::npos) << s;
  EXPECT_NE(s.find("the case default"), std::string::npos) << s;
  EXPECT_NE(s.find("55.5 to 115.0 km/h"), std::string::npos) << s;
  EXPECT_NE(s.find("approach_speed_prior_kph"), std::string::npos) << s;
}

TEST(CaseStudyPrior, APriorBelowTheStruckCarRulesOutAFasterStriker) {
  const std::string s = PriorExclusion(Kph(30.0, 50.0), 55.0 * kKph_mps, false);
  EXPECT_NE(s.find("rules out a striker faster"), std::string::npos) << s;
  EXPECT_EQ(s.find("the case default"), std::string::npos) << s;
}

TEST(CaseStudyPrior, APriorSpanningTheStruckCarOrAStandingCarSaysNothing) {
  EXPECT_EQ(PriorExclusion(Kph(30.0, 75.0), 55.0 * kKph_mps, false), "");
  EXPECT_EQ(PriorExclusion(Kph(0.5, 60.0), 0.0, true), "");
}

}  // namespace
}  // namespace sideswipe::studies
