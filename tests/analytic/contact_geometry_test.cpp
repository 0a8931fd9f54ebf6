// Verifies the contact kinematics: the overlap rate and slip rate formulas against finite
// differences of the positions, the stick-condition rate against a finite difference of the slip
// velocity, and eq. 3 on the paper's Table 4 forces.
#include "analytic/contact_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sideswipe::analytic {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

ContactPairGeometry LeftSide() {
  ContactPairGeometry g;
  g.corner_x_m = 2.07;
  g.corner_y_m = 0.927;
  g.sigma = 1.0;
  g.half_width_m = 0.857;
  g.side_front_x_m = 1.95;
  g.side_rear_x_m = -2.85;
  return g;
}

/// Advances a body by dt with constant body accelerations (second order in dt).
PlanarBodyState Advance(const PlanarBodyState& b, const BodyAcceleration& a, double dt) {
  PlanarBodyState n = b;
  const double u_dot = a.ax_mps2 + b.v_mps * b.r_radps;
  const double v_dot = a.ay_mps2 - b.u_mps * b.r_radps;
  n.u_mps += u_dot * dt;
  n.v_mps += v_dot * dt;
  n.r_radps += a.r_dot_radps2 * dt;
  const double psi_mid = b.psi_rad + 0.5 * b.r_radps * dt;
  const double u_mid = b.u_mps + 0.5 * u_dot * dt, v_mid = b.v_mps + 0.5 * v_dot * dt;
  n.x_m += (std::cos(psi_mid) * u_mid - std::sin(psi_mid) * v_mid) * dt;
  n.y_m += (std::sin(psi_mid) * u_mid + std::cos(psi_mid) * v_mid) * dt;
  n.psi_rad += b.r_radps * dt + 0.5 * a.r_dot_radps2 * dt * dt;
  return n;
}

TEST(ContactGeometry, RatesMatchFiniteDifferences) {
  const ContactPairGeometry g = LeftSide();
  const PlanarBodyState bullet{-1.2, -2.0, 14.0 * kDeg, 1.3, 0.05, 0.08};
  const PlanarBodyState target{0.1, 0.02, 0.5 * kDeg, 0.4, -0.02, -0.06};
  const BodyAcceleration ab{-1.5, 0.4, 0.3};
  const BodyAcceleration at{1.2, 0.3, -0.2};
  const double dt = 1e-6;  // central difference: error ~ dt^2 * (third derivative)
  const ContactKinematics k0 = ComputeContactKinematics(g, bullet, target);
  const ContactKinematics kp =
      ComputeContactKinematics(g, Advance(bullet, ab, dt), Advance(target, at, dt));
  const ContactKinematics km =
      ComputeContactKinematics(g, Advance(bullet, ab, -dt), Advance(target, at, -dt));
  constexpr double kRateTolerance = 1e-6;  // finite-difference round-off at dt = 1e-6
  EXPECT_NEAR((kp.p_x_m - km.p_x_m) / (2 * dt), k0.p_dot_x_mps, kRateTolerance);
  EXPECT_NEAR((kp.overlap_m - km.overlap_m) / (2 * dt), k0.overlap_rate_mps, kRateTolerance);
  EXPECT_NEAR((kp.tangential_slip_mps - km.tangential_slip_mps) / (2 * dt),
              TangentialSlipRate(g, k0, bullet, target, ab, at), 1e-5);
}

TEST(ContactGeometry, StuckDriftIsYawRateTimesOverlap) {
  // With no relative slip the contact position still moves at ds/dt = sigma*r_t*d (docs/model.md).
  const ContactPairGeometry g = LeftSide();
  const PlanarBodyState target{0.0, 0.0, 0.0, 0.0, 0.0, 0.1};
  PlanarBodyState bullet{-1.0, -2.0, 0.2, 0.0, 0.0, 0.0};
  const ContactKinematics k = ComputeContactKinematics(g, bullet, target);
  EXPECT_NEAR(k.p_dot_x_mps - k.tangential_slip_mps, g.sigma * target.r_radps * k.overlap_m, 1e-12);
}

TEST(ContactGeometry, Equation3OnTable4) {
  // M2 (right side struck, bullet heading -15 deg relative): target force 369 lbf forward and
  // 909 lbf toward -y; the bullet frame gets about (-592, 783) lbf, printed as 589 and 785.
  double fx = 0.0, fy = 0.0;
  TargetToBulletForce(std::cos(-15.0 * kDeg), std::sin(-15.0 * kDeg), 369.0, -909.0, fx, fy);
  EXPECT_NEAR(fx, -592.0, 1.0);  // 1 lbf: the printed values are rounded to 1 lbf
  EXPECT_NEAR(fy, 783.0, 1.0);
  EXPECT_NEAR(std::abs(fx), 589.0, 5.0);  // Table 4 within its rounding and angle drift
  EXPECT_NEAR(std::abs(fy), 785.0, 5.0);
}

}  // namespace
}  // namespace sideswipe::analytic
