// Verifies the Dormand-Prince integrator: fifth-order accuracy on a harmonic oscillator, and a
// dense output (and its derivative) that is accurate inside a step and exact at its ends.
#include "analytic/dormand_prince.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sideswipe::analytic {
namespace {

using DP = DormandPrince<2>;

struct Oscillator {  // x'' = -x
  DP::Vector operator()(double, const DP::Vector& y) const { return DP::Vector(y[1], -y[0]); }
};

TEST(DormandPrince, StepErrorScalesWithFifthPower) {
  Oscillator f;
  const DP::Vector y0(1.0, 0.0);
  double errors[2];
  const double steps[2] = {0.1, 0.05};
  for (int i = 0; i < 2; ++i) {
    DP::Step s;
    DP::Attempt(f, 0.0, y0, f(0.0, y0), steps[i], 1e-6, 1e-9, s);
    errors[i] = std::abs(s.y1[0] - std::cos(steps[i]));
  }
  // Local error is O(h^6): halving h divides it by about 64 (allow 40-90).
  EXPECT_GT(errors[0] / errors[1], 40.0);
  EXPECT_LT(errors[0] / errors[1], 90.0);
}

TEST(DormandPrince, DenseOutputIsFourthOrderAccurateInside) {
  Oscillator f;
  const DP::Vector y0(1.0, 0.0);
  DP::Step s;
  DP::Attempt(f, 0.0, y0, f(0.0, y0), 0.1, 1e-6, 1e-9, s);
  constexpr double kDenseTolerance = 1e-8;  // O(h^5) with h = 0.1
  for (double t : {0.0, 0.025, 0.05, 0.075, 0.1}) {
    DP::Vector y, dy;
    DP::DenseWithDerivative(s, t, y, dy);
    EXPECT_NEAR(DP::Dense(s, t)[0], std::cos(t), kDenseTolerance) << t;
    EXPECT_NEAR(y[0], std::cos(t), kDenseTolerance) << t;
    EXPECT_NEAR(dy[0], -std::sin(t), 1e-6) << t;  // derivative one order lower
  }
  DP::Vector y, dy;
  DP::DenseWithDerivative(s, 0.1, y, dy);
  EXPECT_NEAR(dy[0], s.f1[0], 1e-14);  // matches f at the step end
}

}  // namespace
}  // namespace sideswipe::analytic
