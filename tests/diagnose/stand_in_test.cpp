// Verifies the stand-in rule of the library stage (diagnose/effect_library.h StandInReason): an
// effect fitted at a bound of its fit range, or beyond the typical range docs/measured-data.md
// gives for it, stands for something else and is labelled "stand-in (parameter at bound)"; one
// inside its typical range is the effect. The values are the ones issue 29 met: contact
// hysteresis at the top of its range, a body-roll damping ratio of 0.86.
#include <gtest/gtest.h>

#include <string>

#include "diagnose/effect_library.h"

namespace sideswipe::diagnose {
namespace {

const std::string kLabel = "stand-in (parameter at bound)";

bool Labelled(const std::string& why) { return why.rfind(kLabel, 0) == 0; }

TEST(StandIn, HysteresisAtTheTopOfItsRangeIsAStandIn) {
  const std::string why = StandInReason("contact_hysteresis", {20.0});
  EXPECT_TRUE(Labelled(why)) << why;
  EXPECT_NE(why.find("upper bound 20"), std::string::npos) << why;
  // 1 % of the log range below the bound still counts; the middle of the range does not.
  EXPECT_TRUE(Labelled(StandInReason("contact_hysteresis", {19.5})));
  EXPECT_EQ(StandInReason("contact_hysteresis", {4.0}), "");
}

TEST(StandIn, ARollDampingRatioOfACarIsTheEffectAndOneOf086IsNot) {
  // Cars' ride damping ratios are 0.2-0.4 (docs/measured-data.md): 0.86 is inside the fit range
  // 0.05-1 but no car's.
  const std::string why = StandInReason("body_roll", {1.5, 0.86});
  EXPECT_TRUE(Labelled(why)) << why;
  EXPECT_NE(why.find("zeta_r 0.86 beyond its typical range 0.2-0.4"), std::string::npos) << why;
  EXPECT_EQ(StandInReason("body_roll", {1.5, 0.3}), "");
  // A ride frequency at the bottom of the fit range (0.8 Hz) is at its bound.
  EXPECT_NE(StandInReason("body_roll", {0.8, 0.3}).find("fr_hz 0.8 at the lower bound 0.8"),
            std::string::npos);
}

TEST(StandIn, EffectsWithoutATypicalRangeAreJudgedByTheirBoundsOnly) {
  EXPECT_EQ(StandInReason("contact_damping", {2000.0}), "");
  EXPECT_TRUE(Labelled(StandInReason("contact_damping", {50.0})));
  EXPECT_TRUE(Labelled(StandInReason("rolling_resistance", {0.05})));  // typical 0.005-0.03
  EXPECT_EQ(StandInReason("rolling_resistance", {0.012}), "");
}

}  // namespace
}  // namespace sideswipe::diagnose
