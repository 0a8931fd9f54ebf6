// Verifies the one contact law (analytic/contact_law.h): the linear spring is eq. 1, the quadratic
// one the shape of eq. 9, the dashpot adds c*dd/dt, the table interpolates and extrapolates
// linearly; the contact-law effects add to the scene's law; the hysteresis memory changes only
// through Commit, and the unloading line runs from (d_max, F_e(d_max)) down to the permanent set.
#include "analytic/contact_law.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/units.h"

namespace sideswipe::analytic {
namespace {

constexpr double kTolerance_N = 1e-9;  // exact arithmetic on values of order 1e3

TEST(ContactLaw, LinearIsKTimesD) {
  const ContactLaw law(19264.0);
  EXPECT_NEAR(law.Force_N(0.05, 3.0), 963.2, kTolerance_N);
  EXPECT_EQ(law.Force_N(0.0, 1.0), 0.0);
}

TEST(ContactLaw, QuadraticMatchesEquation9) {
  // eq. 9: F(lbf) = 15*d(in)^2 + 4.3*d(in); at d = 2 in: 68.6 lbf.
  const double lbf_N = core::units::kPoundForce_N, in_m = core::units::kInch_m;
  const ContactLaw law(4.3 * lbf_N / in_m, 15.0 * lbf_N / (in_m * in_m));
  EXPECT_NEAR(law.Force_N(2.0 * in_m, 0.0), 68.6 * lbf_N, 1e-9);
}

TEST(ContactLaw, DampingAddsRateTermAndCanGoNegative) {
  const ContactLaw law(20000.0, 0.0, 1500.0);
  EXPECT_NEAR(law.Force_N(0.01, -0.2), 200.0 - 300.0, kTolerance_N);
  // Unclamped: a fast unloading pulls the sum below zero with d > 0 (the contact then opens).
  EXPECT_LT(law.Force_N(0.01, -0.5), 0.0);
}

TEST(ContactLaw, TableInterpolatesAndExtrapolates) {
  const ContactLaw law({{0.0, 0.0}, {0.01, 100.0}, {0.03, 500.0}});
  EXPECT_NEAR(law.Force_N(0.005, 0.0), 50.0, kTolerance_N);
  EXPECT_NEAR(law.Force_N(0.02, 0.0), 300.0, kTolerance_N);
  EXPECT_NEAR(law.Force_N(0.04, 0.0), 700.0, kTolerance_N);  // last slope continues
}

TEST(ContactLaw, TableRejectsUnsortedDeflections) {
  using Table = std::vector<std::pair<double, double>>;
  EXPECT_THROW(ContactLaw(Table{{0.0, 0.0}, {0.02, 1.0}, {0.01, 2.0}}), core::InputError);
  EXPECT_THROW(ContactLaw(Table{{0.0, 0.0}}), core::InputError);
}

TEST(ContactLaw, EffectsAddToTheScenesLaw) {
  core::ForceLawSpec spec;
  spec.kind = core::ForceLawSpec::Kind::kSpringDashpot;
  spec.stiffness_N_per_m = 2e4;
  spec.damping_N_s_per_m = 500.0;
  core::EffectsParams effects;
  effects.contact_damping_N_s_per_m = 1000.0;
  effects.progressive_k2_N_per_m2 = 3e5;
  const ContactLaw law = ContactLaw::Of(spec, effects);
  EXPECT_NEAR(law.Force_N(0.02, 0.1), 2e4 * 0.02 + 3e5 * 0.02 * 0.02 + 1500.0 * 0.1, kTolerance_N);
  // Without effects it is the scene's law alone.
  EXPECT_NEAR(ContactLaw::Of(spec).Force_N(0.02, 0.1), 2e4 * 0.02 + 500.0 * 0.1, kTolerance_N);
}

TEST(ContactLaw, HysteresisUnloadsAlongSteeperLineToPermanentSet) {
  ContactLaw law(2e4, 0.0, 0.0, 4.0);
  const double d_max = 0.04;
  const double d_p = d_max * (1.0 - 1.0 / 4.0);
  // Memory changes only through Commit, and only upward.
  EXPECT_EQ(law.max_overlap_m(), 0.0);
  EXPECT_NEAR(law.Force_N(0.02, 0.0), 2e4 * 0.02, kTolerance_N);
  law.Commit(d_max);
  law.Commit(0.01);
  EXPECT_EQ(law.max_overlap_m(), d_max);
  EXPECT_NEAR(law.PermanentSet_m(), d_p, 1e-12);
  // Loading beyond d_max: k*d.
  EXPECT_NEAR(law.Force_N(0.05, 0.1), 2e4 * 0.05, kTolerance_N);
  // Continuous at d_max; zero at the permanent set; slope k_u in between (loading or reloading).
  EXPECT_NEAR(law.Force_N(d_max, -0.1), 2e4 * d_max, kTolerance_N);
  EXPECT_NEAR(law.Force_N(d_p, -0.1), 0.0, kTolerance_N);
  EXPECT_NEAR(law.Force_N(0.035, 0.1) - law.Force_N(0.034, -0.1), 4.0 * 2e4 * 0.001, 1e-6);
  EXPECT_LT(law.Force_N(0.02, 0.0), 0.0);
  // The planar model's loading mode stays on the elastic curve below d_max.
  EXPECT_NEAR(law.Force_N(0.02, 0.0, false), 2e4 * 0.02, kTolerance_N);
}

TEST(ContactLaw, NoHysteresisKeepsNoMemory) {
  ContactLaw law(2e4, 0.0, 0.0, 1.0);
  law.Commit(0.05);
  EXPECT_FALSE(law.HasMemory());
  EXPECT_EQ(law.max_overlap_m(), 0.0);
  EXPECT_NEAR(law.Force_N(0.01, 0.0), 200.0, kTolerance_N);
}

}  // namespace
}  // namespace sideswipe::analytic
