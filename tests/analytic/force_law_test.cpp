// Verifies the force-deflection laws: the linear spring is eq. 1, the quadratic one the shape of
// eq. 9, the dashpot adds c*dd/dt, the table interpolates and extrapolates linearly.
#include "analytic/force_law.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace sideswipe::analytic {
namespace {

constexpr double kTolerance_N = 1e-9;  // exact arithmetic on values of order 1e3

TEST(ForceLaw, LinearIsKTimesD) {
  const LinearSpringLaw law(19264.0);
  EXPECT_NEAR(law.Force_N(0.05, 3.0), 963.2, kTolerance_N);
  EXPECT_EQ(law.Force_N(0.0, 1.0), 0.0);
}

TEST(ForceLaw, QuadraticMatchesEquation9) {
  // eq. 9: F(lbf) = 15*d(in)^2 + 4.3*d(in); at d = 2 in: 68.6 lbf.
  const double lbf_N = 4.4482216152605, in_m = 0.0254;
  const QuadraticSpringLaw law(4.3 * lbf_N / in_m, 15.0 * lbf_N / (in_m * in_m));
  EXPECT_NEAR(law.Force_N(2.0 * in_m, 0.0), 68.6 * lbf_N, 1e-9);
}

TEST(ForceLaw, DashpotAddsRateTerm) {
  const SpringDashpotLaw law(20000.0, 1500.0);
  EXPECT_NEAR(law.Force_N(0.01, -0.2), 200.0 - 300.0, kTolerance_N);
}

TEST(ForceLaw, TableInterpolatesAndExtrapolates) {
  const TabulatedLaw law({{0.0, 0.0}, {0.01, 100.0}, {0.03, 500.0}});
  EXPECT_NEAR(law.Force_N(0.005, 0.0), 50.0, kTolerance_N);
  EXPECT_NEAR(law.Force_N(0.02, 0.0), 300.0, kTolerance_N);
  EXPECT_NEAR(law.Force_N(0.04, 0.0), 700.0, kTolerance_N);  // last slope continues
}

TEST(ForceLaw, TableRejectsUnsortedDeflections) {
  EXPECT_THROW(TabulatedLaw({{0.0, 0.0}, {0.02, 1.0}, {0.01, 2.0}}), core::InputError);
  EXPECT_THROW(TabulatedLaw({{0.0, 0.0}}), core::InputError);
}

}  // namespace
}  // namespace sideswipe::analytic
