// Verifies the crush contact on the planar dynamics (SimulatePlanar with ContactModel::kSmac) on
// the paper's O-series tests: ray spacing 1 deg and 2 deg give the same filtered peak target a_x
// within 10 %, the crush profile and summary are filled, and the paper's finding holds on average
// (more peak a_x and less damage length than the tests).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analytic/planar_model.h"
#include "core/trajectory_summary.h"
#include "core/units.h"
#include "tests/shipped_scenes.h"

namespace sideswipe::analytic {
namespace {

using sideswipe::testing::LoadTest;

core::Summary RunSmac(const core::Scenario& s, core::Trajectory* out = nullptr) {
  PlanarOptions options;
  options.contact_model = ContactModel::kSmac;
  const core::Trajectory t = SimulatePlanar(s, options);
  if (out) *out = t;
  return core::Summarize(t, s);
}

/// The bound on the spacing sensitivity of the filtered peak target a_x.
constexpr double kSpacingTolerance = 0.10;

TEST(SmacModel, OneAndTwoDegreeSpacingsGiveThePeakTargetAxWithinTenPercent) {
  for (const char* id : {"O2", "O3", "O4", "O6"}) {
    const double two = RunSmac(LoadTest(id, {"smac.ray_spacing_deg=2"})).target.peak_ax_mps2;
    const double one = RunSmac(LoadTest(id, {"smac.ray_spacing_deg=1"})).target.peak_ax_mps2;
    EXPECT_LT(std::abs(one - two), kSpacingTolerance * std::abs(two)) << id;
  }
}

TEST(SmacModel, RecordsCrushProfilesAndTheSmacSummary) {
  core::Trajectory t;
  const core::Summary s = RunSmac(LoadTest("O3"), &t);
  EXPECT_EQ(t.model, "smac");
  ASSERT_FALSE(t.target_crush.empty());
  ASSERT_FALSE(t.bullet_crush.empty());
  double deepest = 0.0;
  for (const core::CrushPoint& p : t.target_crush) deepest = std::max(deepest, p.crush_m);
  EXPECT_GT(deepest, 0.0);
  EXPECT_DOUBLE_EQ(s.contact.max_crush_m, deepest);
  EXPECT_GT(s.contact.damage_length_m, 0.0);
  EXPECT_TRUE(s.contact.reached_common_velocity);
}

TEST(SmacModel, SpringRunsKeepTheirModelName) {
  EXPECT_EQ(SimulatePlanar(LoadTest("O3")).model, "spring");
}

TEST(SmacModel, PaperFindingMorePeakAxLessDamageThanTheTests) {
  double ax_error = 0.0, length_error = 0.0;
  const char* ids[] = {"O2", "O3", "O4", "O6"};
  for (const char* id : ids) {
    const core::Scenario sc = LoadTest(id);
    const core::Summary s = RunSmac(sc);
    ax_error += s.target.peak_ax_mps2 / core::units::kG_mps2 / *sc.measured.peak_ax_g - 1.0;
    length_error += s.contact.damage_length_m / *sc.measured.damage_length_m - 1.0;
  }
  EXPECT_GT(ax_error / 4.0, 0.0);
  EXPECT_LT(length_error / 4.0, 0.0);
}

}  // namespace
}  // namespace sideswipe::analytic
